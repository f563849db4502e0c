// dielectric and interface (Radiance's m_dielectric): a boundary between two
// media. The ray is split by Fresnel's equations (unpolarised light, the
// mean of the s and p reflectances) into a reflected and a refracted ray;
// beyond the critical angle all of it is reflected. Absorption is the
// media's: each ray is attenuated over the distance it travels by the
// extinction of the medium it travels in (RayEngine::participate), and this
// shader says which medium that is: a ray arriving at the back of the
// surface travelled inside, so the inside medium attenuates it (and its
// reflection, which stays inside); the refracted ray travels in the medium
// on the other side. Shadow rays are refracted as any other ray (so that
// light reaches a point through a flat pane, and a curved lens's bent rays
// mostly miss the source they were aimed at, as in rpict) but not
// reflected.
#include <cmath>

#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

namespace {

// A medium's extinction coefficient per unit distance from its transmission
// per unit distance (Radiance's mylog: clear at 1 and above, opaque below
// 1e-40), times the texture's colour.
rad::Color extinctionOf(const rad::Color& transmission, const rad::Color& pattern) {
  rad::Color out;
  for (int i = 0; i < 3; ++i) {
    const double x = double{transmission[i]} * pattern[i];
    out[i] = static_cast<float>(x < 1e-40 ? 100.0 : x >= 1.0 ? 0.0 : -std::log(x));
  }
  return out;
}

}  // namespace

RayEngine::Result RayEngine::shadeDielectric(const DielectricMaterial& m, const Texturing& tx, const Ray& ray,
                                             const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                             const Split* split) const {
  const bool shadow = path.ancestry & kShadowBits;
  if (capture(split, ray, hit, path)) return {};
  Sampler transmission_storage = sampler, reflection_storage = sampler;
  Sampler& transmission_stream =
      componentStream(split, ComponentId::glass_transmission, sampler, transmission_storage);
  Sampler& reflection_stream = componentStream(split, ComponentId::glass_reflection, sampler, reflection_storage);
  const PatternState pattern = texture(tx, ray, hit, path);
  const double rod = hit.rod(ray);
  // `side` is +1 when the ray arrived in front of the surface, -1 behind it
  // (0 without a texture: the checks against accidental reflection and
  // penetration below apply to perturbed normals only).
  int side = pattern.perturbation.squaredNorm() > kTiny * kTiny ? 1 : 0;
  Vec3 normal = hit.normal_world;
  double cos1 = rod;
  if (side != 0) cos1 = perturbedNormal(hit.normal_world, rod, pattern.perturbation, ray.dir_world, normal);
  const bool flat = hit.flat && (side == 0 || (path.ancestry & kAmbientBits));

  // The media: the one this ray travelled in (`incoming`) and the one the
  // refracted ray goes into. A dielectric's outside is whatever medium the
  // ray came with; leaving it, the refracted ray is in the scene's global
  // medium (-me -ma -mg). A dielectric's own media absorb and do not
  // scatter (albedo 0), and keep the ray's scattering sources, as in
  // Radiance.
  const auto clear = [&](const rad::Color& transmission) {
    Medium c = path.medium;
    c.extinction = extinctionOf(transmission, pattern.color);
    c.albedo = {0.f, 0.f, 0.f};
    c.eccentricity = 0;
    return c;
  };
  Path incoming = path;
  bool incoming_set = false;  // the ray came through one of this surface's media
  Medium refracted_medium = globalMedium();
  refracted_medium.sources = path.medium.sources;
  double ratio = m.index;  // the incident side's index over the far side's
  if (cos1 < 0) {
    side = -side;
    cos1 = -cos1;
    normal = -normal;
    incoming.medium = clear(m.inside);
    incoming_set = true;
    if (m.interface) refracted_medium = clear(m.outside);
  } else {
    ratio = 1.0 / ratio;
    refracted_medium = clear(m.inside);
    if (m.interface) {
      incoming.medium = clear(m.outside);
      incoming_set = true;
    }
  }

  Accum acc{{}, split};
  double transmitted_distance = kHuge, reflected_distance = kHuge;
  double reflectance = 1.0;  // total internal reflection unless light gets through
  const double d2 = 1.0 - ratio * ratio * (1.0 - cos1 * cos1);
  if (d2 >= kTiny) {
    const double cos2 = std::sqrt(d2);
    const double s = (cos1 - ratio * cos2) / (cos1 + ratio * cos2);
    const double p = (1.0 / cos1 - ratio / cos2) / (1.0 / cos1 + ratio / cos2);
    reflectance = 0.5 * (s * s + p * p);
    // Radiance is radiance over solid angle: refraction squeezes or spreads
    // the beam's solid angle by the square of the ratio.
    const double transmittance = (1.0 - reflectance) * ratio * ratio;
    const double along = ratio * cos1 - cos2;
    Vec3 dir = ratio * ray.dir_world + along * normal;
    if (side != 0 && dir.dot(hit.normal_world) * side >= -kTiny) {
      // The perturbed normal would send the ray back out: refract about the
      // surface's own normal instead (not exact).
      dir = ratio * ray.dir_world + along * side * hit.normal_world;
    }
    dir.normalize();
    if (const auto r = specularChild(ComponentId::glass_transmission, RayKind::refracted, grey(transmittance),
                                     continuation(ray, hit, dir), hit, incoming, transmission_stream, split, acc,
                                     &refracted_medium)) {
      if (flat || std::abs(ratio - 1.0) <= kTiny) transmitted_distance = hit.t + r->traced.distance;
    }
  }
  Result out;
  if (!shadow) {
    Vec3 dir = ray.dir_world + 2.0 * cos1 * normal;
    // A perturbed normal that would send the reflection through the surface:
    // reflect about the surface's own normal.
    if (side != 0 && dir.dot(hit.normal_world) * side <= kTiny) dir = ray.dir_world + 2.0 * rod * hit.normal_world;
    dir.normalize();
    rad::Color reflected;
    if (const auto r = specularChild(ComponentId::glass_reflection, RayKind::reflected, grey(reflectance),
                                     rayFrom(hit.point_world, dir), hit, incoming, reflection_stream, split, acc)) {
      reflected = r->added;
      reflected_distance = hit.t + (flat ? r->traced.distance : 0.0);
    }
    if (rad::brightness(reflected) > 0.5 * rad::brightness(acc.total)) transmitted_distance = reflected_distance;
  }
  out.color = acc.total;
  out.distance = std::min(kHuge, transmitted_distance);
  if (incoming_set) {
    out.extinction = incoming.medium.extinction;
    out.sets_extinction = true;
  }
  return out;
}

}  // namespace engine
