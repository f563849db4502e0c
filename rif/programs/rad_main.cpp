// rad: Radiance's executive for oconv, the renderer and pfilt, driven by a
// .rif file (rif/executive.h):
//   rad [-w][-s][-n|-N npr][-t][-e][-v view][-r renderer] rfile [VAR=value ..]
// The renderer is ours, capict, unless -r or the rpict= variable's first word
// names another (tpict, apict, or Radiance's rpict).
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "octree/file_cubes.h"
#include "octree/getbbox.h"
#include "parser/octree_file.h"
#include "rad/error.h"
#include "rad/options.h"
#include "rad/program.h"
#include "rad/raypath.h"
#include "rif/executive.h"
#include "rif/variables.h"

extern char** environ;

namespace {

constexpr const char* kUsage =
    "usage: rad [-w][-s][-n|-N npr][-t][-e][-v view][-r renderer] rfile [VAR=value ..]\n";

std::int64_t fileDate(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return 0;
  return static_cast<std::int64_t>(st.st_mtime);
}

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw rad::IoError(rad::FileLoc{path, 0, 0}, "cannot open");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw rad::IoError(rad::FileLoc{path, 0, 0}, "cannot read");
  return text;
}

int perform(const rif::Step& step, bool silent, bool dry_run) {
  if (step.kind != rif::StepKind::kDiscard && !silent) {
    std::printf("\t%s\n", step.text.c_str());
  }
  if (dry_run && step.kind != rif::StepKind::kDiscard) return 0;
  std::fflush(nullptr);
  switch (step.kind) {
    case rif::StepKind::kCommand: {
      const int status = std::system(step.text.c_str());
      return status;
    }
    case rif::StepKind::kTouch:
      return ::utimensat(AT_FDCWD, step.path.c_str(), nullptr, 0) == 0 ? 0 : 1;
    case rif::StepKind::kRemove:
    case rif::StepKind::kDiscard:
      ::unlink(step.path.c_str());
      return 0;
    case rif::StepKind::kMove:
      return std::rename(step.path.c_str(), step.path2.c_str()) == 0 ? 0 : 1;
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  return rad::runProgram("rad", [&] {
    bool silent = false, touch_only = false, explicate = false, no_warnings = false;
    int processes = 1;
    std::optional<std::string> view;
    std::string renderer;
    rad::OptionParser parser("rad");
    for (const auto& flag : {std::pair{"-s", &silent}, std::pair{"-t", &touch_only},
                             std::pair{"-e", &explicate}, std::pair{"-w", &no_warnings}}) {
      rad::OptionEntry e;
      e.name = flag.first;
      bool* target = flag.second;
      e.apply = [target](std::span<const std::string>) {
        *target = true;
        return 0;
      };
      parser.add(std::move(e));
    }
    rad::OptionEntry dry;
    dry.name = "-n";
    dry.apply = [&processes](std::span<const std::string>) {
      processes = 0;
      return 0;
    };
    parser.add(std::move(dry));
    rad::OptionEntry parallel;
    parallel.name = "-N";
    parallel.apply = [&processes](std::span<const std::string> words) {
      if (words.size() < 2 || !rad::isRadianceInt(words[1])) return -1;
      processes = std::max(0, std::atoi(words[1].c_str()));
      return 1;
    };
    parser.add(std::move(parallel));
    rad::OptionEntry select;
    select.name = "-v";
    select.apply = [&view](std::span<const std::string> words) {
      if (words.size() < 2) return -1;
      view = words[1];
      return 1;
    };
    parser.add(std::move(select));
    rad::OptionEntry program;
    program.name = "-r";
    program.apply = [&renderer](std::span<const std::string> words) {
      if (words.size() < 2 || words[1].empty()) return -1;
      renderer = words[1];
      return 1;
    };
    parser.add(std::move(program));
    const rad::ParsedCommandLine cl = parser.parse(args, rad::environmentLookup(environ));
    if (cl.request != rad::ParsedCommandLine::Request::kRun || cl.operands.empty()) {
      std::fputs(kUsage, stderr);
      return rad::kExitBadInput;
    }
    const std::string& rif_name = cl.operands[0];
    rif::Variables vars;
    rif::loadRif(vars, readWholeFile(rif_name), rif_name);
    for (std::size_t i = 1; i < cl.operands.size(); ++i) {
      const rif::AssignResult r = rif::assign(vars, cl.operands[i], std::nullopt);
      if (r == rif::AssignResult::kUnknown) throw rad::FormatError("unknown setting: " + cl.operands[i]);
      if (r == rif::AssignResult::kEmpty)
        std::fprintf(stderr, "rad: bad variable assignment: %s (ignored)\n", cl.operands[i].c_str());
    }
    for (const std::string& w : rif::checkValues(vars))
      if (!no_warnings) std::fprintf(stderr, "rad: %s\n", w.c_str());

    rif::RunSettings settings;
    settings.rif_name = rif_name;
    settings.dry_run = processes == 0;
    settings.touch_only = touch_only;
    settings.show_variables = explicate;
    settings.processes = processes;
    settings.view = view;
    if (!renderer.empty()) {
      settings.renderer = renderer;
      settings.renderer_given = true;
    }
    parser::CommandContext commands;
    if (const char* raypath = std::getenv("RAYPATH")) commands.raypath = raypath;
    commands.library = rad::toolchainLibrary(rad::executablePath());
    rif::Host host;
    host.file_date = fileDate;
    host.now = [] { return static_cast<std::int64_t>(std::time(nullptr)); };
    host.perform = [&](const rif::Step& s) { return perform(s, silent, settings.dry_run); };
    host.scene_bounds = [&](const std::vector<std::string>& files) {
      // As rad reads getbbox -w -h: the numbers as printed (%g), which is
      // where the ambient resolution's rounding starts.
      const octree::CubeLookup cubes = octree::fileCubes(commands);
      const octree::BoundsOutput out = octree::sceneBounds(files, commands, cubes.instance, cubes.mesh);
      const std::string text = octree::formatBounds(out.box, true);
      rif::Bounds b{};
      if (std::sscanf(text.c_str(), "%lf %lf %lf %lf %lf %lf", &b[0], &b[1], &b[2], &b[3], &b[4], &b[5]) != 6)
        throw rad::FormatError("error reading bounding box from getbbox");
      return b;
    };
    host.octree_cube = [](const std::string& path) {
      parser::OctreeReadOptions options;
      options.tree = false;
      options.objects = false;
      const parser::OctreeFile f = parser::readOctreeFile(path, options);
      return rif::Cube{f.cube.origin[0], f.cube.origin[1], f.cube.origin[2], f.cube.size};
    };
    host.write_file = [](const std::string& path, const std::string& text) {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << text;
      if (!out) throw rad::IoError(rad::FileLoc{path, 0, 0}, "cannot write");
    };
    host.output = [](const std::string& text) { std::fwrite(text.data(), 1, text.size(), stdout); };
    host.warn = [no_warnings](const std::string& text) {
      if (!no_warnings) std::fprintf(stderr, "rad: %s\n", text.c_str());
    };
    host.temp_name = [] {
      char name[] = "ilXXXXXX";
      const int fd = ::mkstemp(name);
      if (fd >= 0) ::close(fd);
      return std::string(name);
    };
    rif::runRad(vars, settings, host);
    return 0;
  });
}
