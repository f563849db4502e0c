#include "pfilt/filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pfilt {
namespace {

double grey(const rad::Color& c) { return rad::brightness(c); }

Image ramp(int w, int h) {
  Image im{w, h, {}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) im.pixels.emplace_back(float(x), float(y), float(x + y));
  return im;
}

Image constant(int w, int h, float v) {
  return Image{w, h, rad::LargeBuffer<rad::Color>(static_cast<size_t>(w) * h, rad::Color(v, v, v))};
}

TEST(BoxFilter, AveragesIntegerBlocks) {
  FilterSettings fs;
  fs.ncols = 2, fs.nrows = 2;
  const Image out = filterImage(ramp(4, 4), fs);
  ASSERT_EQ(out.pixels.size(), 4u);
  EXPECT_FLOAT_EQ(out.row(0)[0][0], 0.5f);
  EXPECT_FLOAT_EQ(out.row(0)[1][0], 2.5f);
  EXPECT_FLOAT_EQ(out.row(1)[0][1], 2.5f);
}

TEST(BoxFilter, EnlargingReplicatesPixels) {
  FilterSettings fs;
  fs.ncols = 8, fs.nrows = 4;
  const Image out = filterImage(ramp(4, 2), fs);
  for (int c = 0; c < 8; ++c) EXPECT_EQ(out.row(3)[c][0], float(c / 2));
  EXPECT_EQ(out.row(3)[0][1], 1.f);
}

TEST(GaussFilter, KeepsAConstantPicture) {
  FilterSettings fs;
  fs.ncols = 10, fs.nrows = 7, fs.radius = 0.6;
  const Image out = filterImage(constant(30, 21, 2.f), fs);
  for (const auto& p : out.pixels) EXPECT_NEAR(p[0], 2.f, 1e-5);
}

TEST(GaussFilter, TableHasAPlateau) {
  const GaussTable g(1.0 / 3, 1.0 / 3, 0.6);  // plateau d0 = 0.0772
  EXPECT_EQ(g(0.0), g(0.07));
  EXPECT_FLOAT_EQ(g(0.0), std::exp(-0.25 / 9 / 0.36));
  EXPECT_FLOAT_EQ(g(1.0), std::exp(-1.0f));
  EXPECT_GT(g(95.0), 0.f);  // past the table's end: continued, not garbage
  EXPECT_LT(g(95.0), 1e-30f);
}

TEST(GaussFilter, WrapsForPanoramas) {
  Image im = constant(12, 6, 0.f);
  for (int y = 0; y < 6; ++y) im.row(y)[11] = rad::Color(9, 9, 9);  // right edge
  FilterSettings fs;
  fs.ncols = 4, fs.nrows = 2, fs.radius = 0.6;
  EXPECT_EQ(filterImage(im, fs).row(0)[0][0], 0.f);
  fs.wrap = true;
  EXPECT_GT(filterImage(im, fs).row(0)[0][0], 0.f);  // the left edge sees it
}

TEST(ThresholdFilter, PreservesEnergyOfAConstantPicture) {
  FilterSettings fs;
  fs.ncols = 20, fs.nrows = 20, fs.radius = 0.6, fs.threshold = 0.25, fs.brightness = grey;
  const Image out = filterImage(constant(40, 40, 1.f), fs);
  // Away from the borders (where normalisation is incomplete) the value holds.
  EXPECT_NEAR(out.row(10)[10][0], 1.f, 0.02);
}

TEST(ThresholdFilter, SpreadsABrightSpeck) {
  Image im = constant(40, 40, 0.1f);
  im.row(20)[20] = rad::Color(1000, 1000, 1000);
  FilterSettings fs;
  fs.ncols = 20, fs.nrows = 20, fs.brightness = grey;
  fs.radius = 0.6;
  const Image gauss = filterImage(im, fs);
  fs.threshold = 0.25;
  const Image spread = filterImage(im, fs);
  EXPECT_LT(spread.row(10)[10][0], gauss.row(10)[10][0]);
  EXPECT_GT(spread.row(10)[14][0], gauss.row(10)[14][0]);
}

}  // namespace
}  // namespace pfilt
