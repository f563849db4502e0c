// Tracer: the ray calculation (RayEngine, engine/shading/shade.h) on the
// scene's Embree geometry (SceneGeometry, engine/geometry/geometry.h).
#include "engine/tracer.h"

#include <tbb/parallel_for.h>

#include "engine/ambient/ambient.h"
#include "engine/geometry/geometry.h"
#include "engine/geometry/instance_geometry.h"
#include "engine/shading/shade.h"

namespace engine {

namespace {

bool hasInstances(const parser::Scene& scene) {
  for (const parser::Object& o : scene.objects())
    if (o.type == parser::Type::instance) return true;
  return false;
}

}  // namespace

struct Tracer::Impl {
  // With instances, the scene's objects and its octrees' in one table, which
  // the shading uses in place of `scene`.
  std::unique_ptr<InstancedScene> instanced;
  SceneGeometry geometry;
  RayEngine engine;

  static std::optional<SurfaceHit> intersect(const void* context, const Ray& ray) {
    return static_cast<const SceneGeometry*>(context)->intersect(ray);
  }

  Impl(const parser::Scene& scene, const RenderOptions& options, const OctreeLoader& octrees,
       const std::optional<SceneCube>& cube)
      : instanced(octrees && hasInstances(scene) ? InstancedScene::assemble(scene, octrees) : nullptr),
        geometry(instanced ? SceneGeometry::build(*instanced) : SceneGeometry::build(scene)),
        engine(instanced ? instanced->objects() : scene, options, Intersector{&geometry, &Impl::intersect},
               cube ? cube->size : geometry.size(), cube ? cube->origin : geometry.boundsMin()) {}
};

Tracer::Tracer(const parser::Scene& scene, const RenderOptions& options, const OctreeLoader& octrees,
               const std::optional<SceneCube>& cube)
    : impl_(std::make_unique<Impl>(scene, options, octrees, cube)) {}
Tracer::Tracer(Tracer&&) noexcept = default;
Tracer::~Tracer() = default;

TraceResult Tracer::trace(const Ray& ray, const RayState& state, Sampler& sampler) const {
  return impl_->engine.trace(ray, state, sampler);
}

Components Tracer::traceComponents(const Ray& ray, Sampler& sampler) const {
  return impl_->engine.traceComponents(ray, sampler);
}

std::optional<PrimaryHit> Tracer::tracePrimary(const Ray& ray, const Sampler& sampler) const {
  return impl_->engine.tracePrimary(ray, sampler);
}

ComponentSample Tracer::shadeComponents(const PrimaryHit& hit, ComponentMask mask) const {
  return impl_->engine.shadeComponents(hit, mask);
}

void ComponentTracer::runTasks(std::size_t count, const std::function<void(std::size_t)>& task) const {
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) { task(k); });
}

void Tracer::runTasks(std::size_t count, const std::function<void(std::size_t)>& task) const {
  if (const AmbientCalculator* a = impl_->engine.ambientCalculator()) {
    a->runTasks(count, task);
    return;
  }
  ComponentTracer::runTasks(count, task);
}

std::uint64_t Tracer::rayCount() const { return impl_->engine.rayCount(); }
Tracer::AmbientStats Tracer::ambientStats() const {
  const AmbientCalculator* a = impl_->engine.ambientCalculator();
  return a ? AmbientStats{a->cacheSize(), a->memoryBytes()} : AmbientStats{};
}

double Tracer::sceneSize() const { return impl_->engine.sceneSize(); }

const std::vector<std::string>& Tracer::warnings() const { return impl_->geometry.warnings(); }

}  // namespace engine
