#pragma once
// Analytic ray-surface intersection in double precision for the engine's
// primitives: polygon triangles (tested against their polygon's exact plane),
// spheres/bubbles, cones/cups/cylinders/tubes (one type: a cylinder is a cone
// with equal radii) and rings. Each test returns the first hit with
// t_lo < t < t_hi in the shape's own orientation (Radiance's `ron`); the
// caller decides between coincident hits. Pure functions, no shared state.
#include <cstdint>

#include "engine/ray.h"

namespace engine {

struct ShapeHit {
  double t = 0.0;   // world units along the ray
  Vec3 normal_world;  // unit, in the surface's orientation
};

// One triangle of a triangulated polygon. The hit point is found on the
// polygon's plane (the same for all its triangles, so they agree on it) and
// tested in 2D against edge functions stored in a canonical direction: two
// triangles sharing an edge evaluate the same expression with opposite signs,
// so a point on a shared (or seam) edge is never missed by both.
struct FlatTriangle {
  Vec3 normal_world;    // the polygon's unit normal
  double offset = 0.0;  // plane: normal . x == offset
  // The corners in the polygon's projection plane (coordinates axis_u,
  // axis_v). Edge k runs from corner k to corner k + 1, evaluated from its
  // lexicographically smaller end p to the other q as
  //   sign * ((q.u - p.u) * (v - p.v) - (q.v - p.v) * (u - p.u)) >= 0 inside,
  // the differences taken at each test: 88 bytes a triangle rather than the
  // 176 that stored differences took, for the same products bit for bit.
  double u[3], v[3];
  std::int32_t object = -1;
  std::uint8_t axis_u = 0, axis_v = 1;
  std::uint8_t swapped = 0;   // bit k: edge k starts at corner k + 1 (the smaller end)
  std::uint8_t negative = 0;  // bit k: edge k's sign is -1
};

struct Sphere {
  Vec3 center_world;
  double radius = 1.0;
  bool inward = false;  // bubble
  std::int32_t object = -1;
};

// Open truncated cone from p0 (radius r0) along unit axis for `length`
// (radius r1 at the far end); r0 == r1 is a cylinder. Radii >= 0.
struct Cone {
  Vec3 p0_world;
  Vec3 axis_world;  // unit
  double length = 1.0;
  double r0 = 1.0, r1 = 1.0;
  bool inward = false;  // cup, tube
  std::int32_t object = -1;
};

// Annulus r_inner <= |x - centre| <= r_outer in the plane through centre
// perpendicular to the unit normal; r_inner == 0 is a disk.
struct Ring {
  Vec3 center_world;
  Vec3 normal_world;  // unit
  double r_inner = 0.0, r_outer = 1.0;
  std::int32_t object = -1;
};

// Builds a triangle from three vertices of a polygon (already on or near its
// plane); `normal`/`offset` are the polygon's plane. The projection axes drop
// the normal's largest component.
FlatTriangle makeFlatTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal, double offset,
                              std::int32_t object);

// Ray: origin `o`, direction `d` (unit). Hits with t_lo < t < t_hi.
bool intersect(const FlatTriangle& s, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit);
bool intersect(const Sphere& s, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit);
bool intersect(const Cone& s, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit);
bool intersect(const Ring& s, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit);

// Axis-aligned bounds, world units (exact, not padded).
struct Box {
  Vec3 lo, hi;
};
Box bounds(const Sphere& s);
Box bounds(const Cone& s);
Box bounds(const Ring& s);

}  // namespace engine
