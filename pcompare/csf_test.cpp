#include "pcompare/csf.h"

#include <gtest/gtest.h>

#include <numbers>

namespace pcompare {
namespace {

TEST(Csf, BandPassWithPeakAtAFewCyclesPerDegree) {
  ViewingConditions v;
  v.adapt_cd_m2 = 100;
  double best = 0, best_rho = 0;
  for (double rho = 0.25; rho < 60; rho *= 1.05) {
    const double s = dalyCsf(rho, 0, v);
    if (s > best) best = s, best_rho = rho;
  }
  EXPECT_GT(best_rho, 2.0);
  EXPECT_LT(best_rho, 6.0);
  EXPECT_GT(best, 150.0);  // peak threshold contrast well under 1%
  EXPECT_LT(best, 300.0);
  EXPECT_EQ(dalyCsf(0, 0, v), 0.0);
  EXPECT_LT(dalyCsf(50, 0, v), 5.0);
}

TEST(Csf, ObliqueEffectAndDimLight) {
  ViewingConditions bright, dim;
  bright.adapt_cd_m2 = 100, dim.adapt_cd_m2 = 0.1;
  EXPECT_LT(dalyCsf(10, std::numbers::pi / 4, bright), dalyCsf(10, 0, bright));
  EXPECT_NEAR(dalyCsf(10, std::numbers::pi / 2, bright), dalyCsf(10, 0, bright), 1e-9);
  EXPECT_LT(dalyCsf(4, 0, dim), 0.5 * dalyCsf(4, 0, bright));
}

TEST(Csf, GridIsEven) {
  ViewingConditions v;
  const int w = 12, h = 10;
  const std::vector<float> g = csfGrid(w, h, v);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) EXPECT_NEAR(g[y * w + x], g[((h - y) % h) * w + (w - x) % w], 1e-3);
  EXPECT_EQ(g[0], 0.0f);
}

}  // namespace
}  // namespace pcompare
