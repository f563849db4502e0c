#pragma once
// rpict -r / -ro: what an interrupted render left. Its header gives the view
// and resolution to go on with (rpict takes both from the old picture), its
// complete scanlines are kept; a scanline cut short by the interruption and
// anything after it are dropped.
#include <optional>
#include <string>

#include "rad/color.h"
#include "rad/header.h"
#include "rad/large_buffer.h"
#include "rad/view.h"

namespace engine {

struct SalvagedPicture {
  rad::Header header;
  int xres = 0, yres = 0;
  int rows = 0;                      // complete scanlines, from the top
  rad::LargeBuffer<rad::Rgbe> pixels;  // rows * xres, top row first
  // The view its header gives, applied on top of the one passed in.
  rad::View view;
};

struct SalvageResult {
  std::optional<SalvagedPicture> picture;
  // Why there is nothing to recover when picture is empty, in rpict's words
  // ("cannot open recover file \"f\"", "bad recover file \"f\" - not
  // removed"): rpict warns and renders the whole picture.
  std::string warning;
};

// Reads `path`. A picture other than rpict's own layout (-Y N +X M) is
// refused with rad::FormatError, as are an XYZE picture when `xyz` is false
// and the reverse; too large a picture too (rad::kMaxPicturePixels).
SalvageResult salvagePicture(const std::string& path, const rad::View& view, bool xyz,
                             const std::string& own_program);

}  // namespace engine
