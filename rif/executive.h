#pragma once
// rad's executive (Radiance's rad.c main line): from a checked set of
// variables, the octree is (re)built with oconv (and mkillum for illum=)
// when a scene file is newer, an ambient file older than the octree goes,
// and each view out of date is rendered (after an overture run that fills
// the ambient file), filtered by pfilt, and its raw picture removed or kept.
// The library decides; the Host does: it shows and runs commands, reads file
// dates and the scene's or octree's bounds, so that tests can watch every
// step without running anything.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rif/variables.h"

namespace rif {

enum class StepKind {
  kCommand,  // a shell command line (redirections included)
  kTouch,    // update a file's date
  kRemove,   // delete a file ("rm -f file")
  kMove,     // rename path to path2 ("mv path path2")
  kDiscard,  // delete a file after a failure, not shown
};

struct Step {
  StepKind kind = StepKind::kCommand;
  std::string text;  // as rad shows it (after a TAB); the command for kCommand
  std::string path, path2;
};

// An axis-aligned box as getbbox reports it (x min max, y min max, z min max).
using Bounds = std::array<double, 6>;
// An octree's cube as getinfo -d reports it: origin x y z, size.
using Cube = std::array<double, 4>;

struct Host {
  // The file's modification time (seconds), 0 when it does not exist.
  std::function<std::int64_t(const std::string& path)> file_date;
  std::function<std::int64_t()> now;
  // Shows and (unless a dry run) does a step; the exit status (0: success).
  std::function<int(const Step& step)> perform;
  // getbbox -w -h of scene files (words of scene= or illum=).
  std::function<Bounds(const std::vector<std::string>& files)> scene_bounds;
  // getinfo -d of an octree.
  std::function<Cube(const std::string& octree)> octree_cube;
  // Writes OPTFILE's options.
  std::function<void(const std::string& path, const std::string& text)> write_file;
  // Text for standard output (rad -e's listing).
  std::function<void(const std::string& text)> output;
  // Warnings for standard error (without the program name).
  std::function<void(const std::string& text)> warn;
  // A fresh temporary file name for mkillum's output (rad's mktemp).
  std::function<std::string()> temp_name;
};

struct RunSettings {
  std::string rif_name;         // the .rif file, for the default file names
  bool dry_run = false;         // rad -n: show commands, run nothing
  bool touch_only = false;      // rad -t: touch files instead of making them
  bool show_variables = false;  // rad -e
  int processes = 1;            // rad -N: threads for our renderers
  std::optional<std::string> view;  // rad -v
  std::string renderer = "capict";
  bool renderer_given = false;  // an explicit choice (rad -r) beats rpict='s program
};

// Runs rad on `vars` (loaded and checked with checkValues). Throws
// rad::FormatError for a bad value, a missing file, or a step that fails
// (with rad's message: "error rendering view X").
void runRad(Variables& vars, const RunSettings& settings, const Host& host);

// rad's root name of the .rif file: without its suffix.
std::string rootName(const std::string& file);

// The renderers that take "-n threads" (ours).
bool isOurRenderer(const std::string& program);

}  // namespace rif
