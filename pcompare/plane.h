#pragma once
// A single-channel image (luminance, probability, ...) in canonical order: row 0
// is the top of the picture, each row left to right.
#include <cstddef>
#include <vector>

namespace pcompare {

template <typename T>
struct Plane {
  int width = 0, height = 0;
  std::vector<T> values;

  Plane() = default;
  Plane(int w, int h, T fill = T{}) : width(w), height(h), values(static_cast<size_t>(w) * h, fill) {}
  T& at(int x, int y) { return values[static_cast<size_t>(y) * width + x]; }
  const T& at(int x, int y) const { return values[static_cast<size_t>(y) * width + x]; }
  size_t size() const { return values.size(); }
};

}  // namespace pcompare
