#include "rad/png.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "rad/error.h"

namespace rad {

double srgbEncode(double v) {
  if (!(v > 0)) return 0;  // also NaN
  if (v >= 1) return 1;
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}

uint8_t srgbByte(double linear) {
  return static_cast<uint8_t>(std::lround(srgbEncode(linear) * 255.0));
}

double parseExposure(const std::string& text, const std::string& what) {
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw FormatError(what + ": bad exposure \"" + text + "\" (a multiplier, or +/-stops)");
  if (s[0] == '+' || s[0] == '-') {
    const double m = std::exp2(v);
    if (!(m > 0) || !std::isfinite(m))
      throw FormatError(what + ": exposure \"" + text + "\" stops is out of range");
    return m;
  }
  if (!(v > 0)) throw FormatError(what + ": exposure multiplier must be positive, not \"" + text + "\"");
  return v;
}

namespace {
Color rgbOf(const Picture& pic, size_t i) {
  return pic.header.isXyze() ? xyzToRgb(pic.pixels[i]) : pic.pixels[i];
}
}  // namespace

double autoExposure(const Picture& pic) {
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < pic.pixels.size(); ++i) {
    // XYZ's Y is the brightness already.
    const double b = pic.header.isXyze() ? pic.pixels[i][1] : brightness(pic.pixels[i]);
    if (b > 0 && std::isfinite(b)) {
      sum += std::log(b);
      ++count;
    }
  }
  if (count == 0) return 1.0;
  return 0.18 / std::exp(sum / static_cast<double>(count));
}

std::vector<uint8_t> toSrgb8(const Picture& pic, double multiplier) {
  std::vector<uint8_t> out(pic.pixels.size() * 3);
  for (size_t i = 0; i < pic.pixels.size(); ++i) {
    const Color c = rgbOf(pic, i);
    for (int k = 0; k < 3; ++k) out[i * 3 + k] = srgbByte(c[k] * multiplier);
  }
  return out;
}

std::vector<uint8_t> encodePng(const Rgb8Image& rgb) {
  if (rgb.width <= 0 || rgb.height <= 0) throw FormatError("PNG output: empty picture");
  if (rgb.rgb.size() != static_cast<size_t>(rgb.width) * rgb.height * 3)
    throw FormatError("PNG output: pixel buffer does not match the size");
  // libpng's simplified API: no setjmp/longjmp across our C++ frames, and it
  // writes the sRGB chunk for 8-bit data.
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(rgb.width);
  image.height = static_cast<png_uint_32>(rgb.height);
  image.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, rgb.rgb.data(), 0, nullptr))
    throw FormatError(std::string("PNG output: ") + image.message);
  std::vector<uint8_t> out(size);
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, rgb.rgb.data(), 0, nullptr))
    throw FormatError(std::string("PNG output: ") + image.message);
  out.resize(size);
  return out;
}

std::vector<uint8_t> encodePng(const Picture& pic, double multiplier) {
  if (pic.width <= 0 || pic.height <= 0) throw FormatError("PNG output: empty picture");
  return encodePng(Rgb8Image{pic.width, pic.height, toSrgb8(pic, multiplier)});
}

Rgb8Image decodePng(const std::vector<uint8_t>& bytes, const std::string& name) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    throw FormatError(FileLoc{name}, std::string("not a readable PNG file: ") + image.message);
  image.format = PNG_FORMAT_RGB;
  Rgb8Image out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
    const std::string msg = image.message;
    png_image_free(&image);
    throw FormatError(FileLoc{name}, std::string("not a readable PNG file: ") + msg);
  }
  return out;
}

}  // namespace rad
