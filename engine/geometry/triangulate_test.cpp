#include "engine/geometry/triangulate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace engine {
namespace {

double triangleArea2(const std::vector<Vec2>& p, const std::array<std::uint32_t, 3>& t) {
  const Vec2 a = p[t[1]] - p[t[0]], b = p[t[2]] - p[t[0]];
  return a.x() * b.y() - a.y() * b.x();
}

// Every triangle positive and the areas add up to the outline's (the count
// is checked unless 0).
void expectCover(const std::vector<Vec2>& p, std::size_t expected_triangles) {
  const auto tris = triangulatePolygon(p);
  if (expected_triangles) {
    EXPECT_EQ(tris.size(), expected_triangles);
  }
  double sum = 0.0;
  for (const auto& t : tris) {
    const double a = triangleArea2(p, t);
    EXPECT_GT(a, 0.0);
    sum += a;
  }
  EXPECT_NEAR(sum, std::abs(signedArea2(p)), 1e-12 * std::abs(signedArea2(p)));
}

TEST(Triangulate, Triangle) { expectCover({{0, 0}, {1, 0}, {0, 1}}, 1); }

TEST(Triangulate, ConvexHexagonBothOrientations) {
  std::vector<Vec2> p;
  for (int i = 0; i < 6; ++i) p.emplace_back(std::cos(i * M_PI / 3), std::sin(i * M_PI / 3));
  expectCover(p, 4);
  std::vector<Vec2> cw(p.rbegin(), p.rend());
  expectCover(cw, 4);
}

TEST(Triangulate, LargeConvexIsFast) {
  // 100,000 sides: the fan path (ear clipping would take O(n^2)).
  std::vector<Vec2> p;
  for (int i = 0; i < 100000; ++i) p.emplace_back(std::cos(i * 2 * M_PI / 100000), std::sin(i * 2 * M_PI / 100000));
  expectCover(p, p.size() - 2);
}

TEST(Triangulate, ConcaveL) { expectCover({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 4); }

TEST(Triangulate, ConcaveComb) {
  // A comb with 5 teeth: many reflex vertices.
  std::vector<Vec2> p{{0, 0}, {10, 0}};
  for (int i = 4; i >= 0; --i) {
    p.emplace_back(2 * i + 2, 3);
    p.emplace_back(2 * i + 1.5, 3);
    p.emplace_back(2 * i + 1.5, 1);
    p.emplace_back(2 * i + 0.5, 1);
  }
  p.emplace_back(0, 3);
  expectCover(p, 0);  // straight vertices on y = 1 are dropped: fewer than n - 2
}

TEST(Triangulate, StraightVerticesGiveNoSlivers) {
  expectCover({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}}, 3);  // (0,1,2) is straight
}

// Square 0..4 with a square hole 1..3 joined by a seam from (0,0) to (1,1).
std::vector<Vec2> seamSquare() {
  return {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}, {1, 1}, {1, 3}, {3, 3}, {3, 1}, {1, 1}};
}

TEST(Triangulate, SeamHole) {
  const auto p = seamSquare();
  EXPECT_DOUBLE_EQ(signedArea2(p), 2 * (16 - 4));
  expectCover(p, 8);
  // No triangle covers the hole's centre.
  for (const auto& t : triangulatePolygon(p)) {
    const Vec2 c(2, 2);
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      const Vec2 a = p[t[k]], b = p[t[(k + 1) % 3]];
      inside &= (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x() > 0;
    }
    EXPECT_FALSE(inside);
  }
}

TEST(Triangulate, SeamHoleAtKilometreOffset) {
  auto p = seamSquare();
  for (Vec2& v : p) v = v * 1e-3 + Vec2(1e4, -2e4);
  expectCover(p, 8);
}

TEST(Triangulate, TwoSeamHoles) {
  // 0..6 x 0..3 with holes 1..2 and 4..5 (x), 1..2 (y), each by its own seam.
  std::vector<Vec2> p{{0, 0}, {6, 0}, {6, 3}, {0, 3}, {0, 0},
                      {1, 1}, {1, 2}, {2, 2}, {2, 1}, {1, 1}, {0, 0},
                      {4, 1}, {4, 2}, {5, 2}, {5, 1}, {4, 1}};
  expectCover(p, 0);
}

TEST(Triangulate, DegenerateGivesNothing) {
  EXPECT_TRUE(triangulatePolygon(std::vector<Vec2>{{0, 0}, {1, 1}, {2, 2}}).empty());
  EXPECT_TRUE(triangulatePolygon(std::vector<Vec2>{{0, 0}, {1, 0}}).empty());
}

// Working memory kept from one outline to the next (of other sizes) leaves
// nothing behind: each gives the triangles a fresh triangulation gives.
// Triangles either way round (the fast path of three left turns), a
// sliver, straight and repeated corners, a concave outline, a square.
TEST(Triangulate, ScratchGivesTheSameTriangles) {
  const std::vector<std::vector<Vec2>> outlines = {
      {{0, 0}, {1, 0}, {0, 1}},
      {{0, 0}, {0, 1}, {1, 0}},
      {{0, 0}, {1e6, 1e-7}, {2e6, 0}},
      {{0, 0}, {1, 0}, {2, 0}},
      {{0, 0}, {1, 1}, {1, 1}},
      {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}},
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}},
      {{5, 5}, {5, 6}, {3, 5}},
  };
  std::vector<std::array<std::uint32_t, 3>> triangles;
  TriangulationScratch scratch;
  for (const auto& p : outlines) {
    triangulatePolygon(p, triangles, scratch);
    EXPECT_EQ(triangles, triangulatePolygon(p)) << p.size() << " corners from (" << p[0].x() << ", " << p[0].y() << ")";
  }
}

}  // namespace
}  // namespace engine
