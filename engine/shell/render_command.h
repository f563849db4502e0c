#pragma once
// The command line shared by the drop-in renderers (tpict, apict, capict):
// rpict's options in rpict's syntax and -defaults layout, parsed with the
// table-driven rad::OptionParser into immutable option structs.
#include <functional>
#include <string>
#include <vector>

#include "engine/render_options.h"
#include "rad/options.h"
#include "rad/raypath.h"
#include "rad/view.h"

namespace engine {

struct PictureOptions {
  int x_max_pixels = 512;          // -x
  int y_max_pixels = 512;          // -y
  double pixel_aspect = 1.0;       // -pa (0: keep -x and -y, derive the aspect)
  double pixel_jitter = 0.67;      // -pj: fraction of a pixel (or grid cell)
  double pixel_dof = 0.0;          // -pd: aperture diameter (world units; <= 0: none)
  double pixel_motion = 0.0;       // -pm: motion blur, a fraction of the move from the previous frame
  int sequence_start = 0;          // -S: > 0, frames numbered from it, their views read from standard input
  int sample_spacing = 4;          // -ps: grid cells between traced corners (apict, capict)
  double sample_threshold = 0.05;  // -pt: relative difference that forces sampling
  bool output_xyz = false;         // -pXYZ instead of -pRGB
  int report_interval_s = 0;       // -t: seconds between progress reports (0: none)
  int threads = 0;                 // -n: worker threads (0: all cores)
  bool warnings = true;            // -w: print the scene's warnings
};

// rpict's files beside the picture (none has a -defaults line in rpict).
struct SideFiles {
  std::string depth_file;     // -z: raw floats, one per pixel, in scanline order
  std::string error_file;     // -e: messages appended there instead of stderr
  std::string recover_file;   // -r / -ro: the picture an interrupted run left
  bool recover_in_place = false;  // -ro: the output goes to recover_file itself
};

struct RenderCommand {
  rad::ParsedCommandLine::Request request = rad::ParsedCommandLine::Request::kRun;
  std::string defaults_text;        // for -defaults
  rad::View view;
  PictureOptions picture;
  // -o: the picture's file, %d the frame number ("": standard output). Here,
  // not in PictureOptions, which stays a literal type for static_asserts.
  std::string output_spec;
  RenderOptions render;
  SideFiles files;
  std::vector<std::string> header_words;  // argv[0] and the options, for the header
  std::vector<std::string> scene_files;   // operands: .rad files, "-" for stdin
  std::string raypath{rad::kDefaultRaypath};  // RAYPATH: where inline xform commands and -aE/-aI find files
  std::string library = rad::toolchainLibrary({});  // the toolchain's own library, searched after raypath
};

// -o's file name: printable text with at most one %d (flags and a width
// of up to three digits allowed) for the frame number, and %% for a percent
// sign; anything else could make printf read arguments that are not there.
bool validOutputSpec(const std::string& spec);

// The program's name, as messages and the header give it: argv[0] without
// its directory ("tpict" when argv is empty).
std::string programName(const std::vector<std::string>& argv);

// Lets a program add its own options to the shared table before parsing.
using ExtraOptions = std::function<void(rad::OptionParser&)>;

// Parses argv (argv[0] first); `environment` gives the $VAR words their
// values, and RAYPATH. Throws rad::FormatError ("command line error at '-xyz'", a bad -o
// specification) and rad::IoError (@file, $VAR).
RenderCommand parseRenderCommand(const std::vector<std::string>& argv, const ExtraOptions& extra,
                                 const rad::EnvironmentLookup& environment);

}  // namespace engine
