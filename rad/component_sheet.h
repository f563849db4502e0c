#pragma once
// capict's contact sheet, as the paper's Figures 3 and 4 show its work: the
// composite, each buffer's light (for a breakable component the incoming
// light its pass interpolated, before the cells' own material coefficients;
// for the direct pass its radiance), each exposed on its own, and under each
// buffer the sample map of its pass (traced cells black on white), every
// tile labelled. It is made from the OpenEXR capict -oe writes (see the
// README, "capict's options and component buffers").
#include <cstdint>
#include <string>
#include <vector>

#include "rad/bitmap_font.h"
#include "rad/color.h"
#include "rad/large_buffer.h"
#include "rad/png.h"

namespace rad {

struct SheetBuffer {
  std::string name;              // the buffer's name, e.g. "indirect_diffuse"
  bool incoming_light = false;   // light is the "light.NAME" layer (else the "NAME" radiance)
  LargeBuffer<Color> light;      // width*height, row 0 at the top
  std::vector<float> sampled;    // the "samples.NAME" channel: 1 where the pass traced the cell
};

struct CapictExr {
  int width = 0, height = 0;
  LargeBuffer<Color> composite;      // the plain R, G, B
  std::vector<SheetBuffer> buffers;  // in the file's channel order (by name)
};

// Reads capict's EXR from memory: the composite, and for every samples.NAME
// channel the buffer NAME (its light.NAME layer when present, else its NAME
// layer). Throws FormatError naming `name` for a file that is not an EXR,
// lacks the composite, has no samples.NAME channel (not written by capict
// -oe) or a sample map without its buffer.
CapictExr decodeCapictExr(const std::vector<uint8_t>& bytes, const std::string& name);

struct SheetOptions {
  // Tiles are the picture reduced by the smallest whole factor (box filter)
  // that makes them at most this wide.
  int max_tile_width = 320;
};

// One tile's place on the sheet and what its labels say.
struct SheetTile {
  enum class Kind { kComposite, kLight, kSamples, kLegend };
  Kind kind = Kind::kComposite;
  std::string buffer;  // the buffer's name (empty for the composite and the legend)
  int x = 0, y = 0, width = 0, height = 0;  // the picture area, in sheet pixels
  std::vector<std::string> labels;          // the lines drawn above the picture area
  double exposure = 1.0;                    // the multiplier shown (composite and light tiles)
  double traced_fraction = 0.0;             // of the cells (sample tiles)
};

struct Sheet {
  Rgb8Image canvas;
  int reduction = 1;  // cells per tile pixel along each axis
  int text_scale = 1;
  std::vector<SheetTile> tiles;
  std::vector<std::string> absent;  // buffers left out: their pass traced no cell
};

// The automatic exposure of one tile: the log-average brightness of its
// non-black cells becomes 0.18 (as ra_png's), 1 when every cell is black.
double sheetExposure(const LargeBuffer<Color>& pixels);

// Lays out the sheet: row 0 the composite then each buffer's light, row 1 a
// legend then each pass's sample map, a column per buffer whose pass traced
// at least one cell. Throws FormatError for an empty picture.
Sheet makeComponentSheet(const CapictExr& exr, const SheetOptions& options = {});

}  // namespace rad
