#pragma once
// Star patterns (-n): lines of light through every "hot" pixel, with slopes
// drawn from the same random sequence real pfilt uses, so the results match.
#include <cstdint>
#include <vector>

#include "rad/color.h"

namespace pfilt {

// The 48-bit linear congruential generator of POSIX lrand48(), starting from
// glibc's never-seeded state (0), which is what Radiance's pfilt runs with.
class Lrand48 {
 public:
  // Next value in [0, 2^31).
  int64_t next() {
    state_ = (kMultiplier * state_ + kIncrement) & kMask;
    return static_cast<int64_t>(state_ >> 17);
  }
  // An integer in [0, modulus), scaled rather than taken modulo (as Radiance's
  // irandom() does on 64-bit systems).
  int64_t below(int64_t modulus) { return (next() * modulus) >> 31; }

 private:
  static constexpr uint64_t kMultiplier = 0x5DEECE66DULL;
  static constexpr uint64_t kIncrement = 0xB;
  static constexpr uint64_t kMask = (uint64_t{1} << 48) - 1;
  uint64_t state_ = 0;
};

// Radiance's table cosine: the angle rounded to a multiple of (pi/2)/1024.
// The star slopes depend on it, so an exact cosine would shift some lines.
double quantisedCos(double angle);
double quantisedTan(double angle);

struct HotPixel {
  rad::Color value;  // as read, before exposure
  int x = 0, y = 0;  // position in file order
  float slope = 0;   // of the star line through it
};

// The slope of a star line drawn from `lines` evenly spaced directions, with
// Radiance's quirks (see stars.cpp).
float starSlope(Lrand48& rng, int lines);

// Adds every star line crossing file scanline `y` (of `xres` pixels) to it.
// `spread_factor` is the squared distance within which a star has full value.
// Stars are applied newest first, as Radiance's linked list does, so that float
// sums round identically.
void addStars(rad::Color* scan, int xres, int y, const std::vector<HotPixel>& hot,
              double spread_factor);

}  // namespace pfilt
