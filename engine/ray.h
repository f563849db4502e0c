#pragma once
// The engine's geometric vocabulary: rad/maths.h's names (used unqualified
// throughout the engine), rays and the surface hits they find, in world
// coordinates and units.
#include <cstdint>
#include <limits>

#include "rad/maths.h"

namespace engine {

using rad::kHuge;
using rad::kPi;
using rad::kTiny;
using rad::orthonormalBasis;
using rad::Vec2;
using rad::Vec3;

struct Ray {
  Vec3 origin_world;
  Vec3 dir_world;  // unit length
  // Hits are searched for in (tmin, tmax), distances in world units.
  double tmin = 0.0;
  double tmax = std::numeric_limits<double>::infinity();
};

struct FunctionTransform;  // engine/shading/pattern.h

struct SurfaceHit {
  double t = 0.0;  // distance from the ray origin, world units
  Vec3 point_world;
  // Unit geometric normal in the surface's own orientation (Radiance's `ron`):
  // outward for spheres, cones and cylinders, inward for bubbles, cups and
  // tubes; the polygon's counter-clockwise side; the ring's given direction.
  // Shaders flip it towards the ray as each material requires.
  Vec3 normal_world;
  std::int32_t object = -1;  // index into parser::Scene::objects() of the surface
  bool flat = false;         // polygon or ring (Radiance's "flat" surfaces)

  // Set by mesh triangles (Radiance's o_mesh): the interpolated vertex
  // normal's difference from normal_world (Radiance's pert, before any
  // texture); the local (u,v) coordinates (Lu Lv; 0 without); the triangle's
  // own material when the mesh object's modifier is void (an object index;
  // -1: the object's modifier shades), and then the mesh's transform, the
  // coordinates patterns on that material work in (Radiance's rox).
  // Inside an instance whose objects keep their own materials, `placement`
  // is the octree's transform (instance_geometry.h), for the same reason.
  Vec3 perturbation = Vec3::Zero();
  Vec2 uv = Vec2::Zero();
  std::int32_t modifier = -1;
  const FunctionTransform* placement = nullptr;

  // Radiance's rod: > 0 when the ray hit the front side.
  double rod(const Ray& ray) const { return -ray.dir_world.dot(normal_world); }
};

}  // namespace engine
