#pragma once
// Radiance's vector arithmetic (fvect.c, mat4.c) rounded exactly as real
// oconv rounds it, so that every overlap test decides as it does. Radiance is
// built with -mfma and GCC contracts a*b + c into a fused multiply-add
// wherever a product's only uses are sums in the same block; its pass walks
// forward, so in a sum of products the left product is fused and the one on
// its right is rounded (seen in the disassembly of real oconv). The octree
// library is compiled with -ffp-contract=off: every fusion is written here.
#include <cmath>

#include "octree/cube.h"

namespace octree {

// a0*b0 + a1*b1 + a2*b2 as compiled: fma(a2, b2, fma(a0, b0, a1*b1)).
inline double dot(const Vec3& a, const Vec3& b) { return std::fma(a[2], b[2], std::fma(a[0], b[0], a[1] * b[1])); }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
// Each component x*y - z*w as compiled: fma(x, y, -(z*w)).
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {std::fma(a[1], b[2], -(a[2] * b[1])), std::fma(a[2], b[0], -(a[0] * b[2])),
          std::fma(a[0], b[1], -(a[1] * b[0]))};
}
// Squared distance from a to b (the difference taken as b - a).
inline double dist2(const Vec3& a, const Vec3& b) {
  const Vec3 d = sub(b, a);
  return dot(d, d);
}

// Scales v to unit length and returns its old length (0 leaves it as is).
// Near unit length Radiance uses a first-order approximation, kept here.
inline double normalize(Vec3& v) {
  double d = dot(v, v);
  if (d == 0.0) return 0.0;
  double len;
  if (d <= 1.0 + kTiny && d >= 1.0 - kTiny) {
    len = std::fma(0.5, d, 0.5);
    d = 2.0 - len;
  } else {
    len = std::sqrt(d);
    d = 1.0 / len;
  }
  v[0] *= d;
  v[1] *= d;
  v[2] *= d;
  return len;
}

// Squared distance from p to the segment a-b (Radiance's dist2lseg).
inline double dist2Segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double d = dist2(a, b);
  const double d1 = dist2(a, p);
  double d2 = dist2(b, p);
  if (d2 > d1) {
    if (d2 - d1 > d) return d1;
  } else {
    if (d1 - d2 > d) return d2;
  }
  d2 = d + d1 - d2;
  return d1 - 0.25 * d2 * d2 / d;
}

}  // namespace octree
