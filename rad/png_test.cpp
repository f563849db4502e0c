#include "rad/png.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rad/error.h"
#include "rad/test_support.h"

namespace rad {
namespace {

Picture flat(int w, int h, Color c) {
  Picture p;
  p.width = w, p.height = h;
  p.file_resolution = {kStandardOrientation, w, h};
  p.pixels.assign(static_cast<size_t>(w) * h, c);
  p.header.lines = {"#?RADIANCE", "FORMAT=32-bit_rle_rgbe"};
  return p;
}

TEST(Png, SrgbCurveValues) {
  EXPECT_EQ(srgbEncode(0.0), 0.0);
  EXPECT_EQ(srgbEncode(1.0), 1.0);
  EXPECT_EQ(srgbEncode(-1.0), 0.0);
  EXPECT_EQ(srgbEncode(7.0), 1.0);
  EXPECT_EQ(srgbEncode(NAN), 0.0);
  EXPECT_NEAR(srgbEncode(0.0031308), 0.0404499, 1e-6);  // the linear segment's end
  EXPECT_NEAR(srgbEncode(0.002), 0.02584, 1e-6);        // 12.92 * x
  EXPECT_NEAR(srgbEncode(0.18), 0.461356, 1e-5);
  EXPECT_NEAR(srgbEncode(0.5), 0.735357, 1e-5);
  // Well-known 8-bit codes.
  EXPECT_EQ(srgbByte(0.18), 118);
  EXPECT_EQ(srgbByte(0.5), 188);
  EXPECT_EQ(srgbByte(0.2158605), 128);
  EXPECT_EQ(srgbByte(1e-4), 0);
  EXPECT_EQ(srgbByte(2.0), 255);
  // The two pieces meet: continuous at the threshold.
  EXPECT_NEAR(12.92 * 0.0031308, 1.055 * std::pow(0.0031308, 1 / 2.4) - 0.055, 1e-6);
}

TEST(Png, ParseExposure) {
  EXPECT_DOUBLE_EQ(parseExposure("2"), 2.0);
  EXPECT_DOUBLE_EQ(parseExposure("0.25"), 0.25);
  EXPECT_DOUBLE_EQ(parseExposure("+2"), 4.0);
  EXPECT_DOUBLE_EQ(parseExposure("-1"), 0.5);
  EXPECT_DOUBLE_EQ(parseExposure("+0"), 1.0);
  for (const char* bad : {"", "x", "2x", "0", "-", "+inf", "nan", "1e999"})
    EXPECT_THROW(parseExposure(bad), FormatError) << bad;
}

TEST(Png, AutoExposureMapsLogAverageToMiddleGrey) {
  Picture p = flat(4, 1, Color{});
  // brightness 1 and 4 (grey pixels): log-average 2; black pixels are ignored.
  p.pixels[0] = Color{1, 1, 1};
  p.pixels[1] = Color{4, 4, 4};
  EXPECT_NEAR(autoExposure(p), 0.18 / 2.0, 1e-9);
  // Independent of a header EXPOSURE: it scales what is stored.
  p.header.lines.insert(p.header.lines.begin() + 1, "EXPOSURE=8");
  EXPECT_NEAR(autoExposure(p), 0.09, 1e-9);
  EXPECT_EQ(autoExposure(flat(3, 3, Color{})), 1.0);
}

TEST(Png, EncodeDecode) {
  Picture p = flat(3, 2, Color{});
  p.at(0, 0) = Color{0.18f, 0.5f, 1.0f};
  p.at(2, 1) = Color{4.f, 0.f, 0.001f};
  const Rgb8Image img = decodePng(encodePng(p, 1.0), "t.png");
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  ASSERT_EQ(img.rgb.size(), 18u);
  EXPECT_EQ(img.rgb[0], 118);
  EXPECT_EQ(img.rgb[1], 188);
  EXPECT_EQ(img.rgb[2], 255);
  EXPECT_EQ(img.rgb[3 * 5 + 0], 255);  // (2, 1): clamped
  EXPECT_EQ(img.rgb[3 * 5 + 1], 0);
  EXPECT_EQ(img.rgb[3 * 5 + 2], srgbByte(0.001));
  // The multiplier applies before the curve.
  const Rgb8Image half = decodePng(encodePng(p, 0.5), "t.png");
  EXPECT_EQ(half.rgb[1], srgbByte(0.25));
}

TEST(Png, XyzeIsConvertedToRgb) {
  const Color rgb{0.2f, 0.4f, 0.1f};
  Picture p = flat(1, 1, rgbToXyz(rgb));
  p.header.lines = {"#?RADIANCE", "FORMAT=32-bit_rle_xyze"};
  const auto bytes = toSrgb8(p, 1.0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(bytes[k], srgbByte(rgb[k])) << k;
}

TEST(Png, CorruptPngThrows) {
  const auto good = encodePng(flat(8, 8, Color{0.3f, 0.3f, 0.3f}), 1.0);
  EXPECT_THROW(decodePng({}, "e.png"), FormatError);
  EXPECT_THROW(decodePng(std::vector<uint8_t>(good.begin(), good.begin() + 20), "e.png"), FormatError);
  EXPECT_THROW(encodePng(flat(0, 0, Color{}), 1.0), FormatError);
}

TEST(Png, EncodesReadyPixels) {
  Rgb8Image image{3, 2, {}};
  for (int i = 0; i < 18; ++i) image.rgb.push_back(static_cast<uint8_t>(i * 14));
  const Rgb8Image back = decodePng(encodePng(image), "mem");
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgb, image.rgb);
  image.rgb.pop_back();
  EXPECT_THROW(encodePng(image), FormatError);
  EXPECT_THROW(encodePng(Rgb8Image{}), FormatError);
}

}  // namespace
}  // namespace rad
