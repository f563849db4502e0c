// getbbox: Radiance's getbbox, as a drop-in (octree/getbbox.h).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "octree/file_cubes.h"
#include "octree/getbbox.h"
#include "rad/options.h"
#include "rad/program.h"
#include "rad/raypath.h"

extern char** environ;

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  return rad::runProgram("getbbox", [&] {
    bool no_warnings = false, no_header = false;
    rad::OptionParser parser("getbbox");
    for (const auto& option : {std::pair{"-w", &no_warnings}, std::pair{"-h", &no_header}}) {
      rad::OptionEntry e;
      e.name = option.first;
      bool* target = option.second;
      e.apply = [target](std::span<const std::string>) {
        *target = true;
        return 0;
      };
      parser.add(std::move(e));
    }
    // A lone "-" (standard input) ends the options.
    std::vector<std::string> after_dash;
    rad::OptionEntry dash;
    dash.name = "-";
    dash.apply = [&after_dash](std::span<const std::string> words) {
      after_dash.assign(words.begin(), words.end());
      return static_cast<int>(words.size()) - 1;
    };
    parser.add(std::move(dash));
    const rad::ParsedCommandLine cl = parser.parse(args, rad::environmentLookup(environ));
    if (cl.request != rad::ParsedCommandLine::Request::kRun) {
      std::fputs("usage: getbbox [-w][-h] [scene ...|-]\n", stderr);
      return rad::kExitBadInput;
    }
    std::vector<std::string> inputs = after_dash.empty() ? cl.operands : after_dash;
    if (inputs.empty()) inputs.push_back("-");
    parser::CommandContext commands;
    if (const char* raypath = std::getenv("RAYPATH")) commands.raypath = raypath;
    commands.library = rad::toolchainLibrary(rad::executablePath());
    const octree::CubeLookup cubes = octree::fileCubes(commands);
    const octree::BoundsOutput out = octree::sceneBounds(inputs, commands, cubes.instance, cubes.mesh);
    if (!no_warnings)
      for (const std::string& w : out.warnings) std::fprintf(stderr, "getbbox: warning: %s\n", w.c_str());
    const std::string text = octree::formatBounds(out.box, no_header);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return 0;
  });
}
