#include "rad/picture_data.h"

#include "rad/color.h"
#include "rad/error.h"
#include "rad/maths.h"

namespace rad {

namespace {

// The picture axes both picture primitives share: counts, and extents after
// picture.cal (the shorter side spans 1; Radiance computes these in double
// and keeps floats).
void pictureAxes(int width, int height, double aspect, const std::string& name, DataAxis& vertical,
                 DataAxis& horizontal) {
  if (!(aspect > kTiny)) throw FormatError(FileLoc{name}, "bad pixel aspect ratio " + std::to_string(aspect));
  if (width < 2 || height < 2)
    throw FormatError(FileLoc{name}, "a picture read as data needs at least 2 pixels each way, not " +
                                         std::to_string(width) + "x" + std::to_string(height));
  vertical.count = height;
  horizontal.count = width;
  if (width <= height * aspect) {
    vertical.extent = static_cast<float>(aspect * static_cast<double>(height) / width);
    horizontal.extent = 1.f;
  } else {
    vertical.extent = 1.f;
    horizontal.extent = static_cast<float>(static_cast<double>(width) / height / aspect);
  }
}

}  // namespace

DataSet pictureData(const Picture& pic, const std::string& name) {
  DataSet data;
  data.channels = 3;
  data.axes.resize(2);
  pictureAxes(pic.width, pic.height, pic.header.pixelAspect(), name, data.axes[0], data.axes[1]);
  const bool xyz = pic.header.isXyze();
  data.values.resize(static_cast<size_t>(pic.width) * pic.height * 3);
  for (int y = 0; y < pic.height; ++y) {
    const int row_from_top = pic.height - 1 - y;
    for (int x = 0; x < pic.width; ++x) {
      const Color c = xyz ? xyzToRgb(pic.at(x, row_from_top)) : pic.at(x, row_from_top);
      float* out = &data.values[(static_cast<size_t>(y) * pic.width + x) * 3];
      out[0] = c[0], out[1] = c[1], out[2] = c[2];
    }
  }
  return data;
}

DataSet spectralPictureData(const SpectralPicture& pic, const std::string& name) {
  const int nc = pic.components;
  if (nc <= 3)
    throw FormatError(FileLoc{name}, "a hyperspectral picture needs more than 3 components, not " + std::to_string(nc));
  if (!pic.splits || (*pic.splits)[3] < 1.f)
    throw FormatError(FileLoc{name}, "a hyperspectral picture needs WAVELENGTH_SPLITS= ending at 1 nm or more");
  if (pic.resolution.orientation != kStandardOrientation)
    throw FormatError(FileLoc{name}, "a hyperspectral picture must be in the standard orientation (-Y N +X M)");
  const int width = pic.resolution.scanLength(), height = pic.resolution.numScans();
  DataSet data;
  data.common_exponent = true;
  data.axes.resize(3);
  pictureAxes(width, height, pic.header.pixelAspect(), name, data.axes[0], data.axes[1]);
  // NCOMP band centres from the first split to the last, in float as Radiance keeps them.
  DataAxis& wavelength = data.axes[2];
  const std::array<float, 4>& w = *pic.splits;
  const float span = w[3] - w[0];
  wavelength.count = nc;
  wavelength.origin = static_cast<float>(w[0] + 0.5 * span / nc);
  wavelength.extent = static_cast<float>(span * ((nc - 1.0) / nc));
  data.values.resize(static_cast<size_t>(width) * height * nc);
  // The first scanline is the top row: row y from the bottom is scanline height - 1 - y.
  for (int y = 0; y < height; ++y) {
    const auto scan = static_cast<size_t>(height - 1 - y);
    for (int x = 0; x < width; ++x) {
      const size_t pixel = scan * width + x;
      float* out = &data.values[(static_cast<size_t>(y) * width + x) * nc];
      for (int k = 0; k < nc; ++k) out[k] = pic.value(pixel, k);
    }
  }
  return data;
}

}  // namespace rad
