#include "engine/geometry/triangulate.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

double signedArea2(std::span<const Vec2> points) {
  double sum = 0.0;
  const std::size_t n = points.size();
  if (n < 3) return 0.0;
  // Relative to the first vertex: far from the origin the plain shoelace sum
  // would cancel catastrophically.
  for (std::size_t i = 1; i + 1 < n; ++i) sum += cross2(points[i] - points[0], points[i + 1] - points[0]);
  return sum;
}

std::vector<std::array<std::uint32_t, 3>> triangulatePolygon(std::span<const Vec2> points) {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  TriangulationScratch scratch;
  triangulatePolygon(points, triangles, scratch);
  return triangles;
}

void triangulatePolygon(std::span<const Vec2> points, std::vector<std::array<std::uint32_t, 3>>& triangles,
                        TriangulationScratch& scratch) {
  triangles.clear();
  const auto n = static_cast<std::uint32_t>(points.size());
  if (n < 3) return;
  triangles.reserve(n - 2);

  // Tolerances relative to the outline's size, so that millimetre and
  // kilometre polygons are treated alike.
  Vec2 lo = points[0], hi = points[0];
  for (const Vec2& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  const double area_eps = 1e-13 * extent * extent;  // |cross| below this: straight or spike
  const double same_eps2 = (1e-9 * extent) * (1e-9 * extent);  // squared distance: "the same point"

  // Doubly linked ring of the live vertices, walked counter-clockwise.
  std::vector<std::uint32_t>& next = scratch.next;
  std::vector<std::uint32_t>& prev = scratch.prev;
  next.resize(n);
  prev.resize(n);
  const bool reversed = signedArea2(points) < 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t after = (i + 1) % n, before = (i + n - 1) % n;
    next[i] = reversed ? before : after;
    prev[i] = reversed ? after : before;
  }
  auto orient = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    return cross2(points[b] - points[a], points[c] - points[a]);
  };
  auto same = [&](std::uint32_t a, std::uint32_t b) { return (points[a] - points[b]).squaredNorm() <= same_eps2; };
  auto remove = [&](std::uint32_t v) {
    next[prev[v]] = next[v];
    prev[next[v]] = prev[v];
  };

  // A convex corner is an ear when no other vertex lies in (or on) its
  // triangle. Vertices that coincide with one of the corner's own (the two
  // copies of a seam vertex) are skipped: they are the same point of the
  // outline seen from the other side of the seam, and blocking on them would
  // leave seam polygons without any ear.
  auto is_ear = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    for (std::uint32_t v = next[c]; v != a; v = next[v]) {
      if (same(v, a) || same(v, b) || same(v, c)) continue;
      if (orient(a, b, v) >= 0.0 && orient(b, c, v) >= 0.0 && orient(c, a, v) >= 0.0) return false;
    }
    return true;
  };

  // A triangle whose three corners all turn left takes the fan below (its
  // exterior angles, each in (0, pi), make one full turn): the same single
  // triangle, without the three atan2 of the turning sum (a scene of a
  // million triangles spends a tenth of a second on those).
  if (n == 3) {
    bool left = true;
    for (std::uint32_t i = 0; i < n && left; ++i)
      left = cross2(points[i] - points[prev[i]], points[next[i]] - points[i]) > 0.0;
    if (left) {
      const std::uint32_t v = next[next[0]];
      if (orient(0, prev[v], v) > 0.0) triangles.push_back({0, prev[v], v});
      return;
    }
  }

  // Convex outlines (the common case, and large ones such as many-sided
  // circles) as a fan: O(n) instead of ear clipping's O(n^2). Convex means no
  // right turn and one full turn in total (a star has only left turns too).
  {
    double turning = 0.0;
    bool convex = true;
    for (std::uint32_t i = 0; i < n && convex; ++i) {
      const Vec2 e1 = points[i] - points[prev[i]], e2 = points[next[i]] - points[i];
      const double c = cross2(e1, e2);
      convex = c >= -area_eps;
      turning += std::atan2(c, e1.dot(e2));
    }
    if (convex && std::abs(turning - 2.0 * rad::kPi) < rad::kTiny) {
      // Only exactly degenerate triangles are left out: in a fan of many
      // sides the ones at vertex 0 are legitimately tiny.
      for (std::uint32_t v = next[next[0]]; v != 0; v = next[v])
        if (orient(0, prev[v], v) > 0.0) triangles.push_back({0, prev[v], v});
      return;
    }
  }

  std::uint32_t live = n;
  std::uint32_t cur = 0;
  std::uint32_t misses = 0;  // corners tried since the last removal
  bool forced = false;       // no ear anywhere: clip the next convex corner regardless
  while (live >= 3) {
    const std::uint32_t a = prev[cur], b = cur, c = next[cur];
    const double o = orient(a, b, c);
    if (live == 3) {
      if (o > area_eps) triangles.push_back({a, b, c});
      break;
    }
    if (std::abs(o) <= area_eps) {
      // Straight vertex, duplicate or zero-width spike: dropping it changes no
      // covered area. Step back so the neighbour is examined again.
      remove(b);
      --live;
      cur = a;
      misses = 0;
      continue;
    }
    if (o > 0.0 && (forced || is_ear(a, b, c))) {
      triangles.push_back({a, b, c});
      remove(b);
      --live;
      cur = c;
      misses = 0;
      forced = false;
      continue;
    }
    cur = c;
    if (++misses > live) {
      // A whole lap without an ear: only for outlines that are not weakly
      // simple (crossing edges) or at the edge of round-off. Clipping one
      // convex corner keeps the loop finite; if there is none the rest has
      // no positive area left to cover.
      if (forced) break;
      forced = true;
      misses = 0;
    }
  }
}

}  // namespace engine
