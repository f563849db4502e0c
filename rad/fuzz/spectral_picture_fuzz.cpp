// libFuzzer entry for the hyperspectral picture reader and its data form
// (specpict's): any input either reads or is refused with FormatError;
// nothing else may happen (no crash, no other exception, no huge
// allocation). What is read must write back to the same picture, and a
// picture that specpict accepts must interpolate anywhere.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "rad/error.h"
#include "rad/picture_data.h"
#include "rad/spectral_picture.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rad::ByteInput in(std::vector<uint8_t>(data, data + size), "fuzz.hsr");
  rad::SpectralPicture pic;
  try {
    pic = rad::readSpectralPicture(in);
  } catch (const rad::FormatError&) {
    return 0;
  }
  rad::ByteInput again(rad::encodeSpectralPicture(pic), "again.hsr");
  const rad::SpectralPicture back = rad::readSpectralPicture(again);
  if (back.samples != pic.samples || back.components != pic.components) std::abort();
  try {
    const rad::DataSet d = rad::spectralPictureData(pic, "fuzz.hsr");
    for (const double v : {-3.0, 0.0, 0.37, 1.0, 1e6})
      for (const double u : {-1e6, 0.0, 0.61, 2.0}) {
        const std::vector<double> vu = {v, u};
        (void)rad::dataVector(d, vu);
      }
  } catch (const rad::FormatError&) {
  }
  return 0;
}
