// Calibration of the Visible Differences Predictor on small synthetic pictures:
// what must be invisible is, what must be seen is, where it is, and the model
// is symmetric in its two pictures.
#include "pcompare/vdp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace pcompare {
namespace {

constexpr int kSize = 128;
constexpr float kBackgroundCdM2 = 50;

Plane<float> uniform(float cd_m2) { return Plane<float>(kSize, kSize, cd_m2); }

// A square patch of `side` pixels centred in the picture, `factor` times brighter.
Plane<float> withPatch(Plane<float> p, int side, float factor) {
  const int x0 = (p.width - side) / 2, y0 = (p.height - side) / 2;
  for (int y = y0; y < y0 + side; ++y)
    for (int x = x0; x < x0 + side; ++x) p.at(x, y) *= factor;
  return p;
}

// Multiplicative noise, uniform in [-amplitude, amplitude]; mt19937's raw output
// (unlike std::uniform_real_distribution) is the same on every platform.
Plane<float> withNoise(Plane<float> p, float amplitude, uint32_t seed) {
  std::mt19937 rng(seed);
  for (float& v : p.values) v *= 1.0f + amplitude * (2.0f * float(rng()) / 4294967295.0f - 1.0f);
  return p;
}

// A vertical edge: `dark` left of column `edge_x`, `bright` from it on.
Plane<float> edge(int edge_x, float dark, float bright) {
  Plane<float> p(kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) p.at(x, y) = x < edge_x ? dark : bright;
  return p;
}

// Fraction of the pixels with probability >= 0.75 among those for which
// `select(x, y)` holds.
template <typename Select>
double visibleFraction(const Plane<float>& prob, Select select) {
  size_t n = 0, visible = 0;
  for (int y = 0; y < prob.height; ++y)
    for (int x = 0; x < prob.width; ++x)
      if (select(x, y)) ++n, visible += prob.at(x, y) >= 0.75f;
  return n ? double(visible) / double(n) : 0.0;
}

// Chebyshev distance from (x, y) to the centred square patch of `side` pixels.
int distanceToPatch(int x, int y, int side) {
  const int x0 = (kSize - side) / 2, x1 = x0 + side - 1;
  const int dx = x < x0 ? x0 - x : (x > x1 ? x - x1 : 0);
  const int dy = y < x0 ? x0 - y : (y > x1 ? y - x1 : 0);
  return std::max(dx, dy);
}

TEST(Vdp, IdenticalPicturesGiveZero) {
  const Plane<float> a = withNoise(withPatch(uniform(kBackgroundCdM2), 20, 3.0f), 0.2f, 1);
  const VdpResult r = runVdp(a, a, VdpParams{});
  EXPECT_EQ(r.visible_percent, 0.0);
  float max_p = 0;
  for (float p : r.probability.values) max_p = std::max(max_p, p);
  EXPECT_LT(max_p, 0.01f);  // float rounding only: far below 0.75
}

TEST(Vdp, NoiseWellBelowThresholdIsInvisible) {
  // 0.3% per-pixel noise: a tenth of the contrast a trained eye needs at
  // its most sensitive frequency, and spread over all frequencies.
  const Plane<float> a = uniform(kBackgroundCdM2);
  const VdpResult r = runVdp(a, withNoise(a, 0.003f, 7), VdpParams{});
  RecordProperty("visible_percent", std::to_string(r.visible_percent));
  EXPECT_LT(r.visible_percent, 0.5);
}

TEST(Vdp, StrongNoiseIsVisible) {
  // The other side of the same test: 20% noise is plainly seen.
  const Plane<float> a = uniform(kBackgroundCdM2);
  const VdpResult r = runVdp(a, withNoise(a, 0.2f, 7), VdpParams{});
  EXPECT_GT(r.visible_percent, 50.0);
}

TEST(Vdp, BrighterPatchIsDetectedWhereItIs) {
  constexpr int kSide = 16;
  const Plane<float> a = uniform(kBackgroundCdM2), b = withPatch(a, kSide, 1.2f);
  const VdpResult r = runVdp(a, b, VdpParams{});
  const double inside = visibleFraction(r.probability, [](int x, int y) { return distanceToPatch(x, y, kSide) == 0; });
  const double near = visibleFraction(r.probability, [](int x, int y) {
    const int d = distanceToPatch(x, y, kSide);
    return d > 0 && d <= 3;
  });
  const double far = visibleFraction(r.probability, [](int x, int y) { return distanceToPatch(x, y, kSide) >= 24; });
  std::printf("patch: inside %.3f near %.3f far %.4f total %.2f%%\n", inside, near, far, r.visible_percent);
  EXPECT_GT(inside, 0.9);
  EXPECT_GT(near, 0.5);
  EXPECT_LT(far, 0.01);
}

TEST(Vdp, ShiftedEdgeIsDetectedAtTheEdge) {
  const Plane<float> a = edge(63, 20, 80), b = edge(65, 20, 80);
  const VdpResult r = runVdp(a, b, VdpParams{});
  const double at_edge = visibleFraction(r.probability, [](int x, int) { return x >= 63 && x < 65; });
  const double far = visibleFraction(r.probability, [](int x, int) { return x < 40 || x >= 88; });
  std::printf("edge: at %.3f far %.4f total %.2f%%\n", at_edge, far, r.visible_percent);
  EXPECT_GT(at_edge, 0.9);
  EXPECT_LT(far, 0.01);
}

TEST(Vdp, IsSymmetric) {
  const Plane<float> a = withNoise(uniform(kBackgroundCdM2), 0.02f, 3);
  const Plane<float> b = withPatch(withNoise(a, 0.01f, 4), 24, 1.1f);
  const VdpResult ab = runVdp(a, b, VdpParams{}), ba = runVdp(b, a, VdpParams{});
  std::printf("symmetry: %.3f%% vs %.3f%%\n", ab.visible_percent, ba.visible_percent);
  EXPECT_NEAR(ab.visible_percent, ba.visible_percent, 2.0);
  EXPECT_GT(ab.visible_percent, 1.0);  // the test means something
}

TEST(Vdp, SmallPatchContrastsNearThreshold) {
  // A 1% patch is at the edge of visibility, 0.3% invisible, 5% seen: the
  // model's threshold is in the range of human contrast thresholds.
  const Plane<float> a = uniform(kBackgroundCdM2);
  const double low = runVdp(a, withPatch(a, 16, 1.003f), VdpParams{}).visible_percent;
  const double high = runVdp(a, withPatch(a, 16, 1.05f), VdpParams{}).visible_percent;
  std::printf("patch 0.3%%: %.3f%%  5%%: %.3f%%\n", low, high);
  EXPECT_EQ(low, 0.0);
  EXPECT_GT(high, 1.0);
}

TEST(Vdp, GratingThresholdProbe) {
  // Not a pass/fail criterion beyond sanity: prints the contrast at which a
  // 4 cycles/degree grating reaches P = 0.75 at the picture's centre.
  const VdpParams params;
  double threshold = 0;
  for (double c = 0.003; c < 0.1; c *= 1.15) {
    Plane<float> b = uniform(kBackgroundCdM2);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        b.at(x, y) *= float(1 + c * std::sin(2 * std::numbers::pi * 4.0 * x / params.pixels_per_degree));
    // The map follows the grating's phase, so look over one period of the centre row.
    const Plane<float> prob = runVdp(uniform(kBackgroundCdM2), b, params).probability;
    float max_p = 0;
    for (int x = kSize / 2 - 4; x < kSize / 2 + 4; ++x) max_p = std::max(max_p, prob.at(x, kSize / 2));
    if (max_p >= 0.75f) {
      threshold = c;
      break;
    }
  }
  std::printf("4 cpd grating threshold contrast: %.4f\n", threshold);
  EXPECT_GT(threshold, 0.001);
  EXPECT_LT(threshold, 0.02);
}

TEST(Vdp, SizeMismatchThrows) {
  EXPECT_THROW(runVdp(Plane<float>(4, 4, 1), Plane<float>(4, 5, 1), VdpParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace pcompare
