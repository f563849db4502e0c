// pfilt: filter, expose and resize a Radiance picture (drop-in for Radiance's).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "pfilt/pfilt.h"
#include "rad/byte_io.h"

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv, argv + argc);
    const pfilt::Options options = pfilt::parseOptions(args);
    pfilt::Environment env;
    if (const char* raypath = std::getenv("RAYPATH")) env.raypath = raypath;
    rad::ByteInput in = rad::ByteInput::open(options.input);
    pfilt::Reopen reopen;
    if (options.input != "-") reopen = [&options] { return rad::ByteInput::open(options.input); };
    const std::vector<uint8_t> bytes = pfilt::runPfilt(options, in, env, reopen);
    rad::writeFileAtomically("-", bytes);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pfilt: %s\n", e.what());
    return 1;
  }
}
