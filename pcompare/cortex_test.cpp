#include "pcompare/cortex.h"

#include <gtest/gtest.h>

#include <numbers>

namespace pcompare {
namespace {

TEST(Cortex, RadialBandsSumToOne) {
  for (double rho = 0; rho < 0.66; rho += 0.001) {
    double sum = 0;
    for (int b = 1; b <= kRadialBands; ++b) {
      const double d = domFilter(b, rho);
      EXPECT_GE(d, 0.0);
      EXPECT_LE(d, 1.0 + 1e-12);
      sum += d;
    }
    // The base band's Gaussian and mesa_4 overlap a little, so the sum wobbles
    // around 1 at the lowest frequencies only.
    EXPECT_NEAR(sum, 1.0, rho < 0.05 ? 0.1 : 1e-9) << rho;
  }
}

TEST(Cortex, FansSumToOneAndAreSymmetric) {
  for (double theta = -std::numbers::pi; theta <= std::numbers::pi; theta += 0.01) {
    double sum = 0;
    for (int o = 0; o < kOrientations; ++o) {
      sum += fanFilter(o, theta);
      EXPECT_NEAR(fanFilter(o, theta), fanFilter(o, theta + std::numbers::pi), 1e-9);
    }
    EXPECT_NEAR(sum, 1.0, 1e-9) << theta;
  }
  EXPECT_NEAR(fanFilter(3, 0), 1.0, 1e-12);  // orientation 3 is centred on 0 degrees
  EXPECT_NEAR(fanFilter(0, std::numbers::pi / 2), 1.0, 1e-12);
}

TEST(Cortex, BankHasAllChannels) {
  const CortexBank bank = makeCortexBank(16, 8);
  EXPECT_EQ(bank.dom.size(), size_t(kRadialBands));
  EXPECT_EQ(bank.fan.size(), size_t(kOrientations));
  EXPECT_EQ(kChannels, 31);
}

}  // namespace
}  // namespace pcompare
