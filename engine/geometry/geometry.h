#pragma once
// The scene's surfaces in an Embree 3 BVH: polygons triangulated (concave ones
// and Radiance's seam holes included), spheres, bubbles, cones, cups,
// cylinders, tubes, rings and the triangles of meshes (mesh_geometry.h)
// intersected in double precision as Embree user geometry. Thread-safe for concurrent intersect() calls.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/ray.h"
#include "parser/scene.h"

namespace engine {

class InstancedScene;

class SceneGeometry {
 public:
  // Every surface object of `scene` (types polygon, sphere, bubble, cone, cup,
  // cylinder, tube, ring; `source` objects are distant lights, kept apart).
  // Throws parser::SceneError (file:line: type 'name': reason) for geometry
  // that cannot be built, e.g. a degenerate ring, and for surface types the
  // engine cannot render yet (instance): "type 'instance' not supported
  // yet: first used at scene.rad:12".
  static SceneGeometry build(const parser::Scene& scene);
  // The same with instances (instance_geometry.h): each octree's surfaces
  // are built once and shared by its placements. A hit inside an instance
  // names the object that shades it (the octree's own surface, or the
  // outermost instance with a modifier) and carries the coordinates its
  // patterns see (SurfaceHit::frame). `scene` must outlive the geometry.
  static SceneGeometry build(const InstancedScene& scene);

  SceneGeometry(SceneGeometry&&) noexcept;
  SceneGeometry& operator=(SceneGeometry&&) noexcept;
  ~SceneGeometry();

  // The nearest surface with tmin < t < tmax and t > kTiny relative to the
  // scene scale. Coincident hits (within kTiny) are ordered as Radiance's
  // rayreject does: a surface with a material beats one without, opaque
  // beats transparent, the front side beats the back, then the later-defined
  // modifier wins (for the same modifier, the later-defined object).
  // The epsilon is kTiny, widened to 1e-10 of the scene size or of the ray
  // origin's distance from 0 when those exceed 1e4 (round-off beyond FTINY).
  std::optional<SurfaceHit> intersect(const Ray& ray) const;

  // Whether any surface lies at tmin < t < tmax (t > kTiny relative to the
  // scene scale): shadow rays that need no nearest hit and no tie-breaking.
  bool occluded(const Ray& ray) const;

  // Axis-aligned bounds of all surfaces, world units; size() is the largest
  // extent (Radiance's octree cube size, used for -ar and epsilons).
  Vec3 boundsMin() const;
  Vec3 boundsMax() const;
  double size() const;

  // Indices of the `source` objects (distant lights), in scene order.
  const std::vector<std::int32_t>& distantSources() const;

  // Problems Radiance only warns about, collected instead of printed, each
  // "file:line: type 'name': what" (zero-area polygon, ignored; non-planar
  // vertex; negative radius, turned inside out; unknown orientation, ignored).
  const std::vector<std::string>& warnings() const;

  // What the geometry holds: primitives stored (each octree's once, however
  // many placements), and instance placements (nested ones flattened).
  struct Stats {
    std::size_t primitives = 0, placements = 0;
  };
  Stats stats() const;

 private:
  SceneGeometry();
  static SceneGeometry buildFrom(const parser::Scene& scene, const InstancedScene* instanced);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace engine
