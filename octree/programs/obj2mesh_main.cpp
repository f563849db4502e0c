// obj2mesh: Radiance's Wavefront-to-mesh compiler, as a drop-in
// (octree/mesh_compile.h). The mesh is made whole in memory and written only
// on success.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "octree/mesh_compile.h"
#include "octree/wavefront.h"
#include "parser/scene.h"
#include "rad/byte_io.h"
#include "rad/error.h"
#include "rad/header.h"
#include "rad/options.h"
#include "rad/program.h"
#include "rad/raypath.h"

extern char** environ;

namespace {

std::string readAll(const std::string& path) {
  if (path == "-") {
    std::string s;
    char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0) s.append(buf, n);
    if (std::ferror(stdin)) throw rad::IoError(rad::FileLoc{"<stdin>"}, "cannot read");
    return s;
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) throw rad::IoError(rad::FileLoc{path}, "cannot open");
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  return rad::runProgram("obj2mesh", [&] {
    octree::MeshCompileOptions opt;
    bool no_warnings = false;
    parser::ParseOptions parse;
    if (const char* raypath = std::getenv("RAYPATH")) parse.commands.raypath = raypath;
    parse.commands.library = rad::toolchainLibrary(rad::executablePath());
    parser::Scene materials;
    rad::OptionParser parser("obj2mesh");
    // -a and -l read their files at once, in order, as Radiance's do.
    rad::OptionEntry a;
    a.name = "-a";
    a.apply = [&](std::span<const std::string> words) {
      if (words.size() < 2) return -1;
      materials.readFile(words[1], parse);
      return 1;
    };
    parser.add(std::move(a));
    rad::OptionEntry l;
    l.name = "-l";
    l.apply = [&](std::span<const std::string> words) {
      if (words.size() < 2) return -1;
      const auto found = rad::findOnRaypath(words[1], parse.commands.raypath);
      if (!found) throw rad::IoError("cannot find library material: '" + words[1] + "'");
      materials.readFile(*found, parse);
      return 1;
    };
    parser.add(std::move(l));
    parser.addInt("-n", &opt.set_limit, "triangles per leaf");
    parser.addInt("-r", &opt.resolution, "resolution limit");
    rad::OptionEntry w;
    w.name = "-w";
    w.apply = [&](std::span<const std::string>) {
      no_warnings = true;
      return 0;
    };
    parser.add(std::move(w));
    bool verbose = false;
    rad::OptionEntry v;
    v.name = "-v";
    v.apply = [&](std::span<const std::string>) {
      verbose = true;
      return 0;
    };
    parser.add(std::move(v));
    const rad::ParsedCommandLine cl = parser.parse(args, rad::environmentLookup(environ));
    if (cl.request != rad::ParsedCommandLine::Request::kRun) {
      std::fputs("usage: obj2mesh [-a matfile][-l matlib][-n objlim][-r maxres][-w][-v] [input.obj [output.rtm]]\n", stderr);
      return rad::kExitBadInput;
    }
    if (cl.operands.size() > 2) throw rad::FormatError("too many file arguments");
    // The header records the command up to the input file (printargs()).
    std::vector<std::string> recorded = cl.options;
    if (!cl.operands.empty()) recorded.push_back(cl.operands[0]);
    opt.command_line = rad::formatCommandLine(recorded);
    const std::string input = cl.operands.empty() ? "-" : cl.operands[0];
    const std::string name = input == "-" ? "<stdin>" : input;
    const octree::Wavefront model = octree::readWavefront(readAll(input), name);
    std::vector<std::string> warnings;
    octree::MeshStatistics statistics;
    const std::string mesh = octree::compileMesh(model, name, materials, opt, warnings, &statistics);
    if (!no_warnings)
      for (const std::string& m : warnings) std::fprintf(stderr, "obj2mesh: warning: %s\n", m.c_str());
    if (cl.operands.size() == 2) {
      rad::writeFileAtomically(cl.operands[1], std::vector<std::uint8_t>(mesh.begin(), mesh.end()));
    } else {
      std::fwrite(mesh.data(), 1, mesh.size(), stdout);
    }
    // As the real one: after the mesh is written, on stderr.
    if (verbose) std::fputs(octree::formatMeshStatistics(statistics).c_str(), stderr);
    return 0;
  });
}
