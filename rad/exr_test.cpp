#include "rad/exr.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "rad/error.h"
#include "rad/picture.h"
#include "rad/test_support.h"

namespace rad {
namespace {

namespace fs = std::filesystem;

// Every value an RGBE pixel can decode to is exact in float; make a spread of them.
LargeBuffer<Color> rgbeValues(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> mant(0.f, 1.f);
  std::uniform_int_distribution<int> ex(-20, 20);
  LargeBuffer<Color> v(static_cast<size_t>(n));
  for (auto& c : v) {
    const float s = std::ldexp(1.f, ex(rng));
    c = decodeRgbe(encodeRgbe(Color{mant(rng) * s, mant(rng) * s, mant(rng) * s}));
  }
  return v;
}

TEST(Exr, FloatRoundTripIsExact) {
  const int w = 7, h = 5;
  const auto px = rgbeValues(w * h, 1);
  const auto bytes = encodeExr(w, h, {{"", px}});
  const ExrImage img = decodeExr(bytes, "mem.exr");
  EXPECT_EQ(img.width, w);
  EXPECT_EQ(img.height, h);
  EXPECT_EQ(img.stored_type, ExrPixelType::kFloat);
  EXPECT_EQ(img.pixels, px);
  for (size_t i = 0; i < px.size(); ++i) EXPECT_EQ(encodeRgbe(img.pixels[i]), encodeRgbe(px[i]));
  EXPECT_EQ(img.channel_names, (std::vector<std::string>{"B", "G", "R"}));
}

TEST(Exr, HalfPrecisionWithinBounds) {
  const int w = 16, h = 16;
  auto px = rgbeValues(w * h, 2);
  px[0] = Color{1e5f, 70000.f, 65504.f};  // beyond half: clamped, not infinite
  px[1] = Color{0.f, 1e-9f, 3e-5f};        // below half's normal range
  ExrWriteOptions o;
  o.type = ExrPixelType::kHalf;
  const ExrImage img = decodeExr(encodeExr(w, h, {{"", px}}, {}, o), "half.exr");
  EXPECT_EQ(img.stored_type, ExrPixelType::kHalf);
  EXPECT_EQ(img.pixels[0], (Color{kHalfMax, kHalfMax, kHalfMax}));
  for (size_t i = 1; i < px.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const float v = px[i][k], got = img.pixels[i][k];
      ASSERT_TRUE(std::isfinite(got));
      if (v >= kHalfMax) {
        EXPECT_EQ(got, kHalfMax);
        continue;
      }
      // Half keeps 11 significant bits: relative error <= 2^-11 for normal
      // values, absolute error <= 2^-25 (half the smallest subnormal) below.
      EXPECT_LE(std::fabs(got - v), std::max(v * std::ldexp(1.f, -11), std::ldexp(1.f, -25)))
          << i << " " << k << " " << v;
    }
}

TEST(Exr, NamedLayersAndChannels) {
  const int w = 4, h = 3;
  const auto a = rgbeValues(w * h, 3), b = rgbeValues(w * h, 4), c = rgbeValues(w * h, 5);
  std::vector<float> samples(w * h);
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = static_cast<float>(i * 3);
  const auto bytes =
      encodeExr(w, h, {{"combined", a}, {"direct", b}, {"indirect", c}}, {{"samples", samples}});
  const ExrImage plain = decodeExr(bytes, "l.exr");
  EXPECT_EQ(plain.pixels, a);  // the first layer is the plain R, G, B
  EXPECT_EQ(decodeExr(bytes, "l.exr", "direct").pixels, b);
  EXPECT_EQ(decodeExr(bytes, "l.exr", "indirect").pixels, c);
  EXPECT_EQ(decodeExrChannel(bytes, "l.exr", "samples"), samples);
  EXPECT_EQ(exrRgbLayers(plain.channel_names),
            (std::vector<std::string>{"", "direct", "indirect"}));
  try {
    decodeExr(bytes, "l.exr", "nosuch");
    FAIL() << "no error for a missing layer";
  } catch (const FormatError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("l.exr: OpenEXR file has no channel nosuch.R, nosuch.G, nosuch.B"), std::string::npos) << m;
    EXPECT_NE(m.find("direct"), std::string::npos) << m;
  }
  EXPECT_THROW(decodeExrChannel(bytes, "l.exr", "depth"), FormatError);
}

TEST(Exr, GreyLayerReadsAsRgb) {
  // A file with only Y: write it as a channel named "Y".
  const int w = 2, h = 2;
  const std::vector<Color> dummy(w * h);
  std::vector<float> y = {0.f, 1.f, 2.f, 4.f};
  // The RGB layer must come first; put it under a name so the plain layer is Y only.
  const auto bytes = encodeExr(w, h, {{"", dummy}}, {{"grey.Y", y}});
  const ExrImage img = decodeExr(bytes, "g.exr", "grey");
  for (size_t i = 0; i < y.size(); ++i) EXPECT_EQ(img.pixels[i], (Color{y[i], y[i], y[i]}));
}

TEST(Exr, AttributesRoundTrip) {
  const std::vector<Color> px(6, Color{1, 2, 3});
  ExrWriteOptions o;
  o.primaries = Primaries{0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
  o.pixel_aspect = 0.5;
  const ExrImage img = decodeExr(encodeExr(3, 2, {{"", px}}, {}, o), "a.exr");
  ASSERT_TRUE(img.primaries);
  EXPECT_EQ(*img.primaries, *o.primaries);
  EXPECT_DOUBLE_EQ(img.pixel_aspect, 0.5);
  const ExrImage std_img = decodeExr(encodeExr(3, 2, {{"", px}}), "s.exr");
  ASSERT_TRUE(std_img.primaries);
  EXPECT_EQ(*std_img.primaries, kStandardPrimaries);
}

TEST(Exr, BadArgumentsThrow) {
  const std::vector<Color> px(6);
  EXPECT_THROW(encodeExr(3, 2, {}), FormatError);
  EXPECT_THROW(encodeExr(4, 2, {{"", px}}), FormatError);
  EXPECT_THROW(encodeExr(3, 2, {{"", px}, {"", px}}), FormatError);
  EXPECT_THROW(encodeExr(3, 2, {{"", px}, {"x", px}, {"x", px}}), FormatError);
  EXPECT_THROW(encodeExr(3, 2, {{"", px}}, {{"R", std::vector<float>(6)}}), FormatError);
}

TEST(Exr, CorruptFilesThrowFormatErrorWithName) {
  const LargeBuffer<Color> px = rgbeValues(64 * 64, 6);
  const auto good = encodeExr(64, 64, {{"", px}});
  std::vector<std::vector<uint8_t>> bad = {
      {},
      {'n', 'o', 't', ' ', 'e', 'x', 'r'},
      std::vector<uint8_t>(good.begin(), good.begin() + good.size() / 2),  // truncated
      std::vector<uint8_t>(good.begin(), good.begin() + 40),
  };
  auto flipped = good;  // damaged compressed data
  for (size_t i = flipped.size() / 2; i < flipped.size(); i += 7) flipped[i] ^= 0x5a;
  bad.push_back(flipped);
  for (size_t k = 0; k < bad.size(); ++k) {
    try {
      const ExrImage img = decodeExr(bad[k], "broken.exr");
      // OpenEXR may decode damaged pixel data without noticing; it must not crash.
      EXPECT_EQ(k, bad.size() - 1) << "case " << k << " decoded";
    } catch (const FormatError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("broken.exr: ", 0), 0u) << e.what();
    }
  }
}

TEST(Exr, WriteFileLeavesNoPartialFile) {
  const fs::path dir = fs::temp_directory_path() / ("exr_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const LargeBuffer<Color> px(6, Color{1, 1, 1});
  const fs::path ok = dir / "ok.exr";
  writeExrFile(ok.string(), 3, 2, {{"", px}});
  EXPECT_EQ(readExrFile(ok.string()).pixels, px);
  const fs::path bad = dir / "bad.exr";
  EXPECT_THROW(writeExrFile(bad.string(), 4, 2, {{"", px}}), FormatError);
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_THROW(writeExrFile((dir / "nodir" / "x.exr").string(), 3, 2, {{"", px}}), IoError);
  EXPECT_THROW(readExrFile((dir / "missing.exr").string()), IoError);
  fs::remove_all(dir);
}

TEST(Exr, SharedPictureRoundTrip) {
  RAD_REQUIRE_SHARED("reference/cornell_ref512.hdr");
  const Picture pic = readPictureFile((testing::sharedDir() / "reference/cornell_ref512.hdr").string());
  const ExrImage img = decodeExr(encodeExr(pic.width, pic.height, {{"", pic.pixels}}), "c.exr");
  ASSERT_EQ(img.pixels.size(), pic.pixels.size());
  for (size_t i = 0; i < pic.pixels.size(); ++i)
    ASSERT_EQ(encodeRgbe(img.pixels[i]), encodeRgbe(pic.pixels[i])) << i;
}

}  // namespace
}  // namespace rad
