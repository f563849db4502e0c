#include "rad/picture_data.h"

#include <gtest/gtest.h>

#include <vector>

#include "rad/error.h"
#include "rad/reference_test_support.h"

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

}  // namespace
}  // namespace rad
