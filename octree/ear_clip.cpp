#include "octree/ear_clip.h"

namespace octree {
namespace {

constexpr double kColinear = 1e-10;

// Whether p lies in triangle abc (counter-clockwise), edges included.
bool inTriangle(const Point2& a, const Point2& b, const Point2& c, const Point2& p) {
  const double e_bc = (c.x - b.x) * (p.y - b.y) - (c.y - b.y) * (p.x - b.x);
  const double e_ab = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  const double e_ca = (a.x - c.x) * (p.y - c.y) - (a.y - c.y) * (p.x - c.x);
  return e_bc >= 0.0 && e_ca >= 0.0 && e_ab >= 0.0;
}

bool same(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }

// 1: u v w is an ear; -1: the three are colinear (v is dropped with no
// triangle); 0: not an ear.
int ear(std::span<const Point2> pts, const std::vector<int>& ring, int u, int v, int w) {
  const Point2& a = pts[static_cast<std::size_t>(ring[static_cast<std::size_t>(u)])];
  const Point2& b = pts[static_cast<std::size_t>(ring[static_cast<std::size_t>(v)])];
  const Point2& c = pts[static_cast<std::size_t>(ring[static_cast<std::size_t>(w)])];
  const double turn = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (turn < kColinear) return turn > -kColinear ? -1 : 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto i = static_cast<int>(k);
    if (i == u || i == v || i == w) continue;
    const Point2& p = pts[static_cast<std::size_t>(ring[k])];
    if (same(p, a) || same(p, b) || same(p, c)) continue;  // a seam's repeated point
    if (inTriangle(a, b, c, p)) return 0;
  }
  return 1;
}

}  // namespace

double outlineArea(std::span<const Point2> outline) {
  double sum = 0.0;
  const std::size_t n = outline.size();
  for (std::size_t q = 0, p = n - 1; q < n; p = q++) sum += outline[p].x * outline[q].y - outline[q].x * outline[p].y;
  return sum * 0.5;
}

bool clipEars(std::span<const Point2> outline, std::vector<std::array<int, 3>>& triangles) {
  const int n = static_cast<int>(outline.size());
  if (n < 3) return false;
  std::vector<int> ring(outline.size());
  const bool ccw = outlineArea(outline) > 0.0;
  for (int i = 0; i < n; ++i) ring[static_cast<std::size_t>(i)] = ccw ? i : n - 1 - i;
  int left = n;
  int tries = 2 * left;  // a full round without an ear: not a simple outline
  int v = left - 1;
  while (left > 2) {
    if (tries-- <= 0) return false;
    const int u = v < left ? v : 0;
    v = u + 1 < left ? u + 1 : 0;
    const int w = v + 1 < left ? v + 1 : 0;
    const int found = ear(outline, ring, u, v, w);
    if (found > 0)
      triangles.push_back({ring[static_cast<std::size_t>(u)], ring[static_cast<std::size_t>(v)],
                           ring[static_cast<std::size_t>(w)]});
    if (found != 0) {
      ring.erase(ring.begin() + v);
      --left;
      tries = 2 * left;
    }
  }
  return true;
}

}  // namespace octree
