// capict_sheet: one PNG that shows what capict did, as the paper's Figures 3
// and 4 do, from the OpenEXR of capict -oe (rad/component_sheet.h).
//   capict_sheet [-w max_tile_width] input.exr output.png
#include <cstdio>
#include <string>
#include <vector>

#include "rad/byte_io.h"
#include "rad/component_sheet.h"
#include "rad/error.h"
#include "rad/png.h"
#include "rad/program.h"

namespace {

constexpr const char* kUsage =
    "usage: capict_sheet [-w max_tile_width] input.exr output.png\n"
    "Write one PNG sheet of what capict did from its -oe OpenEXR: the composite,\n"
    "each buffer's light (a breakable component's incoming light before the\n"
    "material, layer light.NAME; the direct pass's radiance), each exposed on its\n"
    "own (log-average to 0.18), and under each its pass's sample map\n"
    "(samples.NAME: traced cells black), every tile labelled. Buffers whose pass\n"
    "traced no cell are left out and listed.\n"
    "  -w N  tiles are the picture reduced by the smallest whole factor that\n"
    "        makes them at most N pixels wide (default 320)\n";

int run(const std::vector<std::string>& argv) {
  rad::SheetOptions options;
  size_t i = 1;
  for (; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() < 2 || a[0] != '-') break;
    if (a == "-w") {
      if (i + 1 >= argv.size()) throw rad::FormatError("option -w needs a value");
      const std::string& v = argv[++i];
      size_t used = 0;
      int n = 0;
      try {
        n = std::stoi(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || n < 1) throw rad::FormatError("-w needs a whole number of pixels, at least 1: " + v);
      options.max_tile_width = n;
    } else {
      throw rad::FormatError("unknown option " + a + " (try --help)");
    }
  }
  if (argv.size() - i != 2) throw rad::FormatError("needs an input EXR and an output PNG (try --help)");
  const std::string& input = argv[i];
  const std::string& output = argv[i + 1];
  rad::ByteInput in = rad::ByteInput::open(input);
  const rad::CapictExr exr = rad::decodeCapictExr(in.readRest(), in.name());
  rad::writeFileAtomically(output, rad::encodePng(rad::makeComponentSheet(exr, options).canvas));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  for (size_t i = 1; i < args.size(); ++i)
    if (args[i] == "--help" || args[i] == "-help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
  return rad::runProgram("capict_sheet", [&] { return run(args); });
}
