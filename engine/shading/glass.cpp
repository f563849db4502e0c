// Glass (Radiance's m_glass): a thin pane's transmission and reflection,
// each with the multiple reflections between its faces.
#include <algorithm>
#include <cmath>

#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

RayEngine::Result RayEngine::shadeGlass(const GlassMaterial& m, const Texturing& tx, const Ray& ray,
                                        const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                        const Split* split) const {
  const bool shadow = path.ancestry & kShadowBits;
  double rod = hit.rod(ray);
  if (!options_.back_faces_visible && rod <= 0) return passThrough(ray, hit, path, sampler, split);
  if (m.opaque && shadow) return {rad::Color{}, hit.t};
  if (capture(split, ray, hit, path)) return {};
  Sampler transmission_storage = sampler, reflection_storage = sampler;
  Sampler& transmission_stream =
      componentStream(split, ComponentId::glass_transmission, sampler, transmission_storage);
  Sampler& reflection_stream = componentStream(split, ComponentId::glass_reflection, sampler, reflection_storage);
  PatternState pattern = texture(tx, ray, hit, path);
  Vec3 normal = hit.normal_world;
  if (rod < 0) normal = -normal, rod = -rod, pattern.perturbation = -pattern.perturbation;
  const bool textured = pattern.perturbation.squaredNorm() > kTiny * kTiny;
  double perturbed_dot = rod;
  if (textured) perturbed_dot = perturbedNormal(normal, rod, pattern.perturbation, ray.dir_world, normal);
  const double pdot = std::max(perturbed_dot, 1e-9);
  const double n = m.refractive_index;
  const double cos2 = std::sqrt((1.0 - 1.0 / (n * n)) + pdot * pdot / (n * n));  // cosine inside the pane
  std::array<double, 3> t;
  for (int i = 0; i < 3; ++i)
    t[static_cast<std::size_t>(i)] = m.opaque ? m.transmissivity[i] : std::pow(double{m.transmissivity[i]}, 1.0 / cos2);
  double rs = (pdot - n * cos2) / (pdot + n * cos2);
  rs *= rs;
  double rp = (1.0 / pdot - n / cos2) / (1.0 / pdot + n / cos2);
  rp *= rp;
  Accum acc{{}, split};
  double transmitted_distance = hit.t, reflected_distance = hit.t;
  if (!m.opaque) {
    rad::Color coef;
    for (int i = 0; i < 3; ++i) {
      const double d = t[static_cast<std::size_t>(i)];
      coef[i] = static_cast<float>(0.5 * (1 - rs) * (1 - rs) * d / (1 - rs * rs * d * d) +
                                   0.5 * (1 - rp) * (1 - rp) * d / (1 - rp * rp * d * d));
    }
    coef = mul(coef, pattern.color);
    // A texture bends the transmitted ray (not shadow and ambient rays).
    const bool bends = textured && !(path.ancestry & (kShadowBits | kAmbientBits));
    Vec3 dir = ray.dir_world;
    if (bends) {
      const Vec3 d = ray.dir_world + 2.0 * (1.0 - n) * pattern.perturbation;
      if (d.squaredNorm() > 0) dir = d.normalized();
    }
    const auto r = specularChild(ComponentId::glass_transmission, RayKind::trans, coef, continuation(ray, hit, dir),
                                 hit, path, transmission_stream, split, acc);
    if (r && !bends) transmitted_distance = hit.t + r->traced.distance;
  }
  if (shadow) return {acc.total, transmitted_distance};
  rad::Color coef;
  for (int i = 0; i < 3; ++i) {
    const double d = t[static_cast<std::size_t>(i)] * t[static_cast<std::size_t>(i)];
    coef[i] = static_cast<float>(0.5 * rs * (1 + (1 - 2 * rs) * d) / (1 - rs * rs * d) +
                                 0.5 * rp * (1 + (1 - 2 * rp) * d) / (1 - rp * rp * d));
  }
  rad::Color reflected;
  const Vec3 dir = (ray.dir_world + 2.0 * pdot * normal).normalized();
  if (const auto r = specularChild(ComponentId::glass_reflection, RayKind::reflected, coef,
                                   rayFrom(hit.point_world, dir), hit, path, reflection_stream, split, acc)) {
    reflected = r->added;
    if (hit.flat && (!textured || (path.ancestry & kAmbientBits))) reflected_distance = hit.t + r->traced.distance;
  }
  const bool mirror_like = rad::brightness(reflected) > 0.5 * rad::brightness(acc.total);
  return {acc.total, std::min(kHuge, mirror_like ? reflected_distance : transmitted_distance)};
}

}  // namespace engine
