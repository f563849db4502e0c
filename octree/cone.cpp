#include "octree/cone.h"

#include <cmath>

#include "octree/box_clip.h"
#include "octree/vector_ops.h"

namespace octree {

namespace {

// Radiance's literal for the square root of 3.
constexpr double kRoot3 = 1.732050808;

int sign(double r) { return r < -kTiny ? -1 : r > kTiny ? 1 : 0; }

}  // namespace

std::optional<Cone> makeCone(parser::Type& type, std::vector<double>& reals,
                             std::vector<std::string>& warnings) {
  using parser::Type;
  // Indices into `reals` of the end points and radii.
  int ip0 = 0, ip1 = 3, ir0 = 6, ir1 = 6;
  const bool ring = type == Type::ring;
  if (type == Type::cylinder || type == Type::tube) {
    if (reals[6] < -kTiny) {
      warnings.emplace_back("negative radius");
      type = type == Type::cylinder ? Type::tube : Type::cylinder;
      reals[6] = -reals[6];
    } else if (reals[6] <= kTiny) {
      warnings.emplace_back("illegal radii");
      return std::nullopt;
    }
  } else {
    const int s0 = sign(reals[6]);
    const int s1 = sign(reals[7]);
    if (s0 + s1 == 0) {
      warnings.emplace_back("illegal radii");
      return std::nullopt;
    }
    if (s0 < 0 || s1 < 0) {
      if (ring) {
        warnings.emplace_back("illegal radii");
        return std::nullopt;
      }
      warnings.emplace_back("negative radii");
      type = type == Type::cone ? Type::cup : Type::cone;
    }
    reals[6] = reals[6] * s0;
    reals[7] = reals[7] * s1;
    if (reals[7] - reals[6] > kTiny) {
      if (ring) ip1 = 0;
      ir1 = 7;
    } else if (reals[6] - reals[7] > kTiny) {
      if (ring) {
        ip1 = 0;
      } else {
        ip0 = 3;
        ip1 = 0;
      }
      ir0 = 7;
    } else {
      if (ring) {
        warnings.emplace_back("illegal radii");
        return std::nullopt;
      }
      type = type == Type::cone ? Type::cylinder : Type::tube;
      reals.resize(7);
    }
  }
  Cone c;
  for (int k = 0; k < 3; ++k) {
    c.p0[k] = reals[ip0 + k];
    c.p1[k] = reals[ip1 + k];
  }
  c.r0 = reals[ir0];
  c.r1 = reals[ir1];
  if (ring)
    c.axis = {reals[3], reals[4], reals[5]};
  else
    c.axis = sub(c.p1, c.p0);
  if (normalize(c.axis) == 0.0) {
    warnings.emplace_back("unknown orientation");
    return std::nullopt;
  }
  return c;
}

namespace {

// The segment of the cone's surface nearest p: its generator in the plane of
// the axis and p. False when p is on the axis.
bool nearestSegment(const Cone& c, const Vec3& p, Vec3& e0, Vec3& e1) {
  Vec3 v = sub(p, c.p0);
  const double d = dot(v, c.axis);
  for (int i = 0; i < 3; ++i) v[i] = std::fma(-d, c.axis[i], v[i]);
  if (normalize(v) == 0.0) return false;
  for (int i = 0; i < 3; ++i) {
    e0[i] = std::fma(c.r0, v[i], c.p0[i]);
    e1[i] = std::fma(c.r1, v[i], c.p1[i]);
  }
  return true;
}

}  // namespace

Overlap coneOverlap(const Cone& c, const Cube& cube, double min_cube) {
  double r = cube.size * 0.5;
  Vec3 center;
  for (int i = 0; i < 3; ++i) center[i] = cube.origin[i] + r;
  // The cube's bounding radius, plus kTiny: Radiance's r*ROOT3 + FTINY, fused.
  const double reach = std::fma(r, kRoot3, kTiny);
  Vec3 e0, e1;
  if (nearestSegment(c, center, e0, e1)) {
    if (dist2Segment(center, e0, e1) > reach * reach) return Overlap::kMiss;
    Vec3 hi;
    for (int i = 0; i < 3; ++i) hi[i] = cube.origin[i] + cube.size;
    if (clipSegment(e0, e1, cube.origin, hi)) return Overlap::kHit;
  }
  if (cube.size * 0.5 < min_cube) return Overlap::kHit;  // too small to tell
  for (int j = 0; j < 8; ++j)
    if (coneOverlap(c, cube.child(j), min_cube) != Overlap::kMiss) return Overlap::kHit;
  return Overlap::kMiss;
}

}  // namespace octree
