// oconv: Radiance's octree compiler, as a drop-in (octree/oconv.h). The
// octree is made whole in memory and written only on success.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "octree/oconv.h"
#include "rad/options.h"
#include "rad/program.h"
#include "rad/raypath.h"

extern char** environ;

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  return rad::runProgram("oconv", [&] {
    octree::OconvOptions opt;
    opt.argv = args;
    bool no_warnings = false;
    std::array<double, 4> bounds{};
    rad::OptionParser parser("oconv");
    const auto flag = [&](const char* name, bool* target) {
      rad::OptionEntry e;
      e.name = name;
      e.apply = [target](std::span<const std::string>) {
        *target = true;
        return 0;
      };
      parser.add(std::move(e));
    };
    flag("-f", &opt.frozen);
    flag("-w", &no_warnings);
    bool have_bounds = false;
    rad::OptionEntry& b = parser.addReals("-b", bounds, "bounding cube");
    const auto store_bounds = b.apply;
    b.apply = [&have_bounds, store_bounds](std::span<const std::string> words) {
      have_bounds = true;
      return store_bounds(words);
    };
    parser.addInt("-n", &opt.set_limit, "objects per leaf");
    parser.addInt("-r", &opt.resolution, "resolution limit");
    parser.addString("-i", &opt.input_octree);
    // A lone "-" ends the options: standard input, then any further files.
    rad::OptionEntry stdin_entry;
    stdin_entry.name = "-";
    std::vector<std::string> after_dash;
    stdin_entry.apply = [&after_dash](std::span<const std::string> words) {
      after_dash.assign(words.begin(), words.end());
      return static_cast<int>(words.size()) - 1;
    };
    parser.add(std::move(stdin_entry));
    const rad::ParsedCommandLine cl = parser.parse(args, rad::environmentLookup(environ));
    if (cl.request != rad::ParsedCommandLine::Request::kRun) {
      std::fputs("usage: oconv [-f][-w][-b xmin ymin zmin size | -i octree][-n objlim][-r maxres] [scene ...|-]\n",
                 stderr);
      return rad::kExitBadInput;
    }
    if (have_bounds) opt.bounds = bounds;
    opt.inputs = after_dash.empty() ? cl.operands : after_dash;
    if (opt.inputs.empty() && opt.input_octree.empty()) opt.inputs.push_back("-");
    parser::CommandContext commands;
    if (const char* raypath = std::getenv("RAYPATH")) commands.raypath = raypath;
    commands.library = rad::toolchainLibrary(rad::executablePath());
    const octree::OconvOutput out = octree::runOconv(opt, commands);
    if (!no_warnings)
      for (const std::string& w : out.warnings) std::fprintf(stderr, "oconv: warning: %s\n", w.c_str());
    std::fwrite(out.octree.data(), 1, out.octree.size(), stdout);
    return 0;
  });
}
