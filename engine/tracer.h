#pragma once
// rpict's ray calculation: shading of every supported material, direct
// lighting from every light source, the ray tree with its weights and limits.
// A Tracer is immutable after construction and shared by all threads; all
// per-ray state travels in RayState and the per-pixel Sampler.
#include <array>
#include <cstdint>
#include <memory>

#include "engine/ray.h"
#include "engine/render_options.h"
#include "engine/sampler.h"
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

// What the components of the paper's component-based sampling are. The
// radiance of a primary ray is the sum of these at its first hit; emission
// and light seen through mirrors/glass are folded into the non-breakable ones.
enum class ComponentId : std::uint8_t {
  direct,                 // light sources (incl. virtual ones) and emission
  mirror,                 // mirror reflection (non-breakable)
  glass_transmission,     // non-breakable
  indirect_diffuse,       // breakable: ambient reflected and transmitted (the -av term at -ab 0)
  indirect_specular,      // breakable: pure specular reflection/transmission rays
  indirect_glossy,        // breakable: rough specular rays
  glass_reflection,       // breakable
  count,
};
inline constexpr int kComponentCount = static_cast<int>(ComponentId::count);

struct Components {
  std::array<rad::Color, kComponentCount> radiance{};
  rad::Color total() const {
    rad::Color sum;
    for (const auto& c : radiance) sum += c;
    return sum;
  }
};

struct TraceResult {
  rad::Color radiance;   // W/sr/m^2 per channel
  double distance = 0;   // rpict's effective ray distance (for -z), 1e10 for misses
};

class Tracer {
 public:
  // Builds the geometry, materials and light sources of `scene`. Throws
  // parser::SceneError for objects the engine cannot render, naming the first
  // use ("type 'brightfunc' not supported yet: first used at scene.rad:12").
  // `scene` must outlive the Tracer.
  Tracer(const parser::Scene& scene, const RenderOptions& options);
  Tracer(Tracer&&) noexcept;
  ~Tracer();

  // rpict's raytrace(): radiance arriving along `ray`.
  TraceResult trace(const Ray& ray, const RayState& state, Sampler& sampler) const;

  // A primary ray's radiance split by component at its first hit. Summing the
  // components gives trace()'s radiance for the same sampler state.
  Components traceComponents(const Ray& ray, Sampler& sampler) const;

  // Number of rays traced so far by all threads (for -t progress reports).
  std::uint64_t rayCount() const;

  // Bounds of the scene, for -ar and for epsilons.
  double sceneSize() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace engine
