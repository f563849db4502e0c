#include "engine/geometry/shapes.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace engine {
namespace {

// Roots of a t^2 + 2 b t + c = 0 in ascending order; returns their count.
// The half-b form with q = -(b + sign(b) sqrt(disc)) avoids the cancellation
// of the textbook formula, so a ray starting on a surface gets its near root
// at ~0 (then rejected by t_lo) instead of at round-off noise. `a_scale` is
// the size a would have without cancellation, to recognise a == 0 (a ray
// parallel to a cone's generator line: one root).
int solveQuadratic(double a, double b, double c, double a_scale, double roots[2]) {
  if (std::abs(a) <= 1e-12 * a_scale) {
    if (b == 0.0) return 0;
    roots[0] = -c / (2.0 * b);
    return 1;
  }
  const double disc = b * b - a * c;
  if (disc < 0.0) return 0;
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  if (q == 0.0) {  // b == 0 and disc == 0: a double root at 0
    roots[0] = roots[1] = 0.0;
    return 2;
  }
  roots[0] = q / a;
  roots[1] = c / q;
  if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
  return 2;
}

// Axis-aligned extent of a disk of radius r perpendicular to unit n.
Vec3 diskHalfExtent(const Vec3& n, double r) {
  return Vec3(r * std::sqrt(std::max(0.0, 1.0 - n.x() * n.x())), r * std::sqrt(std::max(0.0, 1.0 - n.y() * n.y())),
              r * std::sqrt(std::max(0.0, 1.0 - n.z() * n.z())));
}

}  // namespace

FlatTriangle makeFlatTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal, double offset,
                              std::int32_t object) {
  FlatTriangle t;
  t.normal_world = normal;
  t.offset = offset;
  t.object = object;
  int drop = 0;  // the normal's largest component: project along it (as Radiance's inface)
  normal.cwiseAbs().maxCoeff(&drop);
  t.axis_u = static_cast<std::uint8_t>((drop + 1) % 3);
  t.axis_v = static_cast<std::uint8_t>((drop + 2) % 3);
  const Vec3* v[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    t.u[k] = (*v[k])[t.axis_u];
    t.v[k] = (*v[k])[t.axis_v];
  }
  const bool flip = ((t.u[1] - t.u[0]) * (t.v[2] - t.v[0]) - (t.v[1] - t.v[0]) * (t.u[2] - t.u[0])) < 0.0;
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    // Canonical direction: from the lexicographically smaller end, so the
    // neighbouring triangle computes the very same products.
    const bool swap = std::pair(t.u[j], t.v[j]) < std::pair(t.u[k], t.v[k]);
    if (swap) t.swapped |= static_cast<std::uint8_t>(1u << k);
    if (swap != flip) t.negative |= static_cast<std::uint8_t>(1u << k);
  }
  return t;
}

bool intersect(const FlatTriangle& s, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit) {
  const double ndotd = s.normal_world.dot(d);
  if (std::abs(ndotd) <= kTiny) return false;  // parallel to the plane, as Radiance's o_face
  const double t = (s.offset - s.normal_world.dot(o)) / ndotd;
  if (!(t > t_lo && t < t_hi)) return false;
  const double u = o[s.axis_u] + t * d[s.axis_u];
  const double v = o[s.axis_v] + t * d[s.axis_v];
  for (int k = 0; k < 3; ++k) {
    int p = k, q = (k + 1) % 3;
    if (s.swapped & (1u << k)) std::swap(p, q);
    const double e = (s.u[q] - s.u[p]) * (v - s.v[p]) - (s.v[q] - s.v[p]) * (u - s.u[p]);
    if ((s.negative & (1u << k)) ? e > 0.0 : e < 0.0) return false;
  }
  hit.t = t;
  hit.normal_world = s.normal_world;
  return true;
}

bool intersect(const Sphere& s, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit) {
  const Vec3 oc = o - s.center_world;
  const double a = d.squaredNorm();
  const double b = oc.dot(d);
  // Discriminant from the distance of the line to the centre rather than
  // b^2 - a c: no cancellation for far-away origins and small spheres.
  const Vec3 perp = oc - (b / a) * d;
  const double r2 = s.radius * s.radius;
  const double disc = a * (r2 - perp.squaredNorm());
  if (disc < 0.0) return false;
  const double c = oc.squaredNorm() - r2;
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  double roots[2];
  if (q == 0.0) {
    roots[0] = roots[1] = 0.0;
  } else {
    roots[0] = q / a;
    roots[1] = c / q;
    if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
  }
  for (double t : roots) {
    if (t <= t_lo) continue;
    if (t >= t_hi) return false;
    hit.t = t;
    hit.normal_world = (oc + t * d) / (s.inward ? -s.radius : s.radius);
    hit.normal_world.normalize();
    return true;
  }
  return false;
}

bool intersect(const Cone& s, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit) {
  const Vec3& axis = s.axis_world;
  // Solve from the point of the ray nearest the cone's middle: far origins
  // would otherwise lose the small quadratic terms to cancellation.
  const Vec3 mid = s.p0_world + (0.5 * s.length) * axis;
  const double dd = d.squaredNorm();
  const double t_shift = (mid - o).dot(d) / dd;
  const Vec3 w = o + t_shift * d - s.p0_world;  // shifted origin, relative to p0
  const double s_o = w.dot(axis), s_d = d.dot(axis);  // axial coordinate and its rate
  const Vec3 q_o = w - s_o * axis, q_d = d - s_d * axis;  // radial parts
  const double k = (s.r1 - s.r0) / s.length;  // radius change per unit of axis
  const double r_o = s.r0 + k * s_o;
  const double a = q_d.squaredNorm() - k * k * s_d * s_d;
  const double b = q_o.dot(q_d) - k * r_o * s_d;
  const double c = q_o.squaredNorm() - r_o * r_o;
  double roots[2];
  const int n = solveQuadratic(a, b, c, q_d.squaredNorm() + k * k * s_d * s_d, roots);
  for (int i = 0; i < n; ++i) {
    const double t = t_shift + roots[i];
    if (t <= t_lo) continue;
    if (t >= t_hi) return false;
    const double s_hit = s_o + roots[i] * s_d;
    if (s_hit < 0.0 || s_hit > s.length) continue;  // open ends
    // Second root of the other nappe or the cut-off part: the radius there
    // would be negative, which the axial range excludes when r0, r1 >= 0.
    const Vec3 radial = q_o + roots[i] * q_d;
    const double rl = radial.norm();
    Vec3 n_out = rl > 0.0 ? Vec3((radial / rl - k * axis) / std::sqrt(1.0 + k * k))
                          : Vec3((k > 0.0 ? -1.0 : 1.0) * axis);  // apex: along the axis
    hit.t = t;
    hit.normal_world = s.inward ? Vec3(-n_out) : n_out;
    return true;
  }
  return false;
}

bool intersect(const Ring& s, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit) {
  const double ndotd = s.normal_world.dot(d);
  if (std::abs(ndotd) <= kTiny) return false;  // parallel, as Radiance's o_cone
  const Vec3 oc = o - s.center_world;
  const double t = -oc.dot(s.normal_world) / ndotd;
  if (!(t > t_lo && t < t_hi)) return false;
  const double r2 = (oc + t * d).squaredNorm();
  if (r2 > s.r_outer * s.r_outer || r2 < s.r_inner * s.r_inner) return false;
  hit.t = t;
  hit.normal_world = s.normal_world;
  return true;
}

Box bounds(const Sphere& s) {
  const Vec3 r = Vec3::Constant(s.radius);
  return {s.center_world - r, s.center_world + r};
}

Box bounds(const Cone& s) {
  const Vec3 p1 = s.p0_world + s.length * s.axis_world;
  const Vec3 e0 = diskHalfExtent(s.axis_world, s.r0), e1 = diskHalfExtent(s.axis_world, s.r1);
  return {(s.p0_world - e0).cwiseMin(p1 - e1), (s.p0_world + e0).cwiseMax(p1 + e1)};
}

Box bounds(const Ring& s) {
  const Vec3 e = diskHalfExtent(s.normal_world, s.r_outer);
  return {s.center_world - e, s.center_world + e};
}

}  // namespace engine
