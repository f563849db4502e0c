// xform: Radiance's xform, in-process. All output is built first and written
// only on success, so an error leaves standard output empty.
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "parser/xform.h"
#include "rad/program.h"
#include "rad/raypath.h"

namespace {
// Radiance's xform prints no usage; ours lists its options for --help (the
// manual page's check reads them here).
constexpr const char* kUsage =
    "usage: xform [-c][-I][-e][-m mod][-n name][-t x y z][-rx deg][-ry deg][-rz deg][-s f]\n"
    "             [-mx][-my][-mz][-i n|-a n ...] { -f argfile | file ... | - }\n"
    "Transform Radiance scene descriptions (see xform(1)).\n";
}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  if (args.size() == 2 && args[1] == "--help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  std::string input;
  bool have_input = false;
  const std::function<const std::string&()> read_stdin = [&]() -> const std::string& {
    if (!have_input) {
      input.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
      have_input = true;
    }
    return input;
  };
  return rad::runProgram("xform", [&] {
    parser::CommandContext ctx;
    if (const char* raypath = std::getenv("RAYPATH")) ctx.raypath = raypath;
    ctx.library = rad::toolchainLibrary(rad::executablePath());
    const std::string out = parser::xform(args, read_stdin, ctx);
    std::fwrite(out.data(), 1, out.size(), stdout);
    return 0;
  });
}
