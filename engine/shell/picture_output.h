#pragma once
// What the renderers write: rpict's header and the scanlines, streamed band
// by band so that a reader (or a killed run) always sees a valid prefix.
#include <string>
#include <vector>

#include "rad/byte_io.h"
#include "rad/color.h"
#include "rad/header.h"
#include "rad/view.h"

namespace engine {

// rpict's header, in rpict's order: #?RADIANCE, the command line, SOFTWARE=,
// VIEW=, [PIXASPECT= when the pixel aspect is outside [0.995, 1.005]],
// CAPDATE=, GMT=, [PRIMARIES= unless XYZ], FORMAT=.
rad::Header rendererHeader(const std::vector<std::string>& command_words, const rad::View& view,
                           double pixel_aspect, bool xyz);

class ScanlineWriter {
 public:
  // Writes the header and the resolution line (-Y yres +X xres) at once.
  ScanlineWriter(rad::ByteOutput& out, const rad::Header& header, int xres, int yres, bool xyz);
  // Writes `count` rows of xres pixels each, top row first, and flushes.
  // Radiance RGB in, converted to rpict's XYZ (179 lm/W) when xyz.
  void writeRows(const rad::Color* rows, int count);
  // Writes `count` rows already in RGBE (a recovered picture's), and flushes.
  void writeRgbeRows(const rad::Rgbe* rows, int count);
  int rowsWritten() const { return rows_written_; }

 private:
  rad::ByteOutput& out_;
  int xres_, yres_;
  bool xyz_;
  int rows_written_ = 0;
  std::vector<rad::Rgbe> line_;
  std::vector<uint8_t> encoded_;
};

}  // namespace engine
