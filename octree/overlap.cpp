#include "octree/overlap.h"

#include <cmath>

#include "octree/box_clip.h"
#include "octree/vector_ops.h"

namespace octree {

namespace {

constexpr double kRoot3 = 1.732050808;  // Radiance's literal

Vec3 corner(const Cube& c, int i) {
  Vec3 v = c.origin;
  for (int j = 0; j < 3; ++j)
    if (i & (1 << j)) v[j] += c.size;
  return v;
}

}  // namespace

Vec3 transformPoint(const Vec3& p, const Matrix4& m) {
  Vec3 r;
  for (int k = 0; k < 3; ++k) r[k] = std::fma(p[2], m[2][k], std::fma(p[0], m[0][k], p[1] * m[1][k]));
  for (int k = 0; k < 3; ++k) r[k] += m[3][k];
  return r;
}

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r[i][j] = std::fma(a[i][3], b[3][j], std::fma(a[i][2], b[2][j], std::fma(a[i][0], b[0][j], a[i][1] * b[1][j])));
  return r;
}

Overlap sphereOverlap(const Sphere& s, const Cube& cube) {
  const double rad = s.radius;
  if (rad <= kTiny) return Overlap::kMiss;
  const double bound = kRoot3 / 2.0 * cube.size;  // the cube's bounding radius
  const double half = cube.size * 0.5;
  Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = cube.origin[i] + half - s.center[i];
  const double d2 = dot(v, v);
  if (d2 > (rad + bound + kTiny) * (rad + bound + kTiny)) return Overlap::kMiss;
  if (bound < rad) {
    // The whole cube inside the sphere meets no surface; its center inside
    // with the sphere the larger means it does.
    if (d2 < (rad - bound - kTiny) * (rad - bound - kTiny)) return Overlap::kMiss;
    if (d2 < (rad + kTiny) * (rad + kTiny)) return Overlap::kHit;
  }
  // The distance from the center to the nearest point of the cube.
  for (int i = 0; i < 3; ++i) {
    if (s.center[i] < cube.origin[i])
      v[i] = cube.origin[i] - s.center[i];
    else if (s.center[i] > cube.origin[i] + cube.size)
      v[i] = s.center[i] - (cube.origin[i] + cube.size);
    else
      v[i] = 0;
  }
  return dot(v, v) <= (rad + kTiny) * (rad + kTiny) ? Overlap::kHit : Overlap::kMiss;
}

Overlap volumeOverlap(const Volume& vol, const Cube& cube) {
  // The cube's corners taken into the volume's own space.
  Vec3 lo = vol.cube.origin, hi;
  for (int j = 0; j < 3; ++j) hi[j] = lo[j] + vol.cube.size;
  int common = kBelowBits | kAboveBits;
  int outside = 0;
  for (int i = 0; i < 8; ++i) {
    const int loc = locatePoint(transformPoint(corner(cube, i), vol.inverse), lo, hi);
    if (loc) ++outside;
    common &= loc;
  }
  if (outside == 0) return Overlap::kIn;
  if (outside < 8) return Overlap::kHit;
  if (common) return Overlap::kMiss;
  // The volume's corners placed in the scene, against the cube.
  lo = cube.origin;
  for (int j = 0; j < 3; ++j) hi[j] = lo[j] + cube.size;
  std::array<Vec3, 8> vert;
  common = kBelowBits | kAboveBits;
  for (int i = 0; i < 8; ++i) {
    vert[i] = transformPoint(corner(vol.cube, i), vol.forward);
    const int loc = locatePoint(vert[i], lo, hi);
    if (!loc) return Overlap::kHit;
    common &= loc;
  }
  if (common) return Overlap::kMiss;
  // Edges of the placed volume through the cube: from the four corners with
  // an even number of set bits, one edge along each axis.
  constexpr int kStarts[4] = {0, 3, 5, 6};
  for (int start : kStarts)
    for (int j = 0; j < 3; ++j)
      if (clipSegment(vert[start], vert[start ^ (1 << j)], lo, hi)) return Overlap::kHit;
  return Overlap::kMiss;
}

}  // namespace octree
