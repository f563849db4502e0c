#pragma once
// Vector maths for the engine: Eigen, in double precision, because scenes run
// from millimetres to kilometres and Radiance itself computes in doubles.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace engine {

using Vec3 = Eigen::Vector3d;

// Radiance's FTINY: hits nearer than this are ignored, and it is the tolerance
// for "the same point" throughout.
inline constexpr double kTiny = 1e-6;

// Two unit vectors perpendicular to unit `n` and to each other (u, v, n right-handed).
inline void orthonormalBasis(const Vec3& n, Vec3& u, Vec3& v) {
  const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3(1, 0, 0) : (std::abs(n.y()) < 0.6 ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
  u = a.cross(n).normalized();
  v = n.cross(u);
}

}  // namespace engine
