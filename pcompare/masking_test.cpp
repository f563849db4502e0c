#include "pcompare/masking.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pcompare {
namespace {

TEST(Masking, ThresholdElevation) {
  EXPECT_NEAR(thresholdElevation(0, 0.7), 1.0, 1e-12);
  // At s = Q = 0.7: Te = (1 + m^2.8)^(1/4).
  EXPECT_NEAR(thresholdElevation(1, 0.7), std::pow(2.0, 0.25), 1e-6);
  EXPECT_NEAR(thresholdElevation(100, 0.7), std::pow(1 + std::pow(100.0, 2.8), 0.25), 1e-3);
  // s = 1: masking from 1/W of threshold, Te -> W m.
  EXPECT_NEAR(thresholdElevation(100, 1.0), 600.0, 0.1);
  EXPECT_EQ(mutualThresholdElevation(5, 0, 0.7), 1.0);  // no mask in one picture: no masking
  EXPECT_EQ(mutualThresholdElevation(-5, 3, 0.7), thresholdElevation(3, 0.7));
}

TEST(Masking, PsychometricFunction) {
  EXPECT_EQ(detectionProbability(0, 1, 3.5), 0.0);
  EXPECT_NEAR(detectionProbability(1, 1, 3.5), 1 - std::exp(-1.0), 1e-6);
  EXPECT_NEAR(detectionProbability(-2, 2, 3.5), 1 - std::exp(-1.0), 1e-6);
  EXPECT_GT(detectionProbability(1.1, 1, 3.5), 0.75);  // 0.75 at about 1.1 thresholds
  EXPECT_LT(detectionProbability(1.0, 1, 3.5), 0.75);
}

TEST(Masking, EnvelopeOfAGratingIsFlat) {
  Plane<float> g(64, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 64; ++x) g.at(x, y) = std::sin(2 * 3.14159265f * x / 8);
  const Plane<float> e = maskEnvelope(g, 4);
  for (int x = 16; x < 48; ++x) EXPECT_NEAR(e.at(x, 2), std::sqrt(0.5f), 0.05f) << x;
  const Plane<float> same = maskEnvelope(g, 0);
  EXPECT_NEAR(same.at(2, 0), std::abs(g.at(2, 0)), 1e-6f);
}

}  // namespace
}  // namespace pcompare
