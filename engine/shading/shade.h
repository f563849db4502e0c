#pragma once
// The ray calculation behind Tracer: rpict's raytrace() with every supported
// material's shader and direct() for light sources, independent of how
// surfaces are found. Tracer plugs in SceneGeometry; unit tests plug in a
// tiny analytic intersector. Its parts, along Radiance's seams: the ray tree
// (ray_tree.cpp), direct lighting (direct.cpp), the normal materials
// (normal_material.cpp), glass, mirrors and emitters (glass.cpp, mirror.cpp,
// emitter.cpp); what they share is in shade_internal.h.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "engine/ambient/ambient.h"
#include "engine/shading/components.h"
#include "engine/shading/light_source.h"
#include "engine/medium.h"
#include "engine/shading/material.h"
#include "engine/shading/pattern.h"
#include "engine/ray.h"
#include "engine/render_options.h"
#include "engine/sharded_counter.h"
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

// Light sources and emission go to `direct`; the ambient calculation (or
// the -av term at -ab 0) goes to `indirect_diffuse`.
class RayEngine {
 public:
  // Throws parser::SceneError for unsupported types, bad arguments and
  // illegal light sources; rad::IoError / rad::FormatError for an -af file
  // that cannot be used.
  // `scene_min`/`scene_size`: the scene cube (lower corner, side), which
  // bounds the irradiance cache and sets -ar's radii.
  RayEngine(const parser::Scene& scene, const RenderOptions& options, Intersector intersector, double scene_size,
            const Vec3& scene_min = Vec3::Zero());
  ~RayEngine();

  // Primary rays (state.kind == primary) are traced as traceComponents()
  // and summed in ComponentId order, so that trace(), tpict and capict's
  // composite agree bit for bit.
  TraceResult trace(const Ray& ray, const RayState& state, Sampler& sampler) const;
  Components traceComponents(const Ray& ray, Sampler& sampler, double* distance = nullptr) const;
  // Tracer::tracePrimary / shadeComponents (see tracer.h for the contract).
  std::optional<PrimaryHit> tracePrimary(const Ray& ray, const Sampler& sampler) const;
  ComponentSample shadeComponents(const PrimaryHit& hit, ComponentMask mask) const;
  std::uint64_t rayCount() const { return ray_count_.total(); }
  double sceneSize() const { return scene_size_; }
  const LightSources& lightSources() const { return lights_; }
  // The ambient calculation; null at -ab 0 (or -ad 0), where -av is used.
  const AmbientCalculator* ambientCalculator() const { return ambient_.get(); }

  // Internal per-ray state (public so that the shaders' helpers can use it).
  struct Path {
    std::uint16_t ancestry = 0;   // Radiance's crtype: bits of every ray kind from the primary down
    RayKind kind = RayKind::primary;
    double weight = 1.0;
    int level = 0;
    int aimed_source = -1;        // rsrc: the source a shadow ray (or its continuation) is aimed at
    double eye_distance = 0;      // path length from the primary's origin to this ray's origin
    int ambient_depth = 0;        // ambient calculations in progress above this ray (rdepth)
    double shadow_origin = 0;     // shadow rays: eye_distance where the shadow ray started (for Ts)
    // Where the Monte Carlo variance of this ray's ambient estimates goes
    // (the first-hit component it contributes to; null: not wanted). Only
    // estimates at ambient depth 0 add to it: deeper ones' noise is in the
    // spread of the samples above them.
    double* noise_sink = nullptr;
    Medium medium;                // the participating medium the ray travels in (medium.h)
    ClipState clip;               // antimatter's clipping set and crossings (clip_set.h)
  };
  struct Result {
    rad::Color color;
    double distance = kHuge;      // effective distance (rpict -z); kHuge when nothing was hit
    // The medium's effect on the segment that arrived here is already in
    // `color` (a mist shader that learnt the ray had started inside it).
    bool participated = false;
    // Set by a shader that knows better which medium the ray came through
    // (a dielectric hit from inside): `extinction` replaces the path's for
    // the ray's own attenuation (Radiance's shader changing r->cext).
    // traceRay consumes it: no Result it returns has it set.
    rad::Color extinction;
    bool sets_extinction = false;
  };
  struct Accum;
  // A primary ray's component split, carried down to its first shaded hit
  // (through pass-through surfaces) and no further. At that hit each
  // component draws from its own fork of the pixel's stream, only masked
  // components are computed, and coefficients are recorded when asked.
  struct Split {
    Components* radiance = nullptr;
    std::array<rad::Color, kComponentCount>* coefficient = nullptr;  // filled when non-null
    ComponentMask mask = kAllComponents;
    // tracePrimary(): record the first shaded hit there and shade nothing.
    PrimaryHit* capture = nullptr;
    bool* captured = nullptr;
    // Filled when non-null: each component's Monte Carlo variance (see
    // ComponentSample::variance).
    std::array<double, kComponentCount>* variance = nullptr;
    // Where the medium of the segments before the first hit goes (applied
    // to the split once the first hit is shaded; null: no medium).
    PrimaryMedium* medium = nullptr;
    bool wants(ComponentId id) const { return (mask & componentBit(id)) != 0; }
  };

  Result traceRay(const Ray& ray, const Path& path, Sampler& sampler, const Split* split) const;

  // What a material shader applies when Radiance's raytexture() would: the
  // material's own patterns (after those met on the way to it, `before`).
  struct Texturing {
    const Patterns::Entry* entry = nullptr;
    PatternState before;
  };

 private:
  Result shadeHit(const Ray& ray, const SurfaceHit& hit, const Path& path, Sampler& sampler, const Split* split) const;
  // The modifier that shades a hit: a mesh triangle's own material, or the object's.
  std::int32_t shadingModifier(const SurfaceHit& hit) const;
  // rayshade(): shades the ray with the material reached from object
  // `entry` (a surface's modifier, an alternate, a mixture's side), the
  // patterns on the way included; `incoming` is what patterns before it left.
  Result shadeMaterial(std::int32_t entry, const Ray& ray, const SurfaceHit& hit, const Path& path,
                       Sampler& sampler, const Split* split, const PatternState& incoming = {}) const;
  Result shadeMixture(const Patterns::Mixture& mix, const PatternState& state, const Ray& ray, const SurfaceHit& hit,
                      const Path& path, Sampler& sampler, const Split* split) const;
  // raytexture(): the pattern state a material shades with.
  PatternState texture(const Texturing& tx, const Ray& ray, const SurfaceHit& hit, const Path& path) const;
  PatternHit patternHit(const Ray& ray, const SurfaceHit& hit, const Path& path) const;
  Result escape(const Ray& ray, const Path& path, Sampler& sampler, const Split* split) const;
  Result passThrough(const Ray& ray, const SurfaceHit& hit, const Path& path, Sampler& sampler,
                     const Split* split) const;
  // The normal materials' parts (normal_material.cpp).
  struct NormalHit;
  Result shadeNormal(const NormalMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit, const Path& path,
                     Sampler& sampler, const Split* split) const;
  NormalHit describeNormal(const NormalMaterial& m, const PatternState& pattern, const Ray& ray,
                           const SurfaceHit& hit, const Vec3& normal, double rod, const Path& path) const;
  void normalSpecularTransmission(const NormalHit& n, const Path& path, Sampler& sampler, const Split* split,
                                  Accum& acc, double& distance) const;
  void normalSpecularReflection(const NormalHit& n, const Path& path, Sampler& sampler, const Split* split,
                                Accum& acc) const;
  void normalGlossy(const NormalHit& n, const Path& path, Sampler& sampler, const Split* split, Accum& acc) const;
  void normalDiffuse(const NormalHit& n, const Path& path, Sampler& sampler, const Split* split, Accum& acc) const;
  rad::Color normalSourceCoefficient(const NormalHit& n, const Vec3& l, double omega) const;
  void normalDirect(const NormalHit& n, const Path& path, Sampler& sampler, const Split* split, Accum& acc) const;
  // dielectric and interface (dielectric.cpp).
  Result shadeDielectric(const DielectricMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                         const Path& path, Sampler& sampler, const Split* split) const;
  Result shadeGlass(const GlassMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit, const Path& path,
                    Sampler& sampler, const Split* split) const;
  Result shadeMirror(const MirrorMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit, const Path& path,
                     Sampler& sampler, const Split* split) const;
  Result shadeEmitter(const EmitterMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit, const Path& path,
                      Sampler& sampler, const Split* split) const;
  // The function materials (function_material.cpp).
  Result shadeFunction(const FunctionMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                       const Path& path, Sampler& sampler, const Split* split) const;
  Result shadeBrtdf(const BrtdfMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                    const Path& path, Sampler& sampler, const Split* split) const;
  // The anisotropic materials (aniso_material.cpp, ashik_material.cpp).
  struct AnisoHit;
  struct AshikHit;
  Result shadeAniso(const AnisoMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                    const Path& path, Sampler& sampler, const Split* split) const;
  void anisoGlossy(const AnisoHit& n, const Path& path, Sampler& sampler, const Split* split, Accum& acc) const;
  static rad::Color anisoSourceCoefficient(const AnisoHit& n, const Vec3& l, double omega, double source_jitter);
  Result shadeAshik(const AshikMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                    const Path& path, Sampler& sampler, const Split* split) const;
  void ashikGlossy(const AshikHit& n, const Path& path, Sampler& sampler, const Split* split, Accum& acc) const;
  static rad::Color ashikSourceCoefficient(const AshikHit& n, const Vec3& l, double omega);
  // WGMDfunc (wgmd_material.cpp).
  struct WgmdPart;
  struct WgmdHit;
  Result shadeWgmd(const WgmdMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                   const Path& path, Sampler& sampler, const Split* split) const;
  WgmdPart wgmdPart(const WgmdModifier& mod, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                    const Path& path) const;
  static bool wgmdSpecular(const WgmdSpecular& s, const WgmdPart& p, Patterns::MaterialScope& scope,
                           const Vec3& u_local, rad::Color& color, double& au, double& av, AnisoFrame& frame,
                           bool& pure);
  static rad::Color wgmdSourceCoefficient(const WgmdHit& w, const Vec3& l, double omega, double source_jitter);
  void wgmdGlossy(const WgmdHit& w, const Path& path, Sampler& sampler, const Split* split, Accum& acc) const;
  // mist (mist.cpp): the ray goes on with the volume's medium added or
  // taken away.
  Result shadeMist(const MistMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                   const Path& path, Sampler& sampler, const Split* split) const;
  // rayparticipate() for the segment of `ray` of length `length` in
  // path.medium (or, when a shader set it, r.extinction's clear medium):
  // extinction of `r.color`, ambient and source light scattered in. Below
  // the first hit it changes r.color with `sampler`'s numbers. On a primary
  // segment (split->medium set) it draws from a fork of `sampler` (the
  // stream as it was when the segment started): the segment of the first
  // shaded hit changes the split in place (its components, coefficients,
  // and its direct part gets the light scattered in), the segments before
  // it compose into the split's record. Does nothing when r.participated is
  // set; clears it and r.sets_extinction.
  void participate(Result& r, const Ray& ray, double length, const Path& path, Sampler& sampler,
                   const Split* split) const;
  // srcscatter(): the light of path.medium's sources scattered into the segment.
  rad::Color sourceScatter(const Ray& ray, double length, const Path& path, Sampler& sampler) const;
  // The medium a primary ray starts in (-me -ma -mg).
  Medium globalMedium() const;
  // A primary ray's split once traced: the medium before its first hit applied.
  static void applyPrimaryMedium(const PrimaryMedium& m, Components& radiance,
                                 std::array<rad::Color, kComponentCount>* coefficient, bool wants_direct);
  // prism1, prism2 (prism.cpp).
  Result shadePrism(const PrismMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                    const Path& path, Sampler& sampler, const Split* split) const;
  // antimatter (antimatter.cpp).
  Result shadeAntimatter(const AntimatterMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                         const Path& path, Sampler& sampler, const Split* split) const;

  // BSDF and aBSDF (bsdf_material.cpp).
 public:
  struct BsdfHit;

 private:
  Result shadeBsdf(const BsdfMaterial& m, const Texturing& tx, const Ray& ray, const SurfaceHit& hit,
                   const Path& path, Sampler& sampler, const Split* split) const;
  void sampleDistribution(BsdfHit& h, bool transmission, bool hitfront, const Ray& ray, const SurfaceHit& hit,
                          const Path& path, Sampler& sampler, const Split* split, Accum& acc,
                          double& distance) const;

  // One specular child ray of component `id` at `hit` (glass's, BRTDfunc's,
  // plastic's pure reflection and transmission): notes the coefficient and,
  // when the split wants the component and spawn() lets the ray go, traces
  // `child_ray` and adds its radiance times the coefficient (as spawn() left
  // it) to `acc`; returns what it traced and what it added. The child
  // travels in `child_medium` when given, else the path's.
  struct SpecularChild {
    Result traced;
    rad::Color added;
  };
  std::optional<SpecularChild> specularChild(ComponentId id, RayKind kind, rad::Color coef, const Ray& child_ray,
                                             const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                             const Split* split, Accum& acc,
                                             const Medium* child_medium = nullptr) const;
  // rayorigin(): the child's path; false when -lr/-lw (or roulette) stop it.
  // May scale `coef` (roulette survivors).
  bool spawn(const Path& parent, double parent_t, RayKind kind, rad::Color* coef, Path& child,
             Sampler& sampler) const;
  // multambient(): `coef` times the indirect light arriving at `point`.
  // `surface_normal` is the normal flipped towards the ray; `shading_normal`
  // the side gathered from (-surface_normal for diffuse transmission).
  // `hit` is the surface hit (its distance and object); `path` the arriving ray's.
  // `noise_sink`, when non-null, gets the estimate's variance added (in the
  // brightness of the value returned, times the path's weight squared).
  rad::Color ambient(const rad::Color& coef, const SurfaceHit& hit, const Vec3& surface_normal_world,
                     const Vec3& shading_normal_world, const Path& path, Sampler& sampler,
                     double* noise_sink) const;
  // srcvalue(): the radiance of source `index` along `ray`, tested against
  // that source (and, for virtual ones, the mirrors relaying it) only.
  // `path` is the shadow ray's (its lengths feed the source's patterns).
  rad::Color sourceRadiance(int index, const Ray& ray, const Path& path, int depth) const;

  // A surface's coefficient for a light-source sample (dirnorm()): direction
  // and solid angle to colour. Non-owning, like Intersector.
  struct SourceCoefficient {
    const void* context = nullptr;
    rad::Color (*function)(const void* context, const Vec3& dir_world, double solid_angle_sr) = nullptr;
    rad::Color operator()(const Vec3& dir_world, double solid_angle_sr) const {
      return function(context, dir_world, solid_angle_sr);
    }
  };
  // direct(): adds every source's contribution at `point`, shadow-tested
  // adaptively (-dt, -dc); `normal` faces the arriving ray.
  // `shadow_weight`: the shadow rays' weight (the path's, less the medium's
  // estimate up to the point), which sets how finely sources are split.
  void direct(const Vec3& point_world, const Vec3& normal_world, const Path& path, Accum& accum,
              Sampler& sampler, SourceCoefficient coefficient, double shadow_weight) const;
  // A material's direct light at `hit` (`normal` facing the arriving ray),
  // added to `acc` when the split wants it. At a first hit the shadow-test
  // threshold (-dt) sees the direct light only, so that the direct
  // component does not depend on the others.
  void directAt(const SurfaceHit& hit, const Vec3& normal_world, const Path& path, Sampler& sampler,
                const Split* split, Accum& acc, SourceCoefficient coefficient) const;

  const parser::Scene& scene_;
  RenderOptions options_;
  Intersector intersect_;
  double scene_size_;
  MaterialTable materials_;
  Patterns patterns_;
  LightSources lights_;
  // One cache shared by all threads (lock-free lookups, see ambient_cache.h).
  std::unique_ptr<AmbientCalculator> ambient_;
  // Per modifier index: the surface's material fails -ae/-ai (use -av only).
  std::vector<char> ambient_excluded_;
  mutable ShardedCounter ray_count_;
  // Each mist material's light sources (MistMaterial::sources indexes it).
  std::vector<ScatterSources> mist_sources_;
  // The options srcscatter() samples a source with: one part (nopart()).
  RenderOptions scatter_options_;
};

}  // namespace engine
