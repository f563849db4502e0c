// pfilt: filter, expose and resize a Radiance picture (drop-in for Radiance's).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pfilt/pfilt.h"
#include "rad/byte_io.h"
#include "rad/program.h"

namespace {
// Radiance's pfilt prints no usage; ours lists its options for --help (the
// manual page's check reads them here).
constexpr const char* kUsage =
    "usage: pfilt [-x res|/f][-y res|/f][-p aspect][-c][-e exp][-er exp][-eg exp][-eb exp]\n"
    "             [-t lamp][-f table][-1|-2][-n N][-s spread][-a][-h level][-r radius|-m frac|-b] [picture]\n"
    "Filter, expose and resize a Radiance picture (see pfilt(1)).\n";
}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  if (args.size() == 2 && args[1] == "--help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  pfilt::Environment env;
  if (const char* raypath = std::getenv("RAYPATH")) env.raypath = raypath;
  return rad::runProgram("pfilt", [&] {
    const pfilt::Options options = pfilt::parseOptions(args);
    rad::ByteInput in = rad::ByteInput::open(options.input);
    pfilt::Reopen reopen;
    if (options.input != "-") reopen = [&options] { return rad::ByteInput::open(options.input); };
    const std::vector<uint8_t> bytes = pfilt::runPfilt(options, in, env, reopen);
    rad::writeFileAtomically("-", bytes);
    return 0;
  });
}
