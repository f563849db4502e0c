// The normal materials, plastic, metal and trans (Radiance's m_normal):
// pure specular rays, rough specular (glossy) rays, the diffuse (ambient)
// term and the direct light, each at a first hit from its component's own
// random stream.
#include <algorithm>
#include <cmath>

#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

namespace {

// Below this specularity Radiance skips the Fresnel estimate (FRESTHRESH).
constexpr double kFresnelThreshold = 0.017999;
constexpr int kMaxSpecularAttempts = 10;  // per wanted sample (MAXITER)

// Schlick-like estimate Radiance uses for pure specular plastic and metal.
double fresnelEstimate(double cosine) { return std::exp(-5.85 * cosine) - 0.00287989916; }

}  // namespace

// What m_normal works out once per hit (Radiance's NORMDAT): the split of the
// material's reflectance into specular, transmitted and diffuse parts.
struct RayEngine::NormalHit {
  const NormalMaterial& m;
  rad::Color color;            // the material's colour times the patterns'
  bool textured = false;       // a texture perturbs the normal
  const Ray& ray;
  const SurfaceHit& hit;
  Vec3 normal;                 // the (perturbed) surface normal, facing the arriving ray
  Vec3 v;                      // the arriving direction
  double rod = 0;              // cosine between -v and normal (> 0)
  double pdot = 0;             // rod, kept non-zero for the transmission highlight
  bool pure = false;           // no roughness: specular rays are single mirror rays
  bool flat = false;
  double rspec = 0, fresnel = 0, trans = 0, tspec = 0, tdiff = 0, rdiff = 0;
  bool has_tspec = false, tspec_below = false;  // below -st: counted with the diffuse part
  bool has_rspec = false, rspec_below = false;
  rad::Color specular_color{};
  Vec3 transmitted_dir = Vec3::Zero();  // deviated by a texture, except for shadow and ambient rays
};

RayEngine::NormalHit RayEngine::describeNormal(const NormalMaterial& m, const PatternState& pattern,
                                               const Ray& ray, const SurfaceHit& hit, const Vec3& normal,
                                               double rod, const Path& path) const {
  NormalHit n{m, mul(m.color, pattern.color), false, ray, hit, normal, ray.dir_world};
  n.rod = rod;
  n.pure = m.roughness2 <= kTiny;
  n.textured = pattern.perturbation.squaredNorm() > kTiny * kTiny;
  double pdot = rod;
  if (n.textured) pdot = perturbedNormal(normal, rod, pattern.perturbation, ray.dir_world, n.normal);
  n.flat = hit.flat && !n.textured;
  n.pdot = std::max(pdot, 0.001);
  n.rspec = m.specularity;
  if (n.pure && n.rspec >= kFresnelThreshold) {
    n.fresnel = fresnelEstimate(n.pdot);
    n.rspec += n.fresnel * (1.0 - n.rspec);
  }
  if (m.has_transmission) {
    n.trans = m.transmissivity * (1.0 - n.rspec);
    n.tspec = n.trans * m.trans_specular;
    n.tdiff = n.trans - n.tspec;
    if (n.tspec > kTiny) {
      n.has_tspec = true;
      n.tspec_below = !n.pure && options_.specular_threshold >= n.tspec - kTiny;
    }
  }
  n.transmitted_dir = n.v;
  if (n.has_tspec && n.textured && !(path.ancestry & (kShadowBits | kAmbientBits))) {
    const Vec3 d = n.v - pattern.perturbation;
    if (d.dot(normal) < -kTiny) n.transmitted_dir = d.normalized();
  }
  n.rdiff = 1.0 - n.trans - n.rspec;
  if (n.rspec > kTiny) {
    n.has_rspec = true;
    if (!m.metal) {
      n.specular_color = grey(n.rspec);
    } else if (n.fresnel > kTiny) {
      const double d = m.specularity * (1.0 - n.fresnel);
      for (int i = 0; i < 3; ++i) n.specular_color[i] = static_cast<float>(n.fresnel + n.color[i] * d);
    } else {
      n.specular_color = scaled(n.color, n.rspec);
    }
    n.rspec_below = !n.pure && options_.specular_threshold >= n.rspec - kTiny;
  }
  return n;
}

RayEngine::Result RayEngine::shadeNormal(const NormalMaterial& m, const Texturing& tx, const Ray& ray,
                                         const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                         const Split* split) const {
  const bool shadow = path.ancestry & kShadowBits;
  if (shadow && !m.has_transmission) return {rad::Color{}, hit.t};  // opaque to shadow rays
  double rod = hit.rod(ray);
  Vec3 normal = hit.normal_world;
  if (rod < 0 && !options_.back_faces_visible) return passThrough(ray, hit, path, sampler, split);
  if (capture(split, ray, hit, path)) return {};
  // Patterns see the surface as it is; a back side is then turned to face
  // the ray, perturbation and all (flipsurface()).
  PatternState pattern = texture(tx, ray, hit, path);
  if (rod < 0) normal = -normal, rod = -rod, pattern.perturbation = -pattern.perturbation;
  // Each component's random stream at a first hit (the ray's own below it).
  Sampler spec_storage = sampler, gloss_storage = sampler, diffuse_storage = sampler, direct_storage = sampler;
  Sampler& spec_stream = componentStream(split, ComponentId::indirect_specular, sampler, spec_storage);
  Sampler& gloss_stream = componentStream(split, ComponentId::indirect_glossy, sampler, gloss_storage);
  Sampler& diffuse_stream = componentStream(split, ComponentId::indirect_diffuse, sampler, diffuse_storage);
  Sampler& direct_stream = componentStream(split, ComponentId::direct, sampler, direct_storage);
  const NormalHit n = describeNormal(m, pattern, ray, hit, normal, rod, path);
  Accum acc{{}, split};
  Result result;
  result.distance = hit.t;

  // Shadow rays see only the pure specular transmission.
  if (n.has_tspec && n.pure) normalSpecularTransmission(n, path, spec_stream, split, acc, result.distance);
  if (!shadow) {
    if (n.has_rspec && n.pure) normalSpecularReflection(n, path, spec_stream, split, acc);
    if (!n.pure || n.rdiff > kTiny || n.tdiff > kTiny) {
      normalGlossy(n, path, gloss_stream, split, acc);
      normalDiffuse(n, path, diffuse_stream, split, acc);
      normalDirect(n, path, direct_stream, split, acc);
    }
  }
  result.color = acc.total;
  return result;
}

// Pure specular transmission: one straight-through ray (shadow rays too).
void RayEngine::normalSpecularTransmission(const NormalHit& n, const Path& path, Sampler& sampler,
                                           const Split* split, Accum& acc, double& distance) const {
  const auto r = specularChild(ComponentId::indirect_specular, RayKind::trans, scaled(n.color, n.tspec),
                               continuation(n.ray, n.hit, n.transmitted_dir), n.hit, path, sampler, split, acc);
  if (r && n.tspec >= 1.0 - kTiny) distance = n.hit.t + r->traced.distance;
}

// Pure specular reflection: one mirror ray.
void RayEngine::normalSpecularReflection(const NormalHit& n, const Path& path, Sampler& sampler,
                                         const Split* split, Accum& acc) const {
  const Vec3 dir = (n.v + 2.0 * n.pdot * n.normal).normalized();
  specularChild(ComponentId::indirect_specular, RayKind::reflected, n.specular_color, rayFrom(n.hit.point_world, dir),
                n.hit, path, sampler, split, acc);
}

// Rough specular: importance-sampled rays (gaussamp, scene-format.md §4.1.1),
// reflected and transmitted; every draw is the glossy component's.
void RayEngine::normalGlossy(const NormalHit& n, const Path& path, Sampler& sampler, const Split* split,
                             Accum& acc) const {
  if (n.pure) return;
  const bool reflects = n.has_rspec && !n.rspec_below, transmits = n.has_tspec && !n.tspec_below;
  const rad::Color& color = n.color;
  if (reflects) noteCoefficient(split, ComponentId::indirect_glossy, n.specular_color);
  if (transmits) noteCoefficient(split, ComponentId::indirect_glossy, scaled(color, n.tspec));
  if (!(reflects || transmits) || !computes(split, ComponentId::indirect_glossy)) return;
  Vec3 u, w;
  orthonormalBasis(n.normal, u, w);
  const double ss = options_.specular_sampling;
  const auto wanted_samples = [&](const Path& child) {
    int wanted = 1;
    if (ss > 1.5) {
      wanted = static_cast<int>(ss * path.weight + 0.5);
      if (child.weight <= options_.min_weight * wanted) wanted = static_cast<int>(child.weight / options_.min_weight);
      if (wanted < 1) wanted = 1;
    }
    return wanted;
  };
  const auto offset = [&](double& cos_phi, double& sin_phi) {
    const double phi = 2.0 * kPi * sampler.next1D();
    double r1 = sampler.next1D();
    cos_phi = std::cos(phi), sin_phi = std::sin(phi);
    if (ss >= 0 && ss < 1) r1 = 1.0 - ss * r1;
    return r1 <= kTiny ? 1.0 : std::sqrt(n.m.roughness2 * -std::log(r1));
  };
  rad::Color coef = n.specular_color;
  Path child;
  if (reflects && spawn(path, n.hit.t, RayKind::rspecular, &coef, child, sampler)) {
    routeNoise(split, ComponentId::indirect_glossy, child);
    const int wanted = wanted_samples(child);
    if (wanted > 1) coef = scaled(coef, 1.0 / wanted), child.weight /= wanted;
    rad::Color sum;
    int taken = 0, trials = 0;
    for (; taken < wanted && trials < kMaxSpecularAttempts * wanted; ++trials) {
      double c, s;
      const double d = offset(c, s);
      const Vec3 h = n.normal + d * (c * u + s * w);
      Vec3 dir = n.v - (2.0 * h.dot(n.v) / (1.0 + d * d)) * h;
      const double cos_out = dir.dot(n.normal);
      if (cos_out <= kTiny) continue;  // below the surface
      dir.normalize();
      const Result r = traceRay(rayFrom(n.hit.point_world, dir), child, sampler, nullptr);
      if (wanted > 1)
        sum += scaled(r.color, 2.0 / (1.0 + n.rod / cos_out));  // W-G-M-D sample weighting
      else
        acc.add(ComponentId::indirect_glossy, mul(r.color, coef));
      ++taken;
    }
    if (wanted > 1 && trials > 0)
      acc.add(ComponentId::indirect_glossy, scaled(mul(sum, coef), static_cast<double>(wanted) / trials));
  }
  coef = scaled(color, n.tspec);
  if (transmits && spawn(path, n.hit.t, RayKind::tspecular, &coef, child, sampler)) {
    routeNoise(split, ComponentId::indirect_glossy, child);
    const int wanted = wanted_samples(child);
    if (wanted > 1) coef = scaled(coef, 1.0 / wanted), child.weight /= wanted;
    int taken = 0;
    for (int trials = 0; taken < wanted && trials < kMaxSpecularAttempts * wanted; ++trials) {
      double c, s;
      const double d = offset(c, s);
      Vec3 dir = n.transmitted_dir + d * (c * u + s * w);
      if (dir.dot(n.normal) >= -kTiny) continue;  // not through
      dir.normalize();
      const Result r = traceRay(continuation(n.ray, n.hit, dir), child, sampler, nullptr);
      acc.add(ComponentId::indirect_glossy, mul(r.color, coef));
      ++taken;
    }
  }
}

// Indirect diffuse, reflected and transmitted (the -av constant at -ab 0).
void RayEngine::normalDiffuse(const NormalHit& n, const Path& path, Sampler& sampler, const Split* split,
                              Accum& acc) const {
  const bool wanted = computes(split, ComponentId::indirect_diffuse);
  const rad::Color& color = n.color;
  if (n.rdiff > kTiny) {
    rad::Color coef = scaled(color, n.rdiff);
    if (n.rspec_below) coef += n.specular_color;  // unsampled gloss goes with the ambient
    noteCoefficient(split, ComponentId::indirect_diffuse, coef);
    if (wanted)
      acc.add(ComponentId::indirect_diffuse, ambient(coef, n.hit, n.normal, n.normal, path, sampler,
                                                     noiseSink(split, ComponentId::indirect_diffuse, path)));
  }
  if (n.tdiff > kTiny) {
    const rad::Color coef = scaled(color, n.tspec_below ? n.trans : n.tdiff);
    noteCoefficient(split, ComponentId::indirect_diffuse, coef);
    if (wanted)
      acc.add(ComponentId::indirect_diffuse, ambient(coef, n.hit, n.normal, -n.normal, path, sampler,
                                                     noiseSink(split, ComponentId::indirect_diffuse, path)));
  }
}

// dirnorm(): the material's coefficient for a source sample in direction `l`
// of solid angle `omega`: diffuse reflection and transmission, and the rough
// specular highlights.
rad::Color RayEngine::normalSourceCoefficient(const NormalHit& n, const Vec3& l, double omega) const {
  rad::Color out;
  const rad::Color& color = n.color;
  const double ldot = n.normal.dot(l);
  if (ldot < 0 ? n.trans <= kTiny : n.trans >= 1.0 - kTiny) return out;  // wrong side
  double lrdiff = n.rdiff, ltdiff = n.tdiff;
  if (n.pure && n.rspec >= kFresnelThreshold && (lrdiff > kTiny || ltdiff > kTiny)) {
    const double f = 1.0 - fresnelEstimate(std::abs(ldot));
    lrdiff *= f, ltdiff *= f;
  }
  if (ldot > kTiny && lrdiff > kTiny) out += scaled(color, ldot * omega * lrdiff / kPi);
  if (ldot < -kTiny && ltdiff > kTiny) out += scaled(color, -ldot * omega * ltdiff / kPi);
  if (ldot > kTiny && n.has_rspec && !n.pure) {
    double a2 = n.m.roughness2;
    if (n.flat) a2 += (1.0 - options_.source_jitter) * omega * (0.25 / kPi);  // the source's own spread
    const Vec3 h = l - n.v;
    double d2 = h.dot(n.normal);
    d2 *= d2;
    const double d3 = h.dot(h);
    const double tan2 = (d3 - d2) / d2;
    const double f = std::exp(-tan2 / a2) * d3 / (kPi * d2 * d2 * a2);
    if (f > kTiny) out += scaled(n.specular_color, f * ldot * omega);
  }
  if (ldot < -kTiny && n.has_tspec && !n.pure) {
    const double a2 = n.m.roughness2 + omega / kPi;
    const double f = std::exp((2.0 * n.transmitted_dir.dot(l) - 2.0) / a2) / (kPi * a2);
    if (f > kTiny) out += scaled(color, f * n.tspec * omega * std::sqrt(-ldot / n.pdot));
  }
  return out;
}

// The direct light, with the source coefficients above.
void RayEngine::normalDirect(const NormalHit& n, const Path& path, Sampler& sampler, const Split* split,
                             Accum& acc) const {
  struct Context {
    const RayEngine* engine;
    const NormalHit* hit;
  };
  const Context context{this, &n};
  const SourceCoefficient coefficient{&context, [](const void* c, const Vec3& l, double omega) {
                                        const auto* x = static_cast<const Context*>(c);
                                        return x->engine->normalSourceCoefficient(*x->hit, l, omega);
                                      }};
  directAt(n.hit, n.normal, path, sampler, split, acc, coefficient);
}

}  // namespace engine
