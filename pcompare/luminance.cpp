#include "pcompare/luminance.h"

namespace pcompare {

Plane<double> luminanceCdM2(const rad::Picture& pic) {
  Plane<double> out(pic.width, pic.height);
  const double per_stored = kEfficacyLmPerW / pic.header.exposure();
  const bool xyz = pic.header.isXyze();
  for (size_t i = 0; i < out.size(); ++i) {
    const rad::Color& c = pic.pixels[i];
    const double y = xyz ? double(c[1]) : 0.265 * c[0] + 0.670 * c[1] + 0.065 * c[2];
    out.values[i] = y * per_stored;
  }
  return out;
}

}  // namespace pcompare
