#include "rad/picture_data.h"

#include "rad/color.h"
#include "rad/error.h"
#include "rad/maths.h"

namespace rad {

DataSet pictureData(const Picture& pic, const std::string& name) {
  const double aspect = pic.header.pixelAspect();
  if (!(aspect > kTiny)) throw FormatError(FileLoc{name}, "bad pixel aspect ratio " + std::to_string(aspect));
  if (pic.width < 2 || pic.height < 2)
    throw FormatError(FileLoc{name}, "a picture read as data needs at least 2 pixels each way, not " +
                                         std::to_string(pic.width) + "x" + std::to_string(pic.height));
  DataSet data;
  data.channels = 3;
  data.axes.resize(2);
  DataAxis& vertical = data.axes[0];
  DataAxis& horizontal = data.axes[1];
  vertical.count = pic.height;
  horizontal.count = pic.width;
  // The shorter side spans 1 (Radiance computes these in double, keeps floats).
  if (pic.width <= pic.height * aspect) {
    vertical.extent = static_cast<float>(aspect * static_cast<double>(pic.height) / pic.width);
    horizontal.extent = 1.f;
  } else {
    vertical.extent = 1.f;
    horizontal.extent = static_cast<float>(static_cast<double>(pic.width) / pic.height / aspect);
  }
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

}  // namespace rad
