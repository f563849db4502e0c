#pragma once
// rpict's ray calculation: shading of every supported material, direct
// lighting from every light source, the ray tree with its weights and limits.
// A Tracer is immutable after construction and shared by all threads; all
// per-ray state travels in RayState and the per-pixel Sampler.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/geometry/instance_geometry.h"
#include "engine/medium.h"
#include "engine/ray.h"
#include "engine/render_options.h"
#include "engine/sampler.h"
#include "engine/shading/clip_set.h"
#include "engine/shading/components.h"
#include "parser/scene.h"
#include "rad/color.h"

namespace engine {

// Radiance's ray kinds; they decide reflection levels, weights and which rays
// see light sources (rpict-options.md §5, scene-format.md §4.5).
enum class RayKind : std::uint8_t {
  primary, reflected, refracted, trans, rspecular, tspecular, rambient, tambient, rshadow, tshadow,
};

struct RayState {
  RayKind kind = RayKind::primary;
  double weight = 1.0;        // product of coefficients' maxima along the tree
  int reflection_level = 0;   // rlvl: counts reflected kinds only
  // True when an ancestor was an ambient or rough-specular ray: such rays see
  // the front of light sources as black (the direct calculation covers them).
  bool diffuse_ancestry = false;
};

// A primary ray's first hit, from which shadeComponents() launches the
// component rays (capict makes it again for each pass by re-tracing the
// cell's primary ray: the same hit, bit for bit).
//
// The first hit is the first surface that shades the ray: surfaces a primary
// ray passes straight through (void or non-material modifiers, an illum
// without alternate, back faces under -bv-, transparent materials under -i)
// are skipped, and `ray` is then the segment that left the last of them (same
// direction, origin on it, what is left of the -va clipping distance).
struct PrimaryHit {
  Ray ray;              // the primary ray (or its last segment, see above)
  SurfaceHit hit;       // point, normal, object (hence material), t along `ray`
  // The sampler state right after the primary ray was made: every component
  // draws its own stream from it (Sampler::fork), so a component computes the
  // same value whether it is computed alone or with all the others.
  Sampler sampler;
  double travelled = 0;  // distance from the eye to ray.origin_world (0 unless passed through)
  // The medium the primary ray arrives in (its scattering sources copied
  // here), and what the medium between the eye and the hit does to the
  // light from it (medium.h).
  Medium medium;
  ScatterSources scatter;
  PrimaryMedium segments;
  double weight = 1;  // the arriving ray's weight (less than 1 when a mist's medium lowered it)
  ClipState clip;        // what antimatter crossed on the way left the ray (clip_set.h)
};

// A primary ray's components, computed for the components in the mask (the
// others are zero), with each component's material coefficient at the first
// hit (computed for all, cheaply): radiance = coefficient x incoming light
// per channel. capict interpolates the incoming light and multiplies by each
// cell's own coefficient (the paper's Fig. 4b).
// Coefficients: direct 1; indirect_diffuse C·rdiff (+ the specular colour
// below -st) plus C·tdiff for diffuse transmission (the sum when both, so
// that incoming = radiance / coefficient is their weighted mean);
// indirect_specular the specular colour plus C·tspec for pure specular
// transmission; indirect_glossy likewise for rough rays above -st; mirror C;
// glass_reflection R; glass_transmission T. Zero for components the
// material does not have (and for every component when the ray escapes).
// With an irradiance cache (-ab > 0, -aa > 0) a component's value also
// depends on the records the other components' rays have stored before, so
// "alone equals with all" holds exactly at -ab 0, at -aa 0, or with a frozen
// cache (AmbientCalculator::setFrozen).
// `variance`: per component, the estimated variance of its brightness
// (rad::brightness of its radiance) from the Monte Carlo ambient estimates
// behind it, i.e. -aa 0's noise: each path's top estimate contributes its
// hemisphere's variance times the squared weight it reaches the pixel with.
// 0 without such estimates (cached or -av ambient, direct light); glossy
// rays' own choice of direction is not counted.
struct ComponentSample {
  Components radiance;
  std::array<rad::Color, kComponentCount> coefficient{};
  std::array<double, kComponentCount> variance{};
};

struct TraceResult {
  rad::Color radiance;   // W/sr/m^2 per channel
  double distance = 0;   // rpict's effective ray distance (for -z), kHuge for misses
};

// What component-based sampling needs of a tracer: a primary ray's first
// hit, its components there, and the radiance of rays that hit nothing. The
// Tracer is one; the component sampler's tests use a small analytic one. One
// call per grid cell and pass, so the indirection costs nothing beside the
// rays behind it.
class ComponentTracer {
 public:
  virtual ~ComponentTracer() = default;
  // See Tracer.
  virtual std::optional<PrimaryHit> tracePrimary(const Ray& ray, const Sampler& sampler) const = 0;
  virtual ComponentSample shadeComponents(const PrimaryHit& hit, ComponentMask mask) const = 0;
  virtual Components traceComponents(const Ray& ray, Sampler& sampler) const = 0;
  // Runs task(0) .. task(count - 1) concurrently, each on one thread. The
  // default is a plain parallel loop; the Tracer runs them as its irradiance
  // cache needs for a fill order fixed by the task numbers
  // (AmbientCalculator::runTasks).
  virtual void runTasks(std::size_t count, const std::function<void(std::size_t)>& task) const;
};

// The cube that bounds the scene for the ray calculation, as rpict keeps
// the octree's: -ar's radii, the irradiance cache's cube and the ambient
// distance limit come from it.
struct SceneCube {
  Vec3 origin = Vec3::Zero();  // lower corner
  double size = 0.0;           // side
};

class Tracer final : public ComponentTracer {
 public:
  // Builds the geometry, materials and light sources of `scene`. Throws
  // parser::SceneError for objects the engine cannot render, naming the first
  // use ("type 'brightfunc' not supported yet: first used at scene.rad:12").
  // `scene` must outlive the Tracer. `octrees` reads the octrees that
  // `instance` objects name (each file once); without it instances are
  // refused ("type 'instance' not supported yet"). `cube`: the octree's when
  // the scene came from one; without it, the surfaces' bounds (lower corner,
  // largest extent) stand for it.
  Tracer(const parser::Scene& scene, const RenderOptions& options, const OctreeLoader& octrees = {},
         const std::optional<SceneCube>& cube = std::nullopt);
  Tracer(Tracer&&) noexcept;
  ~Tracer();

  // rpict's raytrace(): radiance arriving along `ray`.
  TraceResult trace(const Ray& ray, const RayState& state, Sampler& sampler) const;

  // A primary ray's radiance split by component at its first hit. Summing the
  // components gives trace()'s radiance for the same sampler state (up to
  // summation order: tpict sums Components::total(), as capict composites).
  Components traceComponents(const Ray& ray, Sampler& sampler) const override;

  // capict: the first hit of a primary ray (std::nullopt when it escapes or is
  // clipped; then traceComponents() gives its radiance, all under `direct`).
  std::optional<PrimaryHit> tracePrimary(const Ray& ray, const Sampler& sampler) const override;
  // The components in `mask` at a recorded first hit. For any hit and mask,
  // shadeComponents(hit, kAllComponents).radiance equals traceComponents() of
  // the same ray and sampler, component by component, bit for bit.
  ComponentSample shadeComponents(const PrimaryHit& hit, ComponentMask mask) const override;
  // With the irradiance cache and -ao on, in waves whose records are
  // published in a fixed order (AmbientCalculator::runTasks): the samplers
  // run every cell through it, so that pictures do not depend on the thread
  // count.
  void runTasks(std::size_t count, const std::function<void(std::size_t)>& task) const override;

  // Number of rays traced so far by all threads (for -t progress reports).
  std::uint64_t rayCount() const;
  // The irradiance cache's records and memory ({0, 0} without a cache).
  struct AmbientStats {
    std::size_t records = 0, bytes = 0;
  };
  AmbientStats ambientStats() const;

  // The scene cube's side (SceneCube), for -ar.
  double sceneSize() const;

  // What building the scene found questionable but rendered as Radiance does
  // ("file:line: polygon 'p': zero area"), for the program to print unless -w.
  const std::vector<std::string>& warnings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace engine
