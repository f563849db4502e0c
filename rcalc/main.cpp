// rcalc: Radiance's record calculator (drop-in for Radiance's).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "rad/program.h"
#include "rad/raypath.h"
#include "rcalc/rcalc.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  rcalc::Environment env;
  const char* raypath = std::getenv("RAYPATH");
  env.raypath = raypath != nullptr ? raypath : std::string(rad::kDefaultRaypath);
  env.library = rad::toolchainLibrary(rad::executablePath());
  // Radiance's warnings go to stderr as they are, without the program's name.
  env.warn = [](std::string_view message) {
    std::fprintf(stderr, "%.*s\n", static_cast<int>(message.size()), message.data());
  };
  return rad::runProgram("rcalc", [&] {
    const rcalc::Options options = rcalc::parseOptions(args);
    rcalc::run(options, env, stdin, stdout);
    return 0;
  });
}
