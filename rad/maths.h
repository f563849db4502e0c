#pragma once
// The maths vocabulary of the whole tree: vectors in double precision
// (Eigen), because scenes run from millimetres to kilometres and Radiance
// computes in doubles; pi; and Radiance's FTINY.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

namespace rad {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = std::numbers::pi;

// Radiance's FTINY: hits nearer than this are ignored, values and weights
// below it count as zero, and it is the tolerance for "the same point".
inline constexpr double kTiny = 1e-6;

// Radiance's FHUGE: the distance of "hit nothing", and a bound beyond which
// stored values are corrupt.
inline constexpr double kHuge = 1e10;

// What (int)x gives on the x86-64 machines Radiance runs on: truncation
// towards zero, and INT_MIN for NaN and for values beyond the int range. C
// leaves those undefined; Radiance's results far outside a data grid or a
// text's lines depend on them, and this keeps our conversions defined.
inline int truncateLikeX86(double x) {
  if (!(x > -2147483649.0 && x < 2147483648.0)) return std::numeric_limits<int>::min();
  return static_cast<int>(x);
}

// Two unit vectors perpendicular to unit `n` and to each other (u, v, n right-handed).
inline void orthonormalBasis(const Vec3& n, Vec3& u, Vec3& v) {
  const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3(1, 0, 0) : (std::abs(n.y()) < 0.6 ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
  u = a.cross(n).normalized();
  v = n.cross(u);
}

}  // namespace rad
