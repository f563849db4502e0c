#include "pfilt/stars.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pfilt {
namespace {

TEST(Lrand48, MatchesUnseededGlibcSequence) {
  Lrand48 rng;
  EXPECT_EQ(rng.next(), 0);
  EXPECT_EQ(rng.next(), 2116118);
  EXPECT_EQ(rng.next(), 89401895);
  EXPECT_EQ(rng.next(), 379337186);
  EXPECT_EQ(rng.below(3), 1);  // 782977366 * 3 >> 31
}

TEST(QuantisedCos, RoundsTheAngle) {
  EXPECT_EQ(quantisedCos(0), 1.0);
  EXPECT_EQ(quantisedCos(-1.0), quantisedCos(1.0));
  EXPECT_NEAR(quantisedCos(std::numbers::pi), -1.0, 1e-15);
  EXPECT_NEAR(quantisedTan(std::numbers::pi / 4), 1.0, 1e-12);
  const double step = std::numbers::pi / 2 / 1024;
  EXPECT_EQ(quantisedCos(0.3 * step), 1.0);
  EXPECT_EQ(quantisedCos(5 * step + 0.4 * step), std::cos(5 * step));
}

TEST(Stars, SlopeUsesTwoDraws) {
  // Draws 0 and 1 (both direction 0 of 3): tan(pi/3).
  Lrand48 rng;
  EXPECT_NEAR(starSlope(rng, 3), std::sqrt(3.0), 1e-2);  // angle table steps
  // Draws 2 and 3 are direction 0 again; 4 and 5 give directions 1 and 0:
  // sin(0)/cos(pi/3), a flat line.
  starSlope(rng, 3);
  EXPECT_NEAR(starSlope(rng, 3), 0.0, 1e-6);
}

TEST(Stars, FlatLineSpreadsAlongItsScanline) {
  std::vector<rad::Color> scan(9, rad::Color(1, 1, 1));
  const std::vector<HotPixel> hot = {{rad::Color(100, 100, 100), 4, 2, 0.f}};
  addStars(scan.data(), 9, 2, hot, 4.0);
  EXPECT_EQ(scan[4][0], 1.f);                    // the source itself
  EXPECT_EQ(scan[3][0], 101.f);                  // within the spread
  EXPECT_FLOAT_EQ(scan[0][0], 1.f + 100.f / 4);  // 4/d^2 beyond it
  std::vector<rad::Color> other(9, rad::Color(1, 1, 1));
  addStars(other.data(), 9, 3, hot, 4.0);
  EXPECT_EQ(other[0][0], 1.f);  // a flat line touches no other scanline
}

}  // namespace
}  // namespace pfilt
