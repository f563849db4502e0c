#pragma once
// A whole Radiance picture in memory, and reading and writing it.
#include <span>
#include <string>
#include <vector>

#include "rad/byte_io.h"
#include "rad/color.h"
#include "rad/header.h"
#include "rad/large_buffer.h"
#include "rad/resolution.h"

namespace rad {

struct Picture {
  Header header;
  // The resolution line as it was in the file (orientation remembered); for a
  // picture made in memory, the standard orientation.
  Resolution file_resolution;
  int width = 0, height = 0;
  // Canonical order: row 0 is the top of the image, each row left to right.
  // Values as stored (EXPOSURE not undone): RGB, or XYZ for XYZE pictures.
  LargeBuffer<Color> pixels;

  Color& at(int x, int row_from_top) { return pixels[static_cast<size_t>(row_from_top) * width + x]; }
  const Color& at(int x, int row_from_top) const {
    return pixels[static_cast<size_t>(row_from_top) * width + x];
  }
};

// Largest picture accepted, in pixels, to bound memory before any data is read.
constexpr long kMaxPicturePixels = 1L << 28;

// What readPictureStart() leaves: the header and resolution, positioned at the
// first scanline record.
struct PictureStart {
  Header header;
  Resolution resolution;
};

// Reads the header and resolution line and checks them: a Radiance pixel
// format, a size within limits and not obviously larger than the input.
PictureStart readPictureStart(ByteInput& in);

// Reads the scanline records after readPictureStart(), in file order (RGBE bytes).
LargeBuffer<Rgbe> readScanlines(ByteInput& in, const Resolution& res);

// Reads a whole picture. Throws FormatError/IoError naming the input.
Picture readPicture(ByteInput& in);
Picture readPictureFile(const std::string& path);  // "-" is stdin

// Canonical pixels reordered into the scanline order of `res` (same image size).
LargeBuffer<Color> toFileOrder(const Picture& pic, const Resolution& res);

// Encodes a header (written as given, ending with the empty line), the
// resolution line and the scanlines. `scan_pixels` are in file order for `res`.
std::vector<uint8_t> encodePicture(const Header& header, const Resolution& res,
                                   std::span<const Rgbe> scan_pixels);

// Encodes `pic` in the standard orientation (or `orientation`) with the header
// given. The header is written as given: callers add their command line and
// FORMAT= line (see outputHeader()).
std::vector<uint8_t> encodePicture(const Picture& pic, const Header& header,
                                   int orientation = kStandardOrientation);

// The header most filters write: the input's lines less FORMAT, then the
// program's command line and the extra lines, then FORMAT=.
Header outputHeader(const Header& input, const std::vector<std::string>& argv,
                    const std::vector<std::string>& extra_lines, const std::string& format);

}  // namespace rad
