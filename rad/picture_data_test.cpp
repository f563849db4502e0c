#include "rad/picture_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rad/error.h"
#include "rad/reference_test_support.h"
#include "rad/spectrum.h"

namespace rad {
namespace {

using rad::testing::radianceReference;
using rad::testing::readReferenceRows;

Picture smallPicture(int w, int h, const std::vector<std::string>& extra_header = {}) {
  Picture p;
  p.header.lines = {"#?RADIANCE", "FORMAT=32-bit_rle_rgbe"};
  for (const auto& l : extra_header) p.header.add(l);
  p.width = w, p.height = h;
  p.pixels.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) p.at(x, y) = Color(static_cast<float>(x), static_cast<float>(y), 1.f);
  return p;
}

TEST(PictureData, AxesFollowPictureCal) {
  // Wider than high: the height spans 1, the width its ratio.
  DataSet d = pictureData(smallPicture(8, 4), "p");
  ASSERT_EQ(d.dimensions(), 2);
  EXPECT_EQ(d.channels, 3);
  EXPECT_EQ(d.axes[0].count, 4);
  EXPECT_EQ(d.axes[1].count, 8);
  EXPECT_EQ(d.axes[0].extent, 1.f);
  EXPECT_EQ(d.axes[1].extent, 2.f);
  // Higher than wide.
  d = pictureData(smallPicture(4, 10), "p");
  EXPECT_EQ(d.axes[0].extent, 2.5f);
  EXPECT_EQ(d.axes[1].extent, 1.f);
  // The pixel aspect ratio (height over width of a pixel) stretches the height.
  d = pictureData(smallPicture(8, 4, {"PIXASPECT=4"}), "p");
  EXPECT_EQ(d.axes[0].extent, 2.f);
  EXPECT_EQ(d.axes[1].extent, 1.f);
}

TEST(PictureData, FirstPointIsTheBottomLeftPixel) {
  const DataSet d = pictureData(smallPicture(5, 3), "p");
  const std::vector<double> bottom_left = {0.0, 0.0}, top_right = {1.0, 5.0 / 3.0};
  EXPECT_FLOAT_EQ(dataValue(d, bottom_left, 0), 0.f);  // x of the pixel
  EXPECT_FLOAT_EQ(dataValue(d, bottom_left, 1), 2.f);  // its row from the top
  EXPECT_FLOAT_EQ(dataValue(d, top_right, 0), 4.f);
  EXPECT_FLOAT_EQ(dataValue(d, top_right, 1), 0.f);
}

TEST(PictureData, XyzePicturesAreConvertedToRgb) {
  Picture p = smallPicture(2, 2);
  p.header.lines = {"#?RADIANCE", "FORMAT=32-bit_rle_xyze"};
  const DataSet d = pictureData(p, "p");
  const Color rgb = xyzToRgb(p.at(1, 0));
  const std::vector<double> top_right = {1.0, 1.0};
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(dataValue(d, top_right, c), rgb[c]);
}

TEST(PictureData, RefusesWhatRadianceCannotRead) {
  EXPECT_THROW(pictureData(smallPicture(1, 5), "p"), FormatError);
  EXPECT_THROW(pictureData(smallPicture(5, 1), "p"), FormatError);
  try {
    pictureData(smallPicture(4, 4, {"PIXASPECT=0"}), "wall.hdr");
    FAIL() << "accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()), "wall.hdr: bad pixel aspect ratio 0.000000");
  }
}

// colorpict through real rtrace, u = x and v = y (testdata/radiance).
void expectRadianceValues(const std::string& picture, const std::string& reference) {
  const std::string path = radianceReference(picture).string();
  const DataSet d = pictureData(readPictureFile(path), path);
  const auto rows = readReferenceRows(reference);
  ASSERT_GT(rows.size(), 1000u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 5u);
    const std::vector<double> vu = {row[1], row[0]};
    for (int c = 0; c < 3; ++c)
      ASSERT_EQ(static_cast<float>(dataValue(d, vu, c)), static_cast<float>(row[2 + c]))
          << picture << " at " << row[0] << " " << row[1] << " channel " << c;
  }
}

TEST(PictureData, EqualsRadianceStandardOrientation) { expectRadianceValues("pict_std.hdr", "pict_std.out"); }
TEST(PictureData, EqualsRadianceRotated) { expectRadianceValues("pict_rot.hdr", "pict_rot.out"); }
TEST(PictureData, EqualsRadianceWithPixelAspect) { expectRadianceValues("pict_aspect.hdr", "pict_aspect.out"); }

// A hyperspectral picture of w x h pixels and n components: sample k of the
// pixel x columns from the left and y rows from the bottom is x + 10 y + 100 k
// (encoded, so only close to that).
SpectralPicture spectralPicture(int w, int h, int n, const std::vector<std::string>& extra_header = {}) {
  SpectralPicture p;
  p.header.lines = {"#?RADIANCE", "NCOMP=" + std::to_string(n)};
  for (const auto& l : extra_header) p.header.add(l);
  p.resolution = Resolution{kStandardOrientation, w, h};
  p.components = n;
  p.splits = std::array<float, 4>{780, 588, 480, 380};
  p.samples.resize(static_cast<size_t>(w) * h * (n + 1));
  std::vector<float> s(static_cast<size_t>(n));
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < n; ++k) s[static_cast<size_t>(k)] = static_cast<float>(x + 10 * (h - 1 - row) + 100 * k);
      encodeSpectralPixel(s.data(), n, &p.samples[(static_cast<size_t>(row) * w + x) * (n + 1)]);
    }
  return p;
}

TEST(SpectralPictureData, AxesAreGetspecs) {
  DataSet d = spectralPictureData(spectralPicture(8, 4, 8), "s");
  ASSERT_EQ(d.dimensions(), 3);
  EXPECT_EQ(d.channels, 1);
  EXPECT_TRUE(d.common_exponent);
  EXPECT_EQ(d.axes[0].count, 4);
  EXPECT_EQ(d.axes[1].count, 8);
  EXPECT_EQ(d.axes[0].extent, 1.f);
  EXPECT_EQ(d.axes[1].extent, 2.f);
  // Band centres from the longest wavelength down: 755, 705, .. 405 nm.
  EXPECT_EQ(d.axes[2].count, 8);
  EXPECT_EQ(d.axes[2].origin, 755.f);
  EXPECT_EQ(d.axes[2].extent, -350.f);
  EXPECT_TRUE(d.axes[2].points.empty());
  d = spectralPictureData(spectralPicture(4, 8, 5, {"PIXASPECT=0.25"}), "s");
  EXPECT_EQ(d.axes[0].extent, 1.f);
  EXPECT_EQ(d.axes[1].extent, 2.f);
  EXPECT_EQ(d.axes[2].origin, 740.f);
  EXPECT_EQ(d.axes[2].extent, -320.f);
}

TEST(SpectralPictureData, PixelsAreRowsFromTheBottom) {
  const DataSet d = spectralPictureData(spectralPicture(5, 3, 4), "s");
  // At the bottom-left and top-right pixel centres the spectrum is the pixel's own.
  const std::vector<double> bottom_left = {0.0, 0.0}, top_right = {1.0, 5.0 / 3.0};
  const DataSet a = dataVector(d, bottom_left), b = dataVector(d, top_right);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(a.values[static_cast<size_t>(k)], 100 * k, 1.5) << k;
    EXPECT_NEAR(b.values[static_cast<size_t>(k)], 24 + 100 * k, 1.5) << k;
  }
}

TEST(SpectralPictureData, RefusesWhatRadianceRefuses) {
  const auto message = [](const SpectralPicture& p) {
    try {
      (void)spectralPictureData(p, "sky.hsr");
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message(spectralPicture(4, 4, 3)), "sky.hsr: a hyperspectral picture needs more than 3 components, not 3");
  SpectralPicture p = spectralPicture(4, 4, 6);
  p.splits.reset();
  EXPECT_EQ(message(p), "sky.hsr: a hyperspectral picture needs WAVELENGTH_SPLITS= ending at 1 nm or more");
  p.splits = std::array<float, 4>{780, 588, 480, 0.5f};
  EXPECT_EQ(message(p), "sky.hsr: a hyperspectral picture needs WAVELENGTH_SPLITS= ending at 1 nm or more");
  p = spectralPicture(4, 4, 6);
  p.resolution.orientation = kYMajor;  // +Y 4 +X 4
  EXPECT_EQ(message(p), "sky.hsr: a hyperspectral picture must be in the standard orientation (-Y N +X M)");
  EXPECT_EQ(message(spectralPicture(1, 4, 6)), "sky.hsr: a picture read as data needs at least 2 pixels each way, not 1x4");
  EXPECT_EQ(message(spectralPicture(4, 4, 6, {"PIXASPECT=0"})), "sky.hsr: bad pixel aspect ratio 0.000000");
}

// specpict through real rtrace (testdata/radiance), u = x and v = y: the
// interpolated samples themselves (rtrace at the picture's own sampling),
// which must be Radiance's to the last bit of a float, and the RGB at three
// components, through the function of (value, wavelength) given.
template <class Function>
void expectSpecpictValues(const std::string& picture, const std::string& reference, int components, Function f) {
  const std::string path = radianceReference(picture).string();
  const DataSet d = spectralPictureData(readSpectralPictureFile(path), path);
  const auto bands = readReferenceRows(reference + "_bands.out");
  ASSERT_GT(bands.size(), 200u);
  for (const auto& row : bands) {
    ASSERT_EQ(row.size(), 2u + static_cast<size_t>(components));
    const std::vector<double> vu = {row[1], row[0]};
    const DataSet spectrum = dataVector(d, vu);
    for (int k = 0; k < components; ++k)
      ASSERT_EQ(spectrum.values[static_cast<size_t>(k)], static_cast<float>(row[2 + static_cast<size_t>(k)]))
          << picture << " at " << row[0] << " " << row[1] << " sample " << k;
  }
  const auto rows = readReferenceRows(reference + ".out");
  ASSERT_GT(rows.size(), 1000u);
  for (const auto& row : rows) {
    const std::vector<double> vu = {row[1], row[0]};
    const SpectrumSamples s = sampleSpectrum(dataVector(d, vu), SpectrumValues::points);
    std::vector<float> values;
    for (size_t k = 0; k < s.values.size(); ++k) values.push_back(static_cast<float>(f(s.values[k], s.wavelengths[k])));
    const Color ours = spectrumToRgb(values, s.first_edge_nm, s.last_edge_nm);
    const double scale = std::max({std::fabs(row[2]), std::fabs(row[3]), std::fabs(row[4])});
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(ours[c], row[2 + static_cast<size_t>(c)], 1e-6 * scale + 1e-12)
          << picture << " at " << row[0] << " " << row[1] << " channel " << c;
  }
}

const auto kIdentity = [](double v, double) { return v; };

TEST(SpectralPictureData, EqualsRadiance) {
  expectSpecpictValues("spec_std.hsr", "spec_std", 8, kIdentity);
}
TEST(SpectralPictureData, EqualsRadianceOverANarrowBandThroughAFunction) {
  expectSpecpictValues("spec_narrow.hsr", "spec_narrow", 5, [](double v, double w) { return v * (w - 350) / 100; });
}
TEST(SpectralPictureData, EqualsRadianceWithPixelAspectAndMostComponents) {
  expectSpecpictValues("spec_tall.hsr", "spec_tall", 24, kIdentity);
}

}  // namespace
}  // namespace rad
