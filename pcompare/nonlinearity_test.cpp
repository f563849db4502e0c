#include "pcompare/nonlinearity.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pcompare {
namespace {

TEST(Nonlinearity, ResponseIsCompressiveAndBounded) {
  double last = -1;
  for (double l = 1e-3; l < 1e6; l *= 3) {
    const double r = amplitudeResponse(l, l);
    EXPECT_GT(r, last);
    EXPECT_LT(r, 1.0);
    last = r;
  }
  EXPECT_EQ(amplitudeResponse(0, 0), 0.0);
  // Half response where L = (c1 L)^b, i.e. L^(1-b) = c1^b.
  const double half = std::pow(std::pow(kDalyC1, kDalyB), 1 / (1 - kDalyB));
  EXPECT_NEAR(amplitudeResponse(half, half), 0.5, 1e-12);
}

TEST(Nonlinearity, GainIsTheLogLogSlope) {
  for (double l : {0.1, 1.0, 50.0, 1e4}) {
    const double h = 1e-5;
    const double slope = (std::log(amplitudeResponse(l * std::exp(h), l * std::exp(h))) -
                          std::log(amplitudeResponse(l * std::exp(-h), l * std::exp(-h)))) / (2 * h);
    EXPECT_NEAR(localResponseGain(l), slope, 1e-6) << l;
  }
}

TEST(Nonlinearity, NormalisedResponseHasUnitContrastGainAtAdaptation) {
  // A 1% luminance step at the adaptation level is a 1% response step.
  for (Adaptation mode : {Adaptation::kLocal, Adaptation::kGlobal}) {
    Plane<float> l(2, 1);
    l.values = {50.0f, 50.5f};
    const Plane<float> r = normalisedResponse(l, 50.0, mode);
    EXPECT_NEAR(r.values[1] - r.values[0], 0.01, 2e-4);
  }
}

TEST(Nonlinearity, AdaptationIsTheSharedLogMean) {
  Plane<float> a(1, 1, 10.0f), b(1, 1, 1000.0f);
  EXPECT_NEAR(adaptationLuminance(a, b), 100.0, 1e-3);
  EXPECT_EQ(adaptationLuminance(a, b), adaptationLuminance(b, a));
}

}  // namespace
}  // namespace pcompare
