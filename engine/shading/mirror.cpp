// Mirrors (Radiance's m_mirror): one reflected ray, the alternate material
// for rays that must not see the mirror, and the relay of virtual sources.
#include <algorithm>

#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

RayEngine::Result RayEngine::shadeMirror(const MirrorMaterial& m, const Texturing& tx, const Ray& ray,
                                         const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                         const Split* split) const {
  const double rod = hit.rod(ray);
  const LightSource* aimed =
      path.aimed_source >= 0 ? &lights_.sources[static_cast<std::size_t>(path.aimed_source)] : nullptr;
  const bool relaying = aimed && aimed->object == hit.object;
  if (m.alternate != kNoAlternate && !relaying) {
    // Rays that may see the alternate without counting a source twice.
    const bool pass_ok = rod < 0 || !(path.ancestry & (kAmbientBits | kSpecularBits));
    if (m.alternate >= 0) {
      if (pass_ok) return shadeMaterial(m.alternate, ray, hit, path, sampler, split);
      if (isTransparent(materials_[static_cast<std::size_t>(m.alternate)]))
        return shadeMaterial(m.alternate, ray, hit, path, sampler, split);
    } else if (pass_ok) {
      return passThrough(ray, hit, path, sampler, split);
    }
  }
  if (aimed && !relaying) return {rad::Color{}, hit.t};  // a shadow ray aimed elsewhere
  if (rod < 0 && !options_.back_faces_visible) return passThrough(ray, hit, path, sampler, split);
  if (capture(split, ray, hit, path)) return {};
  if (rod < 0) return {rad::Color{}, hit.t};  // the back is black
  const PatternState pattern = texture(tx, ray, hit, path);
  rad::Color coef = mul(m.color, pattern.color);
  noteCoefficient(split, ComponentId::mirror, coef);
  if (!computes(split, ComponentId::mirror)) return {rad::Color{}, hit.t};
  Sampler mirror_storage = sampler;
  Sampler& stream = componentStream(split, ComponentId::mirror, sampler, mirror_storage);
  Path child;
  const bool go = spawn(path, hit.t, RayKind::reflected, &coef, child, stream);
  routeNoise(split, ComponentId::mirror, child);
  if (relaying) {
    child.aimed_source = aimed->parent;  // the image's source is the next target
  } else if (!go) {
    return {rad::Color{}, hit.t};
  }
  Vec3 dir = (ray.dir_world + 2.0 * rod * hit.normal_world).normalized();
  // Textures bend ordinary reflections, not relays of a source nor ambient rays.
  bool pure = true;
  if (!relaying && !(path.ancestry & kAmbientBits) && pattern.perturbation.squaredNorm() > kTiny * kTiny) {
    Vec3 pnorm;
    const double pdot = perturbedNormal(hit.normal_world, rod, pattern.perturbation, ray.dir_world, pnorm);
    dir = (ray.dir_world + 2.0 * pdot * pnorm).normalized();
    pure = false;
  }
  const Result r = traceRay(rayFrom(hit.point_world, dir), child, stream, nullptr);
  Accum acc{{}, split};
  const rad::Color value = mul(r.color, coef);
  acc.add(ComponentId::mirror, value);
  const bool seen = rad::brightness(value) > 0;
  return {acc.total, std::min(kHuge, hit.t + (hit.flat && pure && seen ? r.distance : 0.0))};
}

}  // namespace engine
