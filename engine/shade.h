#pragma once
// The ray calculation behind Tracer: rpict's raytrace() with every supported
// material's shader and direct() for light sources, independent of how
// surfaces are found. Tracer plugs in SceneGeometry; unit tests plug in a
// tiny analytic intersector.
#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/light_source.h"
#include "engine/material.h"
#include "engine/ray.h"
#include "engine/render_options.h"
#include "engine/sampler.h"
#include "engine/tracer.h"
#include "parser/scene.h"

namespace engine {

// A non-owning "find the nearest surface" callback: one indirect call per
// intersection query, negligible beside the BVH traversal it leads to.
struct Intersector {
  const void* context = nullptr;
  std::optional<SurfaceHit> (*function)(const void* context, const Ray& ray) = nullptr;
  std::optional<SurfaceHit> operator()(const Ray& ray) const { return function(context, ray); }
};

// Components at -ab 0: light sources and emission go to `direct`, and the
// -av ambient term goes to `indirect_diffuse` (it is what the ambient
// calculation will replace), so that the breakable diffuse buffer already
// holds its stand-in.
class RayEngine {
 public:
  // Throws parser::SceneError for unsupported types, bad arguments, illegal
  // light sources, and for -ab > 0 (indirect lighting comes later).
  RayEngine(const parser::Scene& scene, const RenderOptions& options, Intersector intersector, double scene_size);

  TraceResult trace(const Ray& ray, const RayState& state, Sampler& sampler) const;
  Components traceComponents(const Ray& ray, Sampler& sampler) const;
  std::uint64_t rayCount() const { return ray_count_.load(std::memory_order_relaxed); }
  double sceneSize() const { return scene_size_; }
  const LightSources& lightSources() const { return lights_; }

  // Internal per-ray state (public so the shaders in shade.cpp can use it).
  struct Path {
    std::uint16_t ancestry = 0;   // Radiance's crtype: bits of every ray kind from the primary down
    RayKind kind = RayKind::primary;
    double weight = 1.0;
    int level = 0;
    int aimed_source = -1;        // rsrc: the source a shadow ray (or its continuation) is aimed at
    double eye_distance = 0;      // path length from the primary's origin to this ray's origin
    int ambient_depth = 0;        // ambient calculations in progress above this ray (rdepth)
  };
  struct Result {
    rad::Color color;
    double distance = 1e10;       // effective distance (rpict -z); 1e10 when nothing was hit
  };
  struct Accum;

  Result traceRay(const Ray& ray, const Path& path, Sampler& sampler, Components* split) const;

 private:
  Result shadeHit(const Ray& ray, const SurfaceHit& hit, const Path& path, Sampler& sampler, Components* split) const;
  Result shadeMaterial(std::int32_t material, const Ray& ray, const SurfaceHit& hit, const Path& path,
                       Sampler& sampler, Components* split) const;
  Result escape(const Ray& ray, const Path& path, Sampler& sampler, Components* split) const;
  Result passThrough(const Ray& ray, const SurfaceHit& hit, const Path& path, Sampler& sampler,
                     Components* split) const;
  Result shadeNormal(const NormalMaterial& m, const Ray& ray, const SurfaceHit& hit, const Path& path,
                     Sampler& sampler, Components* split) const;
  Result shadeGlass(const GlassMaterial& m, const Ray& ray, const SurfaceHit& hit, const Path& path,
                    Sampler& sampler, Components* split) const;
  Result shadeMirror(const MirrorMaterial& m, const Ray& ray, const SurfaceHit& hit, const Path& path,
                     Sampler& sampler, Components* split) const;
  Result shadeEmitter(const EmitterMaterial& m, const Ray& ray, const SurfaceHit& hit, const Path& path,
                      Sampler& sampler, Components* split) const;

  // rayorigin(): the child's path; false when -lr/-lw (or roulette) stop it.
  // May scale `coef` (roulette survivors).
  bool spawn(const Path& parent, double parent_t, RayKind kind, rad::Color* coef, Path& child,
             Sampler& sampler) const;
  // multambient(): `coef` times the indirect light arriving at `point`.
  // `surface_normal` is the normal flipped towards the ray; `shading_normal`
  // the side gathered from (-surface_normal for diffuse transmission).
  rad::Color ambient(const rad::Color& coef, const Vec3& point_world, const Vec3& surface_normal_world,
                     const Vec3& shading_normal_world, const Path& path, Sampler& sampler) const;
  // srcvalue(): the radiance of source `index` along `ray`, tested against
  // that source (and, for virtual ones, the mirrors relaying it) only.
  rad::Color sourceRadiance(int index, const Ray& ray, int depth) const;

  template <class Coefficient>
  // direct(): adds every source's contribution at `point`, shadow-tested
  // adaptively (-dt, -dc); `normal` faces the arriving ray.
  void direct(const Vec3& point_world, const Vec3& normal_world, const Path& path, Accum& accum,
              Sampler& sampler, const Coefficient& coefficient) const;

  const parser::Scene& scene_;
  RenderOptions options_;
  Intersector intersect_;
  double scene_size_;
  std::vector<MaterialParams> materials_;
  LightSources lights_;
  mutable std::atomic<std::uint64_t> ray_count_{0};
};

}  // namespace engine
