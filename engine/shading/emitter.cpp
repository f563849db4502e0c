// Emitters (Radiance's m_light): light, illum, glow and spotlight surfaces
// as a ray sees them, with the rules that keep a source from being counted
// twice (once by the direct calculation, once by an indirect ray).
#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

RayEngine::Result RayEngine::shadeEmitter(const EmitterMaterial& m, const Texturing& tx, const Ray& ray,
                                          const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                          const Split* split) const {
  const bool shadow = path.ancestry & kShadowBits;
  const double rod = hit.rod(ray);
  const Result black{rad::Color{}, hit.t};
  // A glow farther than its radius is just a bright surface, not a source.
  const auto far_glow = [&](double distance) {
    return m.kind == EmitterKind::glow && m.glow_radius >= -kTiny && distance > m.glow_radius;
  };
  // Over-counting: the direct calculation already counted this source.
  if ((path.ancestry & (kAmbientBits | kSpecularBits)) && !(shadow || rod < 0 || far_glow(hit.t))) return black;
  const LightSource* aimed =
      path.aimed_source >= 0 ? &lights_.sources[static_cast<std::size_t>(path.aimed_source)] : nullptr;
  if (aimed && aimed->object != hit.object) {
    // Aimed at another source: only an illum may let the ray through, and
    // not towards another illum or a glow (that would count light twice).
    bool blocks = m.kind != EmitterKind::illum;
    if (!blocks && !(aimed->flags & kSrcVirtual) && rod > 0) {
      const auto* target = std::get_if<EmitterMaterial>(&materials_[static_cast<std::size_t>(aimed->material)]);
      blocks = target && (target->kind == EmitterKind::illum || target->kind == EmitterKind::glow);
    }
    if (blocks) return black;
  }
  if (m.kind == EmitterKind::illum && (!aimed || aimed->object != hit.object || (aimed->flags & kSrcVirtual))) {
    // An illum is a source only for the rays aimed at it.
    if (m.alternate >= 0) return shadeMaterial(m.alternate, ray, hit, path, sampler, split);
    return passThrough(ray, hit, path, sampler, split);
  }
  const bool hidden = !options_.sources_visible && !shadow && !far_glow(path.eye_distance + hit.t);  // -dv-
  if (!hidden && rod < 0 && !options_.back_faces_visible) return passThrough(ray, hit, path, sampler, split);
  if (capture(split, ray, hit, path)) return {};
  if (hidden || rod < 0) return black;  // the back of a source is black
  if (m.kind == EmitterKind::spotlight && outsideSpot(m, -ray.dir_world)) return black;
  Accum acc{{}, split};
  if (computes(split, ComponentId::direct)) acc.add(ComponentId::direct, mul(m.radiance, texture(tx, ray, hit, path).color));
  return {acc.total, hit.t};
}

}  // namespace engine
