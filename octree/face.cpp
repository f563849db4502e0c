#include "octree/face.h"

#include <algorithm>
#include <cmath>

#include "octree/box_clip.h"
#include "octree/vector_ops.h"

namespace octree {

namespace {

// Radiance's allowed vertex error off the plane (VERTEPS).
constexpr double kVertexTolerance = 1e-5;

Vec3 at(const double* p) { return {p[0], p[1], p[2]}; }

}  // namespace

Face makeFace(std::span<const double> reals, std::vector<std::string>& warnings) {
  Face f;
  f.vertices = reals.data();
  f.count = static_cast<int>(reals.size() / 3);
  if (f.count > 3 && dist2(at(f.vertex(0)), at(f.vertex(f.count - 1))) <= kTiny * kTiny) --f.count;
  f.lo = f.hi = at(f.vertex(0));
  for (int i = 1; i < f.count; ++i)
    for (int k = 0; k < 3; ++k) {
      f.lo[k] = std::min(f.lo[k], f.vertex(i)[k]);
      f.hi[k] = std::max(f.hi[k], f.vertex(i)[k]);
    }
  // The normal is the sum of the cross products of the fan from vertex 0.
  const Vec3 v0 = at(f.vertex(0));
  Vec3 e1 = sub(at(f.vertex(1)), v0);
  for (int i = 2; i < f.count; ++i) {
    const Vec3 e2 = sub(at(f.vertex(i)), v0);
    const Vec3 c = cross(e1, e2);
    for (int k = 0; k < 3; ++k) f.normal[k] += c[k];
    e1 = e2;
  }
  f.area = normalize(f.normal);
  if (f.area == 0.0) {
    warnings.emplace_back("zero area");
    f.offset = 0.0;
    f.axis = 0;
    return f;
  }
  f.area *= 0.5;
  // The offset is the mean over the vertices; a vertex too far from the
  // running mean makes the polygon non-planar (a warning only).
  int bad = 0;
  f.offset = dot(f.normal, v0);
  const bool small_offset = std::fabs(f.offset) <= kVertexTolerance;
  for (int i = 1; i < f.count; ++i) {
    const double d = dot(f.normal, at(f.vertex(i)));
    if (small_offset)
      bad += std::fabs(d - f.offset / i) > kVertexTolerance;
    else
      bad += std::fabs(1.0 - d * i / f.offset) > kVertexTolerance;
    f.offset += d;
  }
  f.offset /= static_cast<double>(f.count);
  if (f.count > 3 && bad) warnings.emplace_back("non-planar vertex");
  f.axis = std::fabs(f.normal[1]) > std::fabs(f.normal[0]) ? 1 : 0;
  if (std::fabs(f.normal[2]) > std::fabs(f.normal[f.axis])) f.axis = 2;
  return f;
}

bool insideFace(const Vec3& p, const Face& f) {
  // Crossings of the ray toward +x in the plane of the two axes other than
  // the normal's; a point on an edge is inside.
  int xi = f.axis + 1;
  if (xi >= 3) xi -= 3;
  int yi = xi + 1;
  if (yi >= 3) yi -= 3;
  const double x = p[xi];
  const double y = p[yi];
  const auto near = [](double a, double b) { return std::fabs(a - b) <= kTiny; };
  const double* p0 = f.vertex(f.count - 1);
  const double* p1 = f.vertex(0);
  int crossings = 0;
  for (int n = f.count; n-- > 0; p0 = p1, p1 += 3) {
    if (near(p0[yi], y) && near(p1[yi], y) && ((p0[xi] > x) ^ (p1[xi] > x))) return true;
    if ((p0[yi] > y) ^ (p1[yi] > y)) {
      const int right = (p0[xi] > x) + (p1[xi] > x);
      if (right == 2) {
        ++crossings;
      } else if (right) {
        const double prod_a = (p0[yi] - y) * (p1[xi] - x);
        const double prod_b = (p0[xi] - x) * (p1[yi] - y);
        if (near(prod_a, prod_b)) return true;
        crossings += (p1[yi] > p0[yi]) ^ (prod_a > prod_b);
      } else if (near(p0[xi], x) && near(p1[xi], x)) {
        return true;
      }
    }
  }
  return crossings & 1;
}

Overlap faceOverlap(const Face& f, const Cube& cube) {
  if (f.area == 0.0) return Overlap::kMiss;
  Vec3 lo, hi;
  for (int j = 0; j < 3; ++j) {
    lo[j] = cube.origin[j] - kTiny;
    hi[j] = lo[j] + cube.size + 2.0 * kTiny;
  }
  // All vertices beyond one face of the cube: a miss. Testing the vertices'
  // box first answers as the vertex loop below would (a vertex inside the
  // cube puts the box across it), only sooner.
  for (int j = 0; j < 3; ++j)
    if (f.hi[j] < lo[j] - kTiny || f.lo[j] > hi[j] + kTiny) return Overlap::kMiss;
  // A vertex inside, or all vertices beyond one face of the cube.
  int common = kBelowBits | kAboveBits;
  for (int i = 0; i < f.count; ++i) {
    const int loc = locatePoint(at(f.vertex(i)), lo, hi);
    if (!loc) return Overlap::kHit;
    common &= loc;
  }
  if (common) return Overlap::kMiss;
  // An edge through the cube.
  for (int i = 0; i < f.count; ++i) {
    const int j = i + 1 < f.count ? i + 1 : 0;
    if (clipSegment(at(f.vertex(i)), at(f.vertex(j)), lo, hi)) return Overlap::kHit;
  }
  // The cube's diagonal most along the normal crosses the plane inside the
  // polygon.
  Vec3 a, b;
  for (int j = 0; j < 3; ++j) {
    if (f.normal[j] > 0.0) {
      a[j] = lo[j];
      b[j] = hi[j];
    } else {
      a[j] = hi[j];
      b[j] = lo[j];
    }
  }
  const double da = dot(a, f.normal) - f.offset;
  if (da > kTiny) return Overlap::kMiss;
  const double db = dot(b, f.normal) - f.offset;
  if (db < -kTiny) return Overlap::kMiss;
  Vec3 p;
  for (int j = 0; j < 3; ++j) p[j] = std::fma(a[j], db, -(b[j] * da)) / (db - da);
  return insideFace(p, f) ? Overlap::kHit : Overlap::kMiss;
}

}  // namespace octree
