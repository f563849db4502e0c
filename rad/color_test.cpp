#include "rad/color.h"

#include <gtest/gtest.h>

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
