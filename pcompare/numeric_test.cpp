#include "pcompare/numeric.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pcompare {
namespace {

TEST(Numeric, HandComputedFigures) {
  // Reference: four pixels of 10 cd/m^2. Test: one pixel 20, the rest 10.
  Plane<double> ref(2, 2, 10.0), test(2, 2, 10.0);
  test.at(1, 0) = 20.0;
  const NumericFigures f = compareNumeric(test, ref, 0.05);
  EXPECT_DOUBLE_EQ(f.mean_test_cd_m2, 12.5);
  EXPECT_DOUBLE_EQ(f.mean_ref_cd_m2, 10.0);
  EXPECT_DOUBLE_EQ(f.mean_ratio, 1.25);
  EXPECT_DOUBLE_EQ(f.rmse_cd_m2, 5.0);  // sqrt(100 / 4)
  EXPECT_DOUBLE_EQ(f.rel_rmse, 0.5);
  EXPECT_DOUBLE_EQ(f.max_diff_cd_m2, 10.0);
  EXPECT_DOUBLE_EQ(f.max_rel, 1.0);
  EXPECT_DOUBLE_EQ(f.within, 0.75);
  // rel = {0, 1, 0, 0}: numpy.percentile(.., 95) = 0.85 (position 2.85 of 0..3).
  EXPECT_NEAR(f.p95_rel, 0.85, 1e-12);
  EXPECT_EQ(formatHdrcmpLine(f), "mean_ratio=1.2500 within0.05=0.7500 rel_rmse=0.5000 p95_rel=0.8500 size=2x2");
}

TEST(Numeric, DarkPixelsUseTheFloor) {
  // A black reference pixel: its relative difference is taken against 1% of
  // the reference mean, not against 0.
  Plane<double> ref(2, 1), test(2, 1);
  ref.values = {0.0, 200.0}, test.values = {1.0, 200.0};
  const NumericFigures f = compareNumeric(test, ref, 0.05);
  EXPECT_DOUBLE_EQ(f.max_rel, 1.0);  // |1 - 0| / (0.01 * 100)
  EXPECT_DOUBLE_EQ(f.within, 0.5);
}

TEST(Numeric, IdenticalImages) {
  Plane<double> a(3, 3, 5.0);
  const NumericFigures f = compareNumeric(a, a, 0.0);
  EXPECT_EQ(f.mean_ratio, 1.0);
  EXPECT_EQ(f.rel_rmse, 0.0);
  EXPECT_EQ(f.max_rel, 0.0);
  EXPECT_EQ(f.within, 1.0);
}

TEST(Numeric, ReduceLikeHdrcmp) {
  // 5x4 to 2 cells: cells of 4/2=2 rows by 5/2=2 columns, the fifth column dropped.
  Plane<double> p(5, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) p.at(x, y) = 10 * y + x;
  const Plane<double> r = reduceToCells(p, 2);
  ASSERT_EQ(r.width, 2);
  ASSERT_EQ(r.height, 2);
  EXPECT_DOUBLE_EQ(r.at(0, 0), (0 + 1 + 10 + 11) / 4.0);
  EXPECT_DOUBLE_EQ(r.at(1, 1), (22 + 23 + 32 + 33) / 4.0);
  EXPECT_EQ(reduceToCells(p, 0).width, 5);
  EXPECT_EQ(reduceToCells(p, 100).width, 5);  // cells of at least one pixel
}

TEST(Numeric, PercentileMatchesNumpy) {
  EXPECT_DOUBLE_EQ(percentileLinear({1, 2, 3, 4}, 95), 3.85);
  EXPECT_DOUBLE_EQ(percentileLinear({4, 1, 3, 2}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentileLinear({7}, 95), 7);
  EXPECT_DOUBLE_EQ(percentileLinear({1, 2, 3, 4, 5}, 100), 5);
}

TEST(Numeric, SizeMismatchThrows) {
  EXPECT_THROW(compareNumeric(Plane<double>(2, 2), Plane<double>(2, 3), 0.05), std::invalid_argument);
}

}  // namespace
}  // namespace pcompare
