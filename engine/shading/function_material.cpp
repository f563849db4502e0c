// Function materials (Radiance's m_brdf.c): plasfunc, metfunc, transfunc and
// their data kinds (m_brdf2(): diffuse light, and a specular part towards
// light sources only) and BRTDfunc (m_brdf(): specular reflection and
// transmission rays whose colours are expressions, diffuse light, and a
// directional part towards light sources). Their expressions and functions are evaluated in the
// scene's one program, with the variables setbrdfunc() adds
// (Patterns::MaterialScope).
//
// capict: the ambient parts are indirect_diffuse and the parts towards light
// sources direct, as plastic's; BRTDfunc, the material Radiance's glaze
// writes for coated glazing, splits its rays as glass does: what is seen
// through it is glass_transmission (in the direct pass), its reflection
// glass_reflection (breakable).
#include <algorithm>
#include <array>
#include <cmath>

#include "engine/shading/shade_internal.h"
#include "rad/data_file.h"

namespace engine {

using namespace shade_detail;

namespace {

// What dirbrdf() works with at a hit (Radiance's BRDFDAT).
struct BrdfHit {
  const FunctionMaterial* function = nullptr;  // or
  const BrtdfMaterial* brtdf = nullptr;
  mutable Patterns::MaterialScope scope;
  rad::Color mcolor;  // the material's colour times the patterns'
  rad::Color rdiff, tdiff;
  double rspec = 1, trans = .5, tspec = 1;  // BRTDfunc's stand-ins
  Vec3 pnorm;  // the perturbed normal, facing the ray
  FunctionTransform transform;  // the material's, after a mesh's (placedTransform())
};

// dirbrdf(): the coefficient of a light source in direction `l` (unit,
// world) of solid angle `omega`.
rad::Color sourceCoefficient(const BrdfHit& h, const Vec3& l, double omega) {
  rad::Color out;
  const double ldot = h.pnorm.dot(l);
  if (ldot <= kTiny && ldot >= -kTiny) return out;                     // too close to grazing
  if (ldot < 0 ? h.trans <= kTiny : h.trans >= 1.0 - kTiny) return out;  // wrong side
  out = scaled(ldot > 0 ? h.rdiff : h.tdiff, std::abs(ldot) * omega / kPi);
  if (ldot > 0 ? h.rspec <= kTiny : h.tspec <= kTiny) return out;  // diffuse only
  const Vec3 d = functionDirection(h.transform, l);
  const std::array<double, 4> given{d[0], d[1], d[2], omega};
  std::array<double, 3> f{};
  double b = 0;
  if (h.brtdf) {
    const BrtdfMaterial& m = *h.brtdf;
    for (std::size_t i = 0; i < 3; ++i) {
      if (m.zero[i]) continue;
      f[i] = m.same[i] >= 0 ? f[static_cast<std::size_t>(m.same[i])] : h.scope.call(m.directional[i], given);
      if (std::isnan(f[i])) return out;  // compute error
    }
    b = rad::brightness(rad::Color{static_cast<float>(f[0]), static_cast<float>(f[1]), static_cast<float>(f[2])});
  } else if (const rad::DataSet* data = h.function->data) {
    // The data value at the coordinates the functions give, then the brdf of it.
    std::array<double, rad::kMaxDataDimensions> at{};
    const auto n = static_cast<std::size_t>(data->dimensions());
    for (std::size_t i = 0; i < n; ++i) {
      at[i] = h.scope.call(h.function->coordinates[i], given);
      if (std::isnan(at[i])) return out;
    }
    const std::array<double, 5> with_value{rad::dataValue(*data, std::span<const double>(at.data(), n)), d[0], d[1],
                                           d[2], omega};
    f[0] = f[1] = f[2] = b = h.scope.call(h.function->brdf, with_value);
    if (std::isnan(b)) return out;
  } else {
    f[0] = f[1] = f[2] = b = h.scope.call(h.function->brdf, given);
    if (std::isnan(b)) return out;
  }
  if (b <= kTiny) return out;
  rad::Color c{static_cast<float>(f[0]), static_cast<float>(f[1]), static_cast<float>(f[2])};
  const FunctionMaterial::Kind kind = h.function ? h.function->kind : FunctionMaterial::Kind::plastic;
  if (ldot > 0) {
    if (kind == FunctionMaterial::Kind::metal) c = mul(c, h.mcolor);
    out += scaled(c, ldot * omega * h.rspec);
  } else {
    if (kind == FunctionMaterial::Kind::trans) c = mul(c, h.mcolor);
    out += scaled(c, -ldot * omega * h.tspec);
  }
  return out;
}

// As RayEngine::SourceCoefficient calls it, with a BrdfHit.
rad::Color brdfCoefficient(const void* h, const Vec3& l, double omega) {
  return sourceCoefficient(*static_cast<const BrdfHit*>(h), l, omega);
}

}  // namespace

// m_brdf2(): the surface is turned towards the ray (flipsurface()), so
// that its ray variables are those of the front.
RayEngine::Result RayEngine::shadeFunction(const FunctionMaterial& m, const Texturing& tx, const Ray& ray,
                                           const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                           const Split* split) const {
  if (path.ancestry & kShadowBits) return {rad::Color{}, hit.t};  // opaque to shadow rays, even transfunc
  double rod = hit.rod(ray);
  if (rod < 0 && !options_.back_faces_visible) return passThrough(ray, hit, path, sampler, split);
  if (capture(split, ray, hit, path)) return {};
  PatternState pattern = texture(tx, ray, hit, path);
  SurfaceHit facing = hit;
  if (rod < 0) facing.normal_world = -hit.normal_world, rod = -rod, pattern.perturbation = -pattern.perturbation;
  Sampler diffuse_storage = sampler, direct_storage = sampler;
  Sampler& diffuse_stream = componentStream(split, ComponentId::indirect_diffuse, sampler, diffuse_storage);
  Sampler& direct_stream = componentStream(split, ComponentId::direct, sampler, direct_storage);

  BrdfHit h;
  h.function = &m;
  h.transform = placedTransform(m.transform, hit);
  h.rspec = m.specularity;
  h.trans = m.transmissivity;
  h.tspec = m.trans_specular;
  const double pdot = perturbedNormal(facing.normal_world, rod, pattern.perturbation, ray.dir_world, h.pnorm);
  h.mcolor = mul(m.color, pattern.color);
  h.rdiff = scaled(h.mcolor, 1.0 - h.trans - h.rspec);
  h.tdiff = scaled(h.mcolor, h.trans - h.tspec);
  h.scope = patterns_.materialScope(patternHit(ray, facing, path), h.transform, m.args, {h.pnorm, pdot, h.mcolor});

  // The specular share goes with the ambient: no specular rays are traced.
  Accum acc{{}, split};
  const bool wanted = computes(split, ComponentId::indirect_diffuse);
  if (h.trans < 1.0 - kTiny) {
    const rad::Color coef = scaled(h.mcolor, 1.0 - h.trans);
    noteCoefficient(split, ComponentId::indirect_diffuse, coef);
    if (wanted)
      acc.add(ComponentId::indirect_diffuse, ambient(coef, hit, h.pnorm, h.pnorm, path, diffuse_stream,
                                                     noiseSink(split, ComponentId::indirect_diffuse, path)));
  }
  if (h.trans > kTiny) {
    const rad::Color coef = scaled(h.mcolor, h.trans);
    noteCoefficient(split, ComponentId::indirect_diffuse, coef);
    if (wanted)
      acc.add(ComponentId::indirect_diffuse, ambient(coef, hit, h.pnorm, -h.pnorm, path, diffuse_stream,
                                                     noiseSink(split, ComponentId::indirect_diffuse, path)));
  }
  directAt(hit, facing.normal_world, path, direct_stream, split, acc, {&h, &brdfCoefficient});
  return {acc.total, hit.t};
}

// m_brdf(): the surface keeps its orientation (the ray variables see its
// back as the back); the perturbed normal is turned towards the ray.
RayEngine::Result RayEngine::shadeBrtdf(const BrtdfMaterial& m, const Texturing& tx, const Ray& ray,
                                        const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                        const Split* split) const {
  const bool shadow = path.ancestry & kShadowBits;
  const double rod = hit.rod(ray);
  if (capture(split, ray, hit, path)) return {};
  Sampler transmission_storage = sampler, reflection_storage = sampler, diffuse_storage = sampler,
          direct_storage = sampler;
  Sampler& transmission_stream =
      componentStream(split, ComponentId::glass_transmission, sampler, transmission_storage);
  Sampler& reflection_stream = componentStream(split, ComponentId::glass_reflection, sampler, reflection_storage);
  Sampler& diffuse_stream = componentStream(split, ComponentId::indirect_diffuse, sampler, diffuse_storage);
  Sampler& direct_stream = componentStream(split, ComponentId::direct, sampler, direct_storage);

  BrdfHit h;
  h.brtdf = &m;
  h.transform = placedTransform(m.transform, hit);
  PatternState pattern = texture(tx, ray, hit, path);
  const bool textured = pattern.perturbation.squaredNorm() > kTiny * kTiny;
  double pdot = rod;
  h.pnorm = hit.normal_world;
  if (textured) pdot = perturbedNormal(hit.normal_world, rod, pattern.perturbation, ray.dir_world, h.pnorm);
  if (rod < 0) pdot = -pdot, h.pnorm = -h.pnorm, pattern.perturbation = -pattern.perturbation;
  h.mcolor = pattern.color;
  h.rdiff = mul(rod > 0 ? m.front_diffuse : m.back_diffuse, h.mcolor);
  h.tdiff = mul(m.transmitted_diffuse, h.mcolor);
  const bool reflects = maxChannel(h.rdiff) > kTiny, transmits = maxChannel(h.tdiff) > kTiny;
  h.scope = patterns_.materialScope(patternHit(ray, hit, path), h.transform, m.args, {h.pnorm, pdot, h.mcolor});
  // A colour from three expressions; false on a compute error.
  const auto color_of = [&](const std::array<cal::ExpressionId, 3>& e, rad::Color& c) {
    for (int i = 0; i < 3; ++i) {
      const double v = h.scope.value(e[static_cast<std::size_t>(i)]);
      if (std::isnan(v)) return false;
      c[i] = static_cast<float>(v);
    }
    return true;
  };

  Accum acc{{}, split};
  double transmitted_distance = hit.t, reflected_distance = kHuge;
  rad::Color reflected;
  rad::Color coef;
  if (color_of(m.transmission, coef)) {
    // A texture bends the ray, except shadow and ambient rays.
    const bool bends = textured && !(path.ancestry & (kShadowBits | kAmbientBits));
    Vec3 dir = ray.dir_world;
    if (bends) {
      const Vec3 d = ray.dir_world - pattern.perturbation;
      if (d.squaredNorm() > 0) dir = d.normalized();
    }
    const auto r = specularChild(ComponentId::glass_transmission, RayKind::trans, coef, continuation(ray, hit, dir),
                                 hit, path, transmission_stream, split, acc);
    if (r && !bends && 1.0 > rad::brightness(h.tdiff) + rad::brightness(h.rdiff))
      transmitted_distance = hit.t + r->traced.distance;
  }
  if (shadow) return {acc.total, std::min(kHuge, transmitted_distance)};

  if (color_of(m.reflection, coef)) {
    const Vec3 dir = (ray.dir_world + 2.0 * pdot * h.pnorm).normalized();
    if (const auto r = specularChild(ComponentId::glass_reflection, RayKind::reflected, coef,
                                     rayFrom(hit.point_world, dir), hit, path, reflection_stream, split, acc)) {
      reflected = r->added;
      reflected_distance = hit.t;
      if (hit.flat && (!textured || (path.ancestry & kAmbientBits))) reflected_distance += r->traced.distance;
    }
  }
  const bool wanted = computes(split, ComponentId::indirect_diffuse);
  if (reflects) {
    noteCoefficient(split, ComponentId::indirect_diffuse, h.rdiff);
    if (wanted)
      acc.add(ComponentId::indirect_diffuse, ambient(h.rdiff, hit, h.pnorm, h.pnorm, path, diffuse_stream,
                                                     noiseSink(split, ComponentId::indirect_diffuse, path)));
  }
  if (transmits) {
    noteCoefficient(split, ComponentId::indirect_diffuse, h.tdiff);
    if (wanted)
      acc.add(ComponentId::indirect_diffuse, ambient(h.tdiff, hit, h.pnorm, -h.pnorm, path, diffuse_stream,
                                                     noiseSink(split, ComponentId::indirect_diffuse, path)));
  }
  if (reflects || transmits || m.directional_given)
    directAt(hit, rod < 0 ? -hit.normal_world : hit.normal_world, path, direct_stream, split, acc,
             {&h, &brdfCoefficient});
  // raydistance(): the reflection's when it is most of what is seen.
  const bool mirror_like = rad::brightness(reflected) > 0.5 * rad::brightness(acc.total);
  return {acc.total, std::min(kHuge, mirror_like ? reflected_distance : transmitted_distance)};
}

}  // namespace engine
