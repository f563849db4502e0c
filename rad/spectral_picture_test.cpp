#include "rad/spectral_picture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rad/error.h"
#include "rad/reference_test_support.h"

namespace rad {
namespace {

using rad::testing::radianceReference;

std::vector<uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

SpectralPicture readBytes(const std::vector<uint8_t>& bytes, const std::string& name = "s.hsr") {
  ByteInput in(bytes, name);
  return readSpectralPicture(in);
}

std::string errorOf(const std::vector<uint8_t>& bytes, const std::string& name = "s.hsr") {
  try {
    (void)readBytes(bytes, name);
  } catch (const FormatError& e) {
    return e.what();
  }
  return "(accepted)";
}

// A picture of w x h pixels and n components whose sample k of pixel p is
// (p + 1) * (k + 1) / 8, encoded as Radiance encodes it.
SpectralPicture made(int w, int h, int n) {
  SpectralPicture pic;
  pic.header.lines = {"#?RADIANCE", "NCOMP=" + std::to_string(n), "WAVELENGTH_SPLITS= 780 588 480 380",
                      "FORMAT=Radiance_spectra"};
  pic.resolution = Resolution{kStandardOrientation, w, h};
  pic.components = n;
  pic.splits = std::array<float, 4>{780, 588, 480, 380};
  pic.samples.resize(static_cast<size_t>(w) * h * (n + 1));
  std::vector<float> s(static_cast<size_t>(n));
  for (size_t p = 0; p < pic.pixelCount(); ++p) {
    for (int k = 0; k < n; ++k) s[static_cast<size_t>(k)] = static_cast<float>((p + 1) * (k + 1)) / 8.f;
    encodeSpectralPixel(s.data(), n, &pic.samples[p * (n + 1)]);
  }
  return pic;
}

TEST(SpectralPicture, ReadsWhatRtraceWrote) {
  const SpectralPicture pic = readSpectralPictureFile(radianceReference("spec_std.hsr").string());
  EXPECT_EQ(pic.components, 8);
  ASSERT_TRUE(pic.splits.has_value());
  EXPECT_EQ(*pic.splits, (std::array<float, 4>{780, 588, 480, 380}));
  EXPECT_EQ(pic.resolution, (Resolution{kStandardOrientation, 7, 5}));
  EXPECT_EQ(pic.samples.size(), 7u * 5u * 9u);
  // hsr.cal is black beyond x = 0.9 (the last column), and bright elsewhere.
  for (int row = 0; row < 5; ++row) {
    const size_t last = static_cast<size_t>(row) * 7 + 6;
    for (int k = 0; k < 8; ++k) EXPECT_EQ(pic.value(last, k), 0.f);
    EXPECT_GT(pic.value(last - 1, 0) + pic.value(last - 1, 7), 1.f);
  }
  const SpectralPicture narrow = readSpectralPictureFile(radianceReference("spec_narrow.hsr").string());
  EXPECT_EQ(narrow.components, 5);
  EXPECT_EQ(*narrow.splits, (std::array<float, 4>{680, 588, 480, 420}));
  const SpectralPicture tall = readSpectralPictureFile(radianceReference("spec_tall.hsr").string());
  EXPECT_EQ(tall.components, 24);
  EXPECT_DOUBLE_EQ(tall.header.pixelAspect(), 0.6);
}

TEST(SpectralPicture, SamplesDecodeAsRadiancesRealPixels) {
  SpectralPicture pic = made(2, 2, 4);
  const uint8_t px[5] = {128, 64, 0, 255, 129};  // exponent 129: mantissa / 256 * 2
  std::copy(px, px + 5, pic.samples.begin());
  EXPECT_EQ(pic.value(0, 0), 128.5f / 128.f);
  EXPECT_EQ(pic.value(0, 1), 64.5f / 128.f);
  EXPECT_EQ(pic.value(0, 2), 0.5f / 128.f);
  EXPECT_EQ(pic.value(0, 3), 255.5f / 128.f);
  pic.samples[4] = 0;  // a zero exponent is black whatever the mantissas
  EXPECT_EQ(pic.value(0, 0), 0.f);
}

TEST(SpectralPicture, EncodesAsRadianceDoes) {
  // The largest sample sets the exponent; each mantissa is truncated.
  const float s[4] = {3.f, 1.f, -2.f, 0.2f};
  uint8_t out[5];
  encodeSpectralPixel(s, 4, out);
  EXPECT_EQ(out[4], 130);  // 3 = 0.75 * 2^2
  EXPECT_EQ(out[0], 192);
  EXPECT_EQ(out[1], 64);
  EXPECT_EQ(out[2], 0);
  EXPECT_EQ(out[3], 12);  // 0.2 * 64 = 12.8
  const float dark[4] = {0, 0, 1e-33f, 0};
  encodeSpectralPixel(dark, 4, out);
  for (const uint8_t b : out) EXPECT_EQ(b, 0);
}

TEST(SpectralPicture, RoundTrips) {
  for (const int n : {3, 4, 24}) {
    const SpectralPicture pic = made(20, 3, n);  // 20 pixels: run-length scanlines at three components
    const SpectralPicture back = readBytes(encodeSpectralPicture(pic));
    EXPECT_EQ(back.components, n);
    EXPECT_EQ(back.resolution, pic.resolution);
    EXPECT_EQ(back.samples, pic.samples) << n;
    EXPECT_NEAR(back.value(59, n - 1), 60.0 * n / 8, 60.0 * n / 8 / 128);
  }
}

TEST(SpectralPicture, HeaderWithoutFormatOrSplitsIsRead) {
  const SpectralPicture pic = readBytes(bytesOf(std::string("#?RADIANCE\nNCOMP=4\n\n-Y 1 +X 2\n") +
                                                std::string(10, '\x81')));
  EXPECT_EQ(pic.components, 4);
  EXPECT_FALSE(pic.splits.has_value());
  EXPECT_EQ(pic.value(1, 3), 129.5f / 128.f);
}

TEST(SpectralPicture, RefusesBadHeadersWithTheirLine) {
  const std::string tail = "\n\n-Y 1 +X 1\n\x80\x80\x80\x80\x80";
  EXPECT_EQ(errorOf(bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nNCOMP=4" + tail)),
            "s.hsr:2: not a hyperspectral picture (FORMAT=32-bit_rle_rgbe, expected Radiance_spectra)");
  EXPECT_EQ(errorOf(bytesOf("#?RADIANCE\nx\nNCOMP=2" + tail)), "s.hsr:3: NCOMP=2: a spectral picture has 3 to 24 components");
  EXPECT_EQ(errorOf(bytesOf("#?RADIANCE\nNCOMP=25" + tail)), "s.hsr:2: NCOMP=25: a spectral picture has 3 to 24 components");
  EXPECT_EQ(errorOf(bytesOf("#?RADIANCE\nNCOMP=4x" + tail)), "s.hsr:2: bad NCOMP= line \"NCOMP=4x\"");
  EXPECT_EQ(errorOf(bytesOf("#?RADIANCE\nNCOMP=4\nWAVELENGTH_SPLITS= 780 588 480" + tail)),
            "s.hsr:3: bad WAVELENGTH_SPLITS= line \"WAVELENGTH_SPLITS= 780 588 480\"");
  EXPECT_EQ(errorOf(bytesOf("not a picture\n")).rfind("s.hsr", 0), 0u);
}

TEST(SpectralPicture, RefusesTruncatedOrHugePixelDataBeforeAllocating) {
  const std::string head = "#?RADIANCE\nNCOMP=8\nFORMAT=Radiance_spectra\n\n";
  EXPECT_EQ(errorOf(bytesOf(head + "-Y 2 +X 2\n" + std::string(35, '\x80'))),
            "s.hsr: declared size 2x2 with 8 components needs 36 bytes of pixel data, but only 35 remain "
            "(truncated file?)");
  EXPECT_EQ(errorOf(bytesOf(head + "-Y 30000 +X 30000\n")),
            "s.hsr: picture of 30000x30000 pixels of 8 components is larger than the limit of 1073741824 bytes");
  EXPECT_NE(errorOf(bytesOf(head + "-Y 2 X 2\n")).find("bad resolution line"), std::string::npos);
  EXPECT_EQ(errorOf(bytesOf(head)), "s.hsr: missing resolution line");
}

}  // namespace
}  // namespace rad
