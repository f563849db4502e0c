#include "rad/color.h"

#include <cmath>
#include <cstring>

namespace rad {

namespace {
// 2^(E-136) for every exponent byte, and 0 for E = 0, as Radiance tabulates it.
struct ExponentTable {
  float value[256];
  ExponentTable() {
    value[0] = 0.f;
    for (int e = 1; e < 256; ++e) value[e] = std::ldexp(1.0f, e - 136);
  }
};
const ExponentTable kExponent;
}  // namespace

Rgbe encodeRgbe(const Color& color) {
  const double r = color[0], g = color[1], b = color[2];
  double d = r > g ? r : g;
  if (b > d) d = b;
  Rgbe out;
  if (d <= 1e-32) return out;
  // frexp(d) = (f, e) and s = f*256/d, which is exactly 2^(8-e); both come
  // straight from the bits of d (normal, since d > 1e-32), without libm calls.
  uint64_t bits;
  std::memcpy(&bits, &d, sizeof bits);
  const int e = static_cast<int>((bits >> 52) & 0x7ff) - 1022;
  const uint64_t s_bits = static_cast<uint64_t>(1023 + 8 - e) << 52;
  double s;
  std::memcpy(&s, &s_bits, sizeof s);
  out.m[0] = r > 0 ? static_cast<uint8_t>(static_cast<int>(r * s)) : 0;
  out.m[1] = g > 0 ? static_cast<uint8_t>(static_cast<int>(g * s)) : 0;
  out.m[2] = b > 0 ? static_cast<uint8_t>(static_cast<int>(b * s)) : 0;
  // Exponents past 255 wrap, as the C byte store does (only for d >= 2^127).
  out.m[3] = static_cast<uint8_t>(e + 128);
  return out;
}

Color decodeRgbe(const Rgbe& p) {
  const float x = kExponent.value[p.m[3]];
  if (p.m[3] == 0) return Color{};
  return Color{(p.m[0] + 0.5f) * x, (p.m[1] + 0.5f) * x, (p.m[2] + 0.5f) * x};
}

Color rgbToXyz(const Color& c) {
  return Color{static_cast<float>(0.514144621 * c[0] + 0.323884480 * c[1] + 0.161970899 * c[2]),
               static_cast<float>(0.265105820 * c[0] + 0.670105820 * c[1] + 0.064788360 * c[2]),
               static_cast<float>(0.024100529 * c[0] + 0.122852734 * c[1] + 0.853046737 * c[2])};
}

Color xyzToRgb(const Color& c) {
  // Inverse of the matrix above, computed once in double precision.
  static const auto inv = [] {
    const double m[3][3] = {{0.514144621, 0.323884480, 0.161970899},
                            {0.265105820, 0.670105820, 0.064788360},
                            {0.024100529, 0.122852734, 0.853046737}};
    std::array<std::array<double, 3>, 3> r{};
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
        r[i][j] = (m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]) / det;
      }
    return r;
  }();
  Color out;
  for (int i = 0; i < 3; ++i)
    out[i] = static_cast<float>(inv[i][0] * c[0] + inv[i][1] * c[1] + inv[i][2] * c[2]);
  return out;
}

}  // namespace rad
