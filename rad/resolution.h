#pragma once
// The resolution string: picture size and the order of pixels in the file.
#include <string>

namespace rad {

enum OrientationFlag : int { kXDecr = 1, kYDecr = 2, kYMajor = 4 };
constexpr int kStandardOrientation = kYMajor | kYDecr;  // -Y N +X M

struct Resolution {
  int orientation = kStandardOrientation;
  int xres = 0;  // image width (x runs left to right)
  int yres = 0;  // image height (y runs bottom to top)

  bool yMajor() const { return orientation & kYMajor; }
  // Pixels per scanline record, and the number of records.
  int scanLength() const { return yMajor() ? xres : yres; }
  int numScans() const { return yMajor() ? yres : xres; }

  // Index into canonical storage (row 0 at the top, left to right) of the pixel
  // at position `pos` of file scanline `scan`.
  long canonicalIndex(int scan, int pos) const {
    int x = yMajor() ? pos : scan;
    int y = yMajor() ? scan : pos;
    if (orientation & kXDecr) x = xres - 1 - x;
    if (orientation & kYDecr) y = yres - 1 - y;
    return static_cast<long>(yres - 1 - y) * xres + x;
  }
  friend bool operator==(const Resolution&, const Resolution&) = default;
};

// Parses a resolution line as Radiance's str2resolu does (signs before the last
// X and Y, Y first means Y-major). Throws FormatError mentioning `source`.
Resolution parseResolution(const std::string& line, const std::string& source);

// "%cY %8d %cX %8d\n" (or X first when X-major), byte-identical to Radiance.
std::string formatResolution(const Resolution& res);

}  // namespace rad
