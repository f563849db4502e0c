#pragma once
// Radiance colours: float RGB for computation, 4-byte RGBE/XYZE for storage.
#include <array>
#include <cstdint>

namespace rad {

// A colour in Radiance units (W/sr/m^2 per primary for RGB, or CIE XYZ).
struct Color {
  float c[3] = {0.f, 0.f, 0.f};

  Color() = default;
  constexpr Color(float r, float g, float b) : c{r, g, b} {}
  float& operator[](int i) { return c[i]; }
  float operator[](int i) const { return c[i]; }
  Color& operator+=(const Color& o) {
    c[0] += o.c[0], c[1] += o.c[1], c[2] += o.c[2];
    return *this;
  }
  Color& operator*=(float s) {
    c[0] *= s, c[1] *= s, c[2] *= s;
    return *this;
  }
  friend Color operator*(Color a, float s) { return a *= s; }
  friend Color operator+(Color a, const Color& b) { return a += b; }
  friend bool operator==(const Color&, const Color&) = default;
};

// The stored pixel: three mantissas and a shared exponent (excess 128).
struct Rgbe {
  uint8_t m[4] = {0, 0, 0, 0};  // R(X), G(Y), B(Z), E
  friend bool operator==(const Rgbe&, const Rgbe&) = default;
};
static_assert(sizeof(Rgbe) == 4);

// Radiance's setcolr: one scale for all channels, truncation, negatives to zero.
Rgbe encodeRgbe(const Color& color);
// Radiance's colr_color: the centre of the quantisation bin, in float arithmetic.
Color decodeRgbe(const Rgbe& rgbe);

// Brightness of an RGB colour with the standard primaries (Radiance's bright()).
constexpr double kCieRf = 0.265105820;
constexpr double kCieGf = 0.670105820;
constexpr double kCieBf = 0.064788360;
inline double brightness(const Color& rgb) {
  return kCieRf * rgb[0] + kCieGf * rgb[1] + kCieBf * rgb[2];
}
// Lumens per watt that turn Radiance brightness into cd/m^2.
constexpr double kWhiteEfficacy = 179.0;

// RGB (standard primaries, no white balance) to CIE XYZ, as rpict -pXYZ uses it
// without the 179 factor.
Color rgbToXyz(const Color& rgb);
Color xyzToRgb(const Color& xyz);

}  // namespace rad
