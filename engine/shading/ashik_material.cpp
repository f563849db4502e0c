// ashik2 (Radiance's ashikhmin.c): the Ashikhmin-Shirley anisotropic
// model, a diffuse colour and a specular colour (raised towards white at
// grazing angles by Schlick's Fresnel estimate) with a lobe of exponents
// along u and v, oriented at each hit by the material's function-file
// vector. Opaque to shadow rays.
//
// capict: as plastic, its ambient (diffuse) part is indirect_diffuse, its
// specular rays (always rough) indirect_glossy and the light sources direct.
#include <algorithm>
#include <cmath>

#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

namespace {

constexpr int kMaxSpecularAttempts = 10;  // per wanted sample (MAXITER)

// Schlick's (1 - cos)^5.
double schlick(double cosine) {
  const double p = 1.0 - cosine;
  return p * p * p * p * p;
}

}  // namespace

// What m_ashikhmin() works out once per hit (Radiance's ASHIKDAT).
struct RayEngine::AshikHit {
  const Ray& ray;
  const SurfaceHit& hit;
  Vec3 surface_normal;  // the geometric normal, facing the ray (ron)
  Vec3 pnorm;           // the perturbed normal, facing the ray
  double pdot = 0;      // -ray . pnorm, kept >= .001
  rad::Color mcolor{};  // the diffuse colour times the patterns'
  rad::Color scolor{};  // the specular colour, after the Fresnel estimate
  AnisoFrame frame{};
  double u_power = 0, v_power = 0;
  bool reflects = false;     // SPA_REFL
  bool below = false;        // SPA_RBLT: below -st, with the ambient
};

// dirashik(): the coefficient of a source in direction `l` (unit, world) of
// solid angle `omega`.
rad::Color RayEngine::ashikSourceCoefficient(const AshikHit& n, const Vec3& l, double omega) {
  rad::Color out;
  const double ldot = n.pnorm.dot(l);
  if (ldot <= kTiny) return out;  // wrong side
  out = scaled(n.mcolor, ldot * omega / kPi * (1.0 - schlick(ldot)));
  if (!n.reflects) return out;
  const Vec3 h = (l - n.ray.dir_world).normalized();
  const double hu = n.frame.u.dot(h), hv = n.frame.v.dot(h), hn = n.pnorm.dot(h);
  // At h == normal the exponent is 0/0: C's pow(1, NaN) is 1, as Radiance has it.
  double f = std::pow(hn, (hu * hu * n.u_power + hv * hv * n.v_power) / (1.0 - hn * hn));
  f *= std::sqrt((n.u_power + 1.0) * (n.v_power + 1.0));
  f /= 8.0 * kPi * l.dot(h) * std::max(ldot, n.pdot);
  if (f > kTiny) out += scaled(n.scolor, f * ldot * omega);
  return out;
}

RayEngine::Result RayEngine::shadeAshik(const AshikMaterial& m, const Texturing& tx, const Ray& ray,
                                        const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                        const Split* split) const {
  if (path.ancestry & kShadowBits) return {rad::Color{}, hit.t};  // opaque to shadow rays
  double rod = hit.rod(ray);
  if (rod < 0 && !options_.back_faces_visible) return passThrough(ray, hit, path, sampler, split);
  if (capture(split, ray, hit, path)) return {};
  PatternState pattern = texture(tx, ray, hit, path);
  SurfaceHit facing = hit;
  if (rod < 0) facing.normal_world = -hit.normal_world, rod = -rod, pattern.perturbation = -pattern.perturbation;
  Sampler gloss_storage = sampler, diffuse_storage = sampler, direct_storage = sampler;
  Sampler& gloss_stream = componentStream(split, ComponentId::indirect_glossy, sampler, gloss_storage);
  Sampler& diffuse_stream = componentStream(split, ComponentId::indirect_diffuse, sampler, diffuse_storage);
  Sampler& direct_stream = componentStream(split, ComponentId::direct, sampler, direct_storage);

  AshikHit n{ray, hit, facing.normal_world, facing.normal_world};
  n.u_power = m.u_power;
  n.v_power = m.v_power;
  double pdot = rod;
  if (pattern.perturbation.squaredNorm() > kTiny * kTiny)
    pdot = perturbedNormal(facing.normal_world, rod, pattern.perturbation, ray.dir_world, n.pnorm);
  n.pdot = std::max(pdot, 0.001);
  n.mcolor = mul(m.diffuse, pattern.color);
  n.scolor = m.specular;
  if (maxChannel(n.scolor) > kTiny) {
    n.reflects = true;
    n.below = options_.specular_threshold >= rad::brightness(n.scolor) - kTiny;
    const double fresnel = schlick(n.pdot);
    for (int i = 0; i < 3; ++i) n.scolor[i] = static_cast<float>(n.scolor[i] + (1.0 - n.scolor[i]) * fresnel);
  }

  // getacoords_as(): the orientation, and a harmonic mean of the exponents
  // when it is along the normal.
  Patterns::MaterialScope scope = patterns_.materialScope(
      patternHit(ray, facing, path), placedTransform(m.orientation.transform, hit), m.orientation.args,
      {n.pnorm, pdot, n.mcolor});
  n.frame = anisoFrame(orientationAt(m.orientation, scope), n.pnorm);
  if (n.frame.degenerate) n.u_power = n.v_power = 2.0 / (1.0 / (n.u_power + 1e-5) + 1.0 / (n.v_power + 1e-5));

  Accum acc{{}, split};
  if (n.reflects && !n.below) ashikGlossy(n, path, gloss_stream, split, acc);
  if (maxChannel(n.mcolor) > kTiny) {
    rad::Color coef = n.mcolor;
    if (n.below) coef += n.scolor;  // unsampled gloss goes with the ambient
    noteCoefficient(split, ComponentId::indirect_diffuse, coef);
    if (computes(split, ComponentId::indirect_diffuse))
      acc.add(ComponentId::indirect_diffuse, ambient(coef, hit, n.pnorm, n.pnorm, path, diffuse_stream,
                                                     noiseSink(split, ComponentId::indirect_diffuse, path)));
  }
  const SourceCoefficient coefficient{&n, [](const void* c, const Vec3& l, double omega) {
                                        return ashikSourceCoefficient(*static_cast<const AshikHit*>(c), l, omega);
                                      }};
  directAt(hit, facing.normal_world, path, direct_stream, split, acc, coefficient);
  return {acc.total, hit.t};
}

// ashiksamp(): half vectors drawn from the lobe of the two exponents; the
// rays they reflect are the glossy component's.
void RayEngine::ashikGlossy(const AshikHit& n, const Path& path, Sampler& sampler, const Split* split,
                            Accum& acc) const {
  noteCoefficient(split, ComponentId::indirect_glossy, n.scolor);
  if (!computes(split, ComponentId::indirect_glossy)) return;
  rad::Color coef = n.scolor;
  Path child;
  if (!spawn(path, n.hit.t, RayKind::rspecular, &coef, child, sampler)) return;
  routeNoise(split, ComponentId::indirect_glossy, child);
  int wanted = 1;
  const double ss = options_.specular_sampling;
  if (ss > 1.5) {
    wanted = static_cast<int>(ss * path.weight + 0.5);
    if (child.weight <= options_.min_weight * wanted) wanted = static_cast<int>(child.weight / options_.min_weight);
    if (wanted > 1)
      coef = scaled(coef, 1.0 / wanted), child.weight /= wanted;
    else
      wanted = 1;
  }
  const double su = std::sqrt(n.u_power + 1.0), sv = std::sqrt(n.v_power + 1.0);
  int taken = 0;
  for (int trials = 0; taken < wanted && trials < kMaxSpecularAttempts * wanted; ++trials) {
    const double phi = 2.0 * kPi * sampler.next1D();
    const double r1 = sampler.next1D();
    double cp = sv * std::cos(phi), sp = su * std::sin(phi);
    const double length = 1.0 / std::sqrt(cp * cp + sp * sp);
    cp *= length, sp *= length;
    const double cos_theta = std::pow(r1, 1.0 / (n.u_power * cp * cp + n.v_power * sp * sp + 1.0));
    if (cos_theta <= kTiny) continue;
    const double sin_theta = std::sqrt(1.0 - cos_theta * cos_theta);
    const Vec3 h = cp * sin_theta * n.frame.u + sp * sin_theta * n.frame.v + cos_theta * n.pnorm;
    Vec3 dir = n.ray.dir_world - 2.0 * h.dot(n.ray.dir_world) * h;
    if (dir.dot(n.surface_normal) <= kTiny) continue;  // below the surface
    dir.normalize();
    const Result r = traceRay(rayFrom(n.hit.point_world, dir), child, sampler, nullptr);
    acc.add(ComponentId::indirect_glossy, mul(r.color, coef));
    ++taken;
  }
}

}  // namespace engine
