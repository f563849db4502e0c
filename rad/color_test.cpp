#include "rad/color.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace rad {
namespace {

Rgbe bytes(int r, int g, int b, int e) {
  Rgbe p;
  p.m[0] = r, p.m[1] = g, p.m[2] = b, p.m[3] = e;
  return p;
}

TEST(Color, EncodesAsRadianceSetcolr) {
  // Examples verified against real Radiance in the spec.
  EXPECT_EQ(encodeRgbe({1.f, 1.f, 1.f}), bytes(128, 128, 128, 129));
  EXPECT_EQ(encodeRgbe({.5f, .5f, .5f}), bytes(128, 128, 128, 128));
  EXPECT_EQ(encodeRgbe({0.9999999f, 0.9999999f, 0.9999999f}), bytes(255, 255, 255, 128));
  EXPECT_EQ(encodeRgbe({1.f, .5f, 0.f}), bytes(128, 64, 0, 129));
}

TEST(Color, NegativesAndTinyValuesBecomeZero) {
  EXPECT_EQ(encodeRgbe({-1.f, 1.f, 1.f}), bytes(0, 128, 128, 129));
  EXPECT_EQ(encodeRgbe({1e-33f, 0.f, 0.f}), bytes(0, 0, 0, 0));
  EXPECT_EQ(encodeRgbe({-5.f, -5.f, -5.f}), bytes(0, 0, 0, 0));
}

TEST(Color, DecodesToTheCentreOfTheBin) {
  const Color c = decodeRgbe(bytes(128, 64, 0, 129));
  EXPECT_FLOAT_EQ(c[0], 128.5f / 128.f);
  EXPECT_FLOAT_EQ(c[1], 64.5f / 128.f);
  EXPECT_FLOAT_EQ(c[2], 0.5f / 128.f);
  EXPECT_EQ(decodeRgbe(bytes(200, 3, 3, 0)), Color{});
}

TEST(Color, EveryNormalisedPixelSurvivesDecodeAndEncode) {
  // The property that makes read+write leave pixel bytes unchanged.
  for (int e = 1; e < 256; e += 7)
    for (int m = 128; m < 256; ++m)
      for (int o : {0, 1, 77, 127, 128, 255}) {
        if (o > m) continue;
        const Rgbe p = bytes(m, o, m / 2, e);
        const Color c = decodeRgbe(p);
        if (std::max({c[0], c[1], c[2]}) <= 1e-32f) continue;
        ASSERT_EQ(encodeRgbe(c), p) << "m=" << m << " o=" << o << " e=" << e;
      }
}

// Radiance's setcolr written the slow way, to check the bit-level encoder.
Rgbe referenceSetcolr(double r, double g, double b) {
  double d = std::max({r, g, b});
  if (d <= 1e-32) return Rgbe{};
  int e;
  d = std::frexp(d, &e) * 256.0 / d;
  return bytes(r > 0 ? int(r * d) : 0, g > 0 ? int(g * d) : 0, b > 0 ? int(b * d) : 0, e + 128);
}

TEST(Color, FastEncoderEqualsFrexpDefinition) {
  uint32_t state = 7;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state;
  };
  for (int i = 0; i < 200000; ++i) {
    const int scale = static_cast<int>(next() % 200) - 100;
    float c[3];
    for (float& v : c) v = std::ldexp((next() >> 8) / 16777216.f, scale) * ((next() & 15) ? 1.f : -1.f);
    if (i % 17 == 0) c[1] = c[0];
    ASSERT_EQ(encodeRgbe({c[0], c[1], c[2]}), referenceSetcolr(c[0], c[1], c[2]))
        << c[0] << " " << c[1] << " " << c[2];
  }
}

TEST(Color, BrightnessUsesRadianceCoefficients) {
  EXPECT_NEAR(brightness({1.f, 0.f, 0.f}), 0.265105820, 1e-9);
  EXPECT_NEAR(brightness({1.f, 1.f, 1.f}), 1.0, 1e-8);
}

TEST(Color, XyzRoundTrip) {
  const Color rgb{0.3f, 0.6f, 0.1f};
  const Color xyz = rgbToXyz(rgb);
  EXPECT_NEAR(xyz[1], brightness(rgb), 1e-6);
  const Color back = xyzToRgb(xyz);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], rgb[i], 1e-6);
}

}  // namespace
}  // namespace rad
