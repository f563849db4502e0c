#pragma once
// The engine's geometric vocabulary: rad/maths.h's names (used unqualified
// throughout the engine), rays and the surface hits they find, in world
// coordinates and units.
#include <cstdint>
#include <limits>

#include "rad/maths.h"

namespace engine {

struct InstanceTransform;  // engine/geometry/instance_geometry.h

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
  // Inside an instance: the coordinates the object's patterns see (the
  // octree's, Radiance's rox), their transform to the scene's; null when
  // they are the scene's own.
  const InstanceTransform* frame = nullptr;

  // Radiance's rod: > 0 when the ray hit the front side.
  double rod(const Ray& ray) const { return -ray.dir_world.dot(normal_world); }
};

}  // namespace engine
