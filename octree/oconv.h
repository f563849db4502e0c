#pragma once
// Radiance's oconv: scene files in, an octree out, the same octree real
// oconv writes (same cube, same tree, same stored objects), so that rpict
// renders both alike. The whole file is made in memory: nothing is written
// when something fails.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "parser/command.h"

namespace octree {

struct OconvOptions {
  std::vector<std::string> argv;     // the command line, for the header
  std::vector<std::string> inputs;   // scene files, "-" (stdin) or "!command"
  bool frozen = false;               // -f: store the objects, not the file names
  std::optional<std::array<double, 4>> bounds;  // -b xmin ymin zmin size
  int set_limit = 6;                 // -n
  int resolution = 16384;            // -r
  std::string input_octree;          // -i (empty: none)
};

struct OconvOutput {
  std::string octree;                  // the whole file
  std::vector<std::string> warnings;   // without the "oconv: " prefix
};

// Throws parser::SceneError / rad::FormatError for bad input, rad::IoError
// for files that cannot be read.
OconvOutput runOconv(const OconvOptions& options, const parser::CommandContext& commands);

}  // namespace octree
