#include "engine/sampling/adaptive_grid.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <vector>

namespace engine {
namespace {

rad::Color grey(float v) { return rad::Color(v, v, v); }

TEST(AdaptiveGrid, BigDifferenceIsRelativeToTheOtherValue) {
  EXPECT_FALSE(bigDifference(grey(1.0f), grey(1.04f), 0.05));
  EXPECT_TRUE(bigDifference(grey(1.0f), grey(1.06f), 0.05));
  EXPECT_TRUE(bigDifference(grey(0.f), grey(1e-3f), 0.05));
  EXPECT_TRUE(bigDifference(rad::Color(1, 1, 1), rad::Color(1, 2, 1), 0.05));
}

TEST(AdaptiveGrid, AFloorRaisesTheReferenceOfTheRelativeTest) {
  // 0.1 vs 0.2 differs by 100%, but only by 1% of a floor of 10.
  EXPECT_TRUE(bigDifference(grey(0.1f), grey(0.2f), 0.05, grey(0.f)));
  EXPECT_FALSE(bigDifference(grey(0.1f), grey(0.2f), 0.05, grey(10.f)));
  EXPECT_TRUE(bigDifference(grey(0.1f), grey(1.0f), 0.05, grey(10.f)));
  // Below the values the floor changes nothing.
  EXPECT_TRUE(bigDifference(grey(1.0f), grey(1.06f), 0.05, grey(0.5f)));
  EXPECT_FALSE(bigDifference(grey(1.0f), grey(1.04f), 0.05, grey(0.5f)));
}

TEST(AdaptiveGrid, FloorsSpareSmallDifferencesWhereTheyAreSmallShares) {
  // A small noisy signal: refined everywhere on its own, interpolated from
  // corners where a large floor says its differences do not matter.
  const int w = 65, h = 33;
  const CellFunction f = [](int x, int y) { return grey(0.1f + 0.05f * ((x * 7 + y * 13) % 3)); };
  std::vector<rad::Color> floor(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) floor[y * w + x] = grey(x < 32 ? 0.f : 100.f);
  const AdaptiveResult plain = adaptiveSample(w, h, 8, 0.05, f);
  AdaptiveTest test;
  test.spacing = 8;
  test.floor = floor.data();
  const AdaptiveResult floored = adaptiveSample(w, h, f, test);
  size_t left = 0, right = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) (x < 32 ? left : right) += floored.sampled[y * w + x];
  EXPECT_GT(plain.sampleCount(), size_t(w * h / 2));
  EXPECT_GT(left, size_t(32 * h / 2));  // no floor: as refined as without
  EXPECT_LT(right, size_t(6 * h));      // big floor: corner columns only
}

TEST(AdaptiveGrid, AnAllowanceAddsToTheRelativeTest) {
  const rad::Color none;
  EXPECT_TRUE(bigDifference(grey(1.0f), grey(1.2f), 0.05, none, 0.1));    // 0.2 > 0.05 + 0.1
  EXPECT_FALSE(bigDifference(grey(1.0f), grey(1.12f), 0.05, none, 0.1));  // 0.12 < 0.15
  EXPECT_FALSE(bigDifference(grey(1.0f), grey(1.12f), 0.05, grey(1.5f), 0.05));  // 0.12 < 0.075 + 0.05
}

TEST(AdaptiveGrid, NoiseAllowanceSparesNoiseButNotEdges) {
  // Grain of standard deviation 0.06 on a level of 1, with a step of +2 at
  // x = 40: told the grain's size, a 3-sigma test leaves the flat parts to
  // the corners but still finds the step.
  const int w = 81, h = 41;
  constexpr float kSd = 0.06f;
  const auto grain = [](int x, int y) {
    std::uint32_t u = static_cast<std::uint32_t>(x) * 73856093u ^ static_cast<std::uint32_t>(y) * 19349663u;
    u = (u ^ (u >> 13)) * 0x5bd1e995u;
    u ^= u >> 15;
    return (static_cast<float>(u % 10000) / 10000.f - 0.5f) * kSd * 3.4641f;  // uniform, sd kSd
  };
  const CellFunction f = [&](int x, int y) -> CellSample {
    return {grey(1.f + (x >= 40 ? 2.f : 0.f) + grain(x, y)), kSd};
  };
  const AdaptiveResult plain = adaptiveSample(w, h, 8, 0.05, f);
  AdaptiveTest test;
  test.spacing = 8;
  test.noise_multiplier = 3.0;
  const AdaptiveResult aware = adaptiveSample(w, h, f, test);
  EXPECT_GT(plain.sampleCount(), size_t(w * h / 3));
  size_t flat = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Sampled cells away from the step, off the corner rows and columns.
      const bool corner_line = x % 8 == 0 || y % 8 == 0;
      if (aware.sampled[y * w + x] && (x < 32 || x > 40) && !corner_line) ++flat;
    }
  EXPECT_LT(flat, size_t(w * h / 50));
  // The step stays sharp (interpolating across it would give values near
  // 2), and interpolated cells stay close to the level they lie on.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) EXPECT_NEAR(aware.value[y * w + x][0], x < 40 ? 1.f : 3.f, 4 * kSd) << x << ' ' << y;
}

TEST(AdaptiveGrid, RegionsRefineEdgesThatHideThinFeatures) {
  // 0 everywhere but a lit line at row 10, between corner rows 8 and 16; the
  // surface changes at row 11. Corners alone never see the line; different
  // regions across the square make it split and find it.
  const int w = 33, h = 25;
  const CellFunction f = [](int, int y) { return grey(y == 10 ? 1.f : 0.f); };
  std::vector<std::uint32_t> region(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) region[y * w + x] = y <= 10 ? 1 : 2;
  const AdaptiveResult plain = adaptiveSample(w, h, 8, 0.05, f);
  AdaptiveTest test;
  test.spacing = 8;
  test.region = region.data();
  const AdaptiveResult split = adaptiveSample(w, h, f, test);
  for (int x = 0; x < w; ++x) {
    EXPECT_EQ(plain.value[10 * w + x][0], 0.f);
    EXPECT_EQ(split.value[10 * w + x][0], 1.f) << x;
  }
  // Inside one region the squares are filled from their corners as before.
  EXPECT_EQ(split.sampled[4 * w + 4], 0);
  EXPECT_EQ(split.sampled[20 * w + 4], 0);
}

TEST(AdaptiveGrid, RegionsInsideASquareSplitIt) {
  // Every corner of spacing 8 lies in region 0 with value 0; a vertical strip
  // (columns 3-4), a horizontal one (row 13) and a single cell (20, 20), each
  // lit and in a region of its own, lie between the corners. Corners alone
  // never see them; the cells inside the squares do.
  const int w = 33, h = 25;
  auto region_of = [](int x, int y) -> std::uint32_t {
    if (x == 3 || x == 4) return 1;
    if (y == 13) return 2;
    if (x == 20 && y == 20) return 3;
    return 0;
  };
  const CellFunction f = [&](int x, int y) { return grey(region_of(x, y) ? 1.f : 0.f); };
  std::vector<std::uint32_t> region(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) region[y * w + x] = region_of(x, y);
  AdaptiveTest test;
  test.spacing = 8;
  test.region = region.data();
  const AdaptiveResult split = adaptiveSample(w, h, f, test);
  const AdaptiveResult plain = adaptiveSample(w, h, 8, 0.05, f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) EXPECT_EQ(split.value[y * w + x][0], f(x, y).value[0]) << x << ' ' << y;
  EXPECT_EQ(plain.value[20 * w + 20][0], 0.f);
  EXPECT_EQ(plain.value[13 * w + 30][0], 0.f);
  // A square all in one region is still filled from its corners.
  EXPECT_EQ(split.sampled[4 * w + 28], 0);
  EXPECT_GT(split.sampleCount(), plain.sampleCount());
  EXPECT_LT(split.sampleCount(), static_cast<std::size_t>(w * h) / 2);
}

TEST(AdaptiveGrid, EdgeSamplesOfANeighbourRefineASquare) {
  // Squares [0,8] and [8,16] (spacing 8). The left one refines (its corner
  // (0,0) is lit) and so computes (8,4) on the shared edge, which is lit by
  // a blob reaching into the right square. The right square's corners are
  // all dark: classic sampling fills it with 0; with edge samples it splits.
  const int w = 17, h = 9;
  const CellFunction f = [](int x, int y) {
    const bool blob = x >= 8 && x <= 10 && y >= 3 && y <= 5;
    return grey((x == 0 && y == 0) || blob ? 1.f : 0.f);
  };
  const AdaptiveResult classic = adaptiveSample(w, h, 8, 0.05, f);
  AdaptiveTest test;
  test.spacing = 8;
  test.edge_samples = true;
  const AdaptiveResult edges = adaptiveSample(w, h, f, test);
  ASSERT_EQ(classic.sampled[4 * w + 8], 1);  // the neighbour's evidence
  EXPECT_EQ(classic.value[4 * w + 10][0], 0.f);
  for (int y = 3; y <= 5; ++y)
    for (int x = 8; x <= 10; ++x) EXPECT_EQ(edges.value[y * w + x][0], 1.f) << x << ' ' << y;
  // Far from the blob the right square stays interpolated.
  EXPECT_EQ(edges.sampled[1 * w + 15], 0);
}

TEST(AdaptiveGrid, SpacingOneComputesEveryCell) {
  std::atomic<int> calls{0};
  const CellFunction f = [&](int x, int y) {
    ++calls;
    return grey(static_cast<float>(x * 100 + y));
  };
  const AdaptiveResult r = adaptiveSample(17, 9, 1, 0.05, f);
  EXPECT_EQ(calls.load(), 17 * 9);
  EXPECT_EQ(r.sampleCount(), 17u * 9u);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 17; ++x) EXPECT_EQ(r.value[y * 17 + x][0], static_cast<float>(x * 100 + y));
}

TEST(AdaptiveGrid, SmoothPicturesAreInterpolatedFromCorners) {
  std::atomic<int> calls{0};
  // A linear ramp with small relative steps between corners: exact under
  // bilinear interpolation, and never above the threshold.
  const CellFunction f = [&](int x, int y) {
    ++calls;
    return grey(1000.f + x + 0.5f * y);
  };
  const AdaptiveResult r = adaptiveSample(33, 17, 4, 0.05, f);
  EXPECT_EQ(calls.load(), 9 * 5);  // corners only: x = 0,4..32; y = 0,4,..,16
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 33; ++x) EXPECT_NEAR(r.value[y * 33 + x][1], 1000.f + x + 0.5f * y, 1e-3);
}

TEST(AdaptiveGrid, EdgesAreSampledWhereTheyAre) {
  // A vertical step at x = 21: squares straddling it subdivide to single cells.
  const CellFunction f = [](int x, int) { return grey(x < 21 ? 1.f : 5.f); };
  const AdaptiveResult r = adaptiveSample(64, 32, 8, 0.05, f);
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 64; ++x) {
      // The picture comes out exactly: sampled near the step, flat elsewhere.
      ASSERT_NEAR(r.value[y * 64 + x][0], x < 21 ? 1.f : 5.f, 1e-5) << x << "," << y;
    }
    EXPECT_TRUE(r.sampled[y * 64 + 20] && r.sampled[y * 64 + 21]) << y;
  }
  EXPECT_LT(r.sampleCount(), 64u * 32u / 3);
}

TEST(AdaptiveGrid, SameResultWhateverTheThreadCount) {
  const CellFunction f = [](int x, int y) {
    const float v = std::sin(x * 0.37f) * std::cos(y * 0.21f);
    return grey(1.5f + v + (x * 7 + y * 3) % 5 * 0.05f);
  };
  // Also with every optional test: edge samples read cells that
  // neighbouring squares computed, which the phases order.
  std::vector<std::uint32_t> region(101 * 67);
  for (int i = 0; i < 101 * 67; ++i) region[i] = (i % 101) / 17 + (i / 101) / 13;
  for (const bool optional : {false, true}) {
    AdaptiveTest test;
    test.spacing = 6;
    if (optional) {
      test.region = region.data();
      test.edge_samples = true;
      test.noise_multiplier = 1.0;
    }
    const CellFunction noisy = [&](int x, int y) -> CellSample { return {f(x, y).value, 0.02f}; };
    auto run = [&](int threads) {
      tbb::task_arena arena(threads);
      AdaptiveResult r;
      arena.execute([&] { r = adaptiveSample(101, 67, noisy, test); });
      return r;
    };
    const AdaptiveResult one = run(1), two = run(2), four = run(4);
    EXPECT_TRUE(one.value == two.value) << optional;
    EXPECT_TRUE(one.value == four.value) << optional;
    EXPECT_EQ(one.sampled, two.sampled);
    EXPECT_EQ(one.sampled, four.sampled);
  }
}

TEST(AdaptiveGrid, TinyAndThinGrids) {
  const CellFunction f = [](int x, int y) { return grey(static_cast<float>(1 + x + y)); };
  for (auto [w, h] : {std::pair{1, 1}, {1, 7}, {9, 1}, {2, 2}, {5, 3}}) {
    const AdaptiveResult r = adaptiveSample(w, h, 4, 0.01, f);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        EXPECT_NEAR(r.value[y * w + x][0], 1 + x + y, 1e-4) << w << "x" << h << " " << x << "," << y;
  }
}

}  // namespace
}  // namespace engine
