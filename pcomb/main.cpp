// pcomb: Radiance's picture combiner (drop-in for Radiance's).
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "pcomb/pcomb.h"
#include "rad/program.h"
#include "rad/raypath.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  pcomb::Environment env;
  const char* raypath = std::getenv("RAYPATH");
  env.raypath = raypath != nullptr ? raypath : std::string(rad::kDefaultRaypath);
  env.library = rad::toolchainLibrary(rad::executablePath());
  // Radiance's warnings go to stderr as they are, without the program's name.
  env.warn = [](std::string_view message) {
    std::fprintf(stderr, "%.*s\n", static_cast<int>(message.size()), message.data());
  };
  const std::time_t now = std::time(nullptr);
  localtime_r(&now, &env.local_time);
  gmtime_r(&now, &env.gmt);
  env.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return rad::runProgram("pcomb", [&] {
    const pcomb::Options options = pcomb::parseOptions(args);
    pcomb::run(options, env, stdin, stdout);
    return 0;
  });
}
