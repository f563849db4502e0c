#pragma once
// Resampling filters over a picture in file (scanline) order: box, gaussian
// and the energy-spreading threshold filter, with Radiance pfilt's geometry
// and float arithmetic so that results match it.
#include <cstddef>
#include <vector>

#include "rad/color.h"
#include "rad/large_buffer.h"

namespace pfilt {

// Pixels in file order: `height` scanlines of `width` pixels.
struct Image {
  int width = 0, height = 0;
  rad::LargeBuffer<rad::Color> pixels;
  const rad::Color* row(int y) const { return pixels.data() + static_cast<std::size_t>(y) * width; }
  rad::Color* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * width; }
};

// Supplies input scanlines (decoded, exposed) to the filters, which ask for
// them in a window that only moves forward. A source may recycle the storage
// of a row once the window has moved past it.
class ScanlineSource {
 public:
  virtual ~ScanlineSource() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // The filters declare the largest number of consecutive rows they need at
  // once before asking for any.
  virtual void reserveWindow(int rows) = 0;
  virtual const rad::Color* row(int y) = 0;
};

// A whole picture in memory as a source.
class ImageSource : public ScanlineSource {
 public:
  explicit ImageSource(const Image& image) : image_(image) {}
  int width() const override { return image_.width; }
  int height() const override { return image_.height; }
  void reserveWindow(int) override {}
  const rad::Color* row(int y) override { return image_.row(y); }

 private:
  const Image& image_;
};

using BrightnessFunction = double (*)(const rad::Color&);

struct FilterSettings {
  int ncols = 0, nrows = 0;  // output scanline length and count
  double radius = 0.0;       // gaussian radius in output pixels (0: box)
  double threshold = 0.0;    // > 0: threshold filter
  bool wrap = false;         // wrap horizontally (full cylindrical view)
  BrightnessFunction brightness = nullptr;  // for the threshold filter
};

// Filters `in` to settings.ncols x settings.nrows, in file order.
Image filterImage(ScanlineSource& in, const FilterSettings& settings);
inline Image filterImage(const Image& in, const FilterSettings& settings) {
  ImageSource source(in);
  return filterImage(source, settings);
}

// The gaussian lookup table: weights for squared distances in steps of 0.05,
// flattened at the centre. Exposed for tests.
class GaussTable {
 public:
  GaussTable(double x_c, double y_r, double radius);
  // Scales the table so that a spread splat integrates to one output pixel.
  void normalise(double x_c, double y_r, double radius);
  float operator()(double d2) const {
    const long k = static_cast<long>(20. * d2 + .5);
    return k < static_cast<long>(table_.size()) ? table_[k] : beyond(k);
  }
  float centre() const { return table_[0]; }

 private:
  float beyond(long k) const;
  std::vector<float> table_;
  double scale_ = 1.0;
};

}  // namespace pfilt
