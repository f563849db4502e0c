// BSDF and aBSDF (Radiance's m_bsdf.c): materials whose scattering is a
// BSDF read from an XML file (bsdf/), oriented by the surface normal and an
// up vector, plus optional diffuse colours added to the file's Lambertian
// parts (patterns multiply everything but non-diffuse reflection).
//
// As rpict: the Lambertian parts and what of the non-diffuse ones is below
// -st go with the ambient; the rest is sampled with one ray per
// distribution (-ss > 1.5: ss times the ray's weight of them), in a patch
// chosen by the matrix's cumulative distribution for the view direction
// jittered across its patch; towards light sources the non-diffuse part is
// evaluated (4 * ss * weight jittered evaluations, averaged) and added to
// the diffuse one. A BSDF with zero thickness is opaque to shadow rays; a
// thickness makes it a proxy that view and shadow rays pass through.
// aBSDF finds a "through" component (a strong peak straight through) that
// shadow rays and view rays pass with, and drops samples near it.
//
// capict: the light-source part is direct; ambient light (the Lambertian
// and the unsampled parts) indirect_diffuse; sampled reflection
// indirect_glossy (breakable); sampled transmission and aBSDF's through
// component glass_transmission (what is seen through a window, in the
// direct pass as glass's).
#include <algorithm>
#include <array>
#include <cmath>

#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

namespace {

using bsdf::Dir;

bool normalize(Dir& d) {
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (n == 0) return false;
  d = {d[0] / n, d[1] / n, d[2] / n};
  return true;
}

}  // namespace

// What m_bsdf() works with at a hit (Radiance's BSDFDAT).
struct RayEngine::BsdfHit {
  const bsdf::Bsdf* sd = nullptr;
  Vec3 pnorm;                      // perturbed normal, turned towards the ray
  Vec3 toloc[3];                   // world to the BSDF's frame (rows)
  Dir vray{};                      // towards the viewer, in the BSDF's frame
  double sr_vpsa[2] = {0, 0};      // square roots of the view patches' smallest and largest projected solid angles
  double thick = 0;
  rad::Color pcol, rdiff, tdiff, runsamp, tunsamp;
  rad::Color cthru, cthru_surr;    // aBSDF's through component and its surround
  bool aperture = false;
  double specjitter = 1;           // -ss
  double weight = 1;               // the ray's
  Sampler* sampler = nullptr;      // the direct stream, while direct() runs
  enum class Mode : std::uint8_t { both, reflection, transmission } mode = Mode::both;

  Dir local(const Vec3& w) const {
    return {toloc[0].dot(w), toloc[1].dot(w), toloc[2].dot(w)};
  }
  Vec3 world(const Dir& l) const {
    return (l[0] * toloc[0] + l[1] * toloc[1] + l[2] * toloc[2]).normalized();
  }
  // The transmission distribution for the side the ray hit.
  const bsdf::Component* transmission(bool hitfront) const {
    if (hitfront) return sd->tf ? sd->tf.get() : sd->tb.get();
    return sd->tb ? sd->tb.get() : sd->tf.get();
  }
};

namespace {

using BsdfHit = RayEngine::BsdfHit;

// bsdf_jitter(): the view direction moved at random across `sr_psa`.
Dir jitter(const BsdfHit& h, double sr_psa, Sampler& s) {
  Dir v = h.vray;
  if (h.specjitter < 1.) sr_psa *= h.specjitter;
  if (sr_psa <= kTiny) return v;
  v[0] += sr_psa * (.5 - s.next1D());
  v[1] += sr_psa * (.5 - s.next1D());
  normalize(v);
  return v;
}

// direct_specular_OK(): the non-diffuse BSDF towards a source (grey), or
// false when there is none to add.
bool directSpecular(const BsdfHit& h, const Vec3& ldir, double omega, rad::Color& out) {
  out = {};
  Dir vsrc = h.local(ldir);
  if (!normalize(vsrc)) return false;
  const bool src_front = vsrc[2] > 0, view_front = h.vray[2] > 0;
  const bsdf::Bsdf& sd = *h.sd;
  if (src_front != view_front && maxChannel(h.cthru) > kTiny) {
    // aBSDF: the through direction is the through component's, not counted twice.
    const double dx = vsrc[0] + h.vray[0], dy = vsrc[1] + h.vray[1];
    const bsdf::Component* m = sd.transmissionFrom(h.vray);
    const double mpsa = m ? m->minProjectedSolidAngle() : 0;
    const double tomega = omega * std::abs(vsrc[2]);
    if (dx * dx + dy * dy <= (2.5 * 4. / kPi) * (tomega + mpsa + 2. * std::sqrt(tomega * mpsa))) {
      if (maxChannel(h.cthru_surr) <= kTiny) return false;
      out = h.cthru_surr;
      return true;
    }
  }
  double lamb = 0;
  if (src_front && view_front) {
    if (!sd.rf) return false;  // all diffuse
    lamb = sd.lamb_rf;
  } else if (!src_front && !view_front) {
    if (!sd.rb) return false;
    lamb = sd.lamb_rb;
  } else {
    if (!sd.transmits()) return false;
    lamb = view_front ? sd.lamb_tf : sd.lamb_tb;
  }
  const double diff = lamb > kTiny ? lamb / kPi : 0.0;
  const double tomega = sd.minSolidAngle(h.vray, vsrc);
  const double tsr = std::sqrt(tomega);
  int nsamp = 1;
  if (tsr > 0) {
    nsamp = static_cast<int>(4. * h.specjitter * h.weight + .5);
    nsamp += !nsamp;
  }
  double sum = 0;
  int counted = 0;
  for (int i = 0; i < nsamp; ++i) {
    const Dir vjit = jitter(h, tsr, *h.sampler);
    const double v = sd.evaluate(vjit, vsrc);
    if (v - diff <= kTiny) {
      ++counted;  // still counts, as 0
      continue;
    }
    if (sd.minSolidAngle(vjit, vsrc) < .12 * tomega) continue;  // a finer patch: not safe to include
    sum += v;
    ++counted;
  }
  if (!counted) return false;
  sum /= counted;
  if (diff > kTiny) sum = std::max(0.0, sum - diff);
  out = grey(sum);
  return true;
}

// dir_bsdf(), dir_brdf(), dir_btdf(): a source's coefficient.
rad::Color sourceCoefficient(const BsdfHit& h, const Vec3& ldir, double omega) {
  rad::Color out;
  const double ldot = h.pnorm.dot(ldir);
  const bool reflect = h.mode != BsdfHit::Mode::transmission, transmit = h.mode != BsdfHit::Mode::reflection;
  if (h.mode == BsdfHit::Mode::both ? (ldot >= -kTiny && ldot <= kTiny)
      : h.mode == BsdfHit::Mode::reflection ? ldot <= kTiny
                                            : ldot >= -kTiny)
    return out;
  if (reflect && ldot > 0 && maxChannel(h.rdiff) > kTiny) out += scaled(h.rdiff, ldot * omega / kPi);
  if (transmit && ldot < 0 && maxChannel(h.tdiff) > kTiny) out += scaled(h.tdiff, -ldot * omega / kPi);
  rad::Color spec;
  if (!directSpecular(h, ldir, omega, spec)) return out;
  if (ldot < 0) spec = mul(spec, h.pcol);  // the pattern on transmission only
  out += scaled(spec, std::abs(ldot) * omega);
  return out;
}

rad::Color bsdfCoefficient(const void* h, const Vec3& l, double omega) {
  return sourceCoefficient(*static_cast<const BsdfHit*>(h), l, omega);
}

// compute_through(): aBSDF's through component, the peak of transmission
// around the straight-through direction less the diffuse part, and the
// average BTDF of its surround; left black when there is no clear peak.
void computeThrough(BsdfHit& h, bool hitfront) {
  static constexpr std::array<std::array<float, 2>, 29> kOffsets{{
      {0, 0},       {-0.6f, 0},    {0, 0.6f},     {0, -0.6f},   {0.6f, 0},    {-0.6f, 0.6f}, {-0.6f, -0.6f},
      {0.6f, 0.6f}, {0.6f, -0.6f}, {-1.2f, 0},    {0, 1.2f},    {0, -1.2f},   {1.2f, 0},     {-1.2f, 1.2f},
      {-1.2f, -1.2f}, {1.2f, 1.2f}, {1.2f, -1.2f}, {-1.8f, 0},  {0, 1.8f},    {0, -1.8f},    {1.8f, 0},
      {-1.8f, 1.8f}, {-1.8f, -1.8f}, {1.8f, 1.8f}, {1.8f, -1.8f}, {-2.4f, 0}, {0, 2.4f},     {0, -2.4f},
      {2.4f, 0},
  }};
  const bsdf::Component* dfp = h.transmission(hitfront);
  if (!dfp || maxChannel(h.pcol) <= kTiny) return;
  const bsdf::Bsdf& sd = *h.sd;
  const double srchrad = std::sqrt(dfp->minProjectedSolidAngle());
  struct Peak {
    double vy;
    Dir dir;
  };
  std::array<Peak, kOffsets.size()> samples{};
  for (std::size_t i = 0; i < kOffsets.size(); ++i) {
    Dir d{-h.vray[0] + kOffsets[i][0] * srchrad, -h.vray[1] + kOffsets[i][1] * srchrad, -h.vray[2]};
    normalize(d);
    samples[i] = {sd.evaluate(h.vray, d), d};
  }
  std::stable_sort(samples.begin(), samples.end(), [](const Peak& a, const Peak& b) { return a.vy > b.vy; });
  if (samples[0].vy <= kTiny) return;
  double vpeak = 0, vsurr = 0, vypeak = 0, tomsum = 0, tomsurr = 0;
  int ns = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i && samples[i].vy == samples[i - 1].vy) continue;  // a duplicate
    const double tomega = sd.minSolidAngle(h.vray, samples[i].dir);
    const double v = samples[i].vy * tomega;
    if (tomega > 1.5 * dfp->minProjectedSolidAngle() || vypeak > 8. * samples[i].vy * ns) {
      if (!i) return;
      vsurr += v;
      tomsurr += tomega;
      continue;
    }
    vpeak += v;
    tomsum += tomega;
    vypeak += samples[i].vy;
    ++ns;
  }
  if (tomsurr < 0.2 * tomsum) return;  // not enough surround
  vsurr /= tomsurr;
  const double btdiff = (h.vray[2] > 0 ? sd.lamb_tf : sd.lamb_tb) / kPi;
  vpeak = std::max(0.0, vpeak - tomsum * btdiff);
  vsurr = std::max(0.0, vsurr - btdiff);
  if (vpeak < .0005) return;  // under 0.05% specular
  h.cthru_surr = scaled(h.pcol, vsurr);
  h.cthru = scaled(h.pcol, vpeak);
}

}  // namespace

RayEngine::Result RayEngine::shadeBsdf(const BsdfMaterial& m, const Texturing& tx, const Ray& ray,
                                       const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                       const Split* split) const {
  const bool shadow = path.ancestry & kShadowBits;
  const double rod = hit.rod(ray);
  const bool hitfront = rod > 0;
  if (!hitfront && !options_.back_faces_visible) return passThrough(ray, hit, path, sampler, split);
  const FunctionTransform xf = placedTransform(m.transform, hit);
  Patterns::MaterialScope scope =
      patterns_.materialScope(patternHit(ray, hit, path), xf, m.args, {hit.normal_world, rod, {1.f, 1.f, 1.f}});
  BsdfHit h;
  h.sd = m.data.get();
  h.aperture = m.aperture;
  if (m.thickness_given) {
    h.thick = scope.value(m.thickness);
    if (std::isnan(h.thick) || (h.thick >= -kTiny && h.thick <= kTiny)) h.thick = 0;
  }
  // A proxy: view and shadow rays, and rays from the hidden side, go through.
  if (h.thick != 0 && (shadow || !(path.ancestry & (kSpecularBits | kAmbientBits)) || (h.thick > 0) != hitfront))
    return passThrough(ray, hit, path, sampler, split);
  if (!m.aperture && shadow) return {rad::Color{}, hit.t};
  if (shadow && !h.sd->transmits()) return {rad::Color{}, hit.t};
  if (capture(split, ray, hit, path)) return {};
  Sampler transmission_storage = sampler, glossy_storage = sampler, diffuse_storage = sampler,
          direct_storage = sampler;
  Sampler& transmission_stream =
      componentStream(split, ComponentId::glass_transmission, sampler, transmission_storage);
  Sampler& glossy_stream = componentStream(split, ComponentId::indirect_glossy, sampler, glossy_storage);
  Sampler& diffuse_stream = componentStream(split, ComponentId::indirect_diffuse, sampler, diffuse_storage);
  Sampler& direct_stream = componentStream(split, ComponentId::direct, sampler, direct_storage);

  const bsdf::Bsdf& sd = *h.sd;
  // The file's Lambertian parts plus the material's colours, times the patterns.
  h.rdiff = grey(hitfront ? sd.lamb_rf : sd.lamb_rb);
  if (hitfront && m.args.size() >= 3) h.rdiff += m.front_diffuse;
  if (!hitfront && m.args.size() >= 6) h.rdiff += m.back_diffuse;
  h.tdiff = grey(hitfront ? sd.lamb_tf : sd.lamb_tb);
  if (m.args.size() >= 9) h.tdiff += m.transmitted_diffuse;
  PatternState pattern = texture(tx, ray, hit, path);
  h.pcol = pattern.color;
  h.rdiff = mul(h.rdiff, h.pcol);
  h.tdiff = mul(h.tdiff, h.pcol);
  // The up vector, in world coordinates.
  Vec3 up{scope.value(m.up[0]), scope.value(m.up[1]), scope.value(m.up[2])};
  if (!xf.identity) {
    const auto& f = xf.forward.m;
    up = Vec3{up[0] * f[0][0] + up[1] * f[1][0] + up[2] * f[2][0], up[0] * f[0][1] + up[1] * f[1][1] + up[2] * f[2][1],
              up[0] * f[0][2] + up[1] * f[1][2] + up[2] * f[2][2]};
    h.thick *= xf.forward.scale;
  }
  Vec3 pnorm;
  perturbedNormal(hit.normal_world, rod, pattern.perturbation, ray.dir_world, pnorm);
  // SDcompXform(): z the normal, x up x z, y z x x. An up vector along the
  // normal (or not a number) is Radiance's "illegal orientation vector": black.
  h.toloc[2] = pnorm;
  h.toloc[0] = up.cross(pnorm);
  if (!(h.toloc[0].norm() > 0) || !std::isfinite(h.toloc[0].norm())) return {rad::Color{}, hit.t};
  h.toloc[0].normalize();
  h.toloc[1] = h.toloc[2].cross(h.toloc[0]);
  h.vray = h.local(-ray.dir_world);
  if (!normalize(h.vray)) return {rad::Color{}, hit.t};
  h.specjitter = options_.specular_sampling;
  h.weight = path.weight;

  Accum acc{{}, split};
  double distance = hit.t;
  // aBSDF: the through component (compute_through()), which shadow rays pass with.
  if (m.aperture) {
    computeThrough(h, hitfront);
    if (shadow) {
      if (maxChannel(h.cthru) <= 0) return {rad::Color{}, hit.t};
      rad::Color coef = h.cthru;
      Path child;
      if (!spawn(path, hit.t, RayKind::trans, &coef, child, sampler)) return {rad::Color{}, hit.t};
      const Result r = traceRay(continuation(ray, hit, ray.dir_world), child, sampler, nullptr);
      return {mul(r.color, coef), hit.t + r.distance};
    }
  }
  sd.solidAngleRange(h.vray, h.sr_vpsa[0], h.sr_vpsa[1]);
  h.sr_vpsa[0] = std::sqrt(h.sr_vpsa[0]);
  h.sr_vpsa[1] = std::sqrt(h.sr_vpsa[1]);
  h.pnorm = hitfront ? pnorm : Vec3(-pnorm);

  sampleDistribution(h, false, hitfront, ray, hit, path, glossy_stream, split, acc, distance);
  sampleDistribution(h, true, hitfront, ray, hit, path, transmission_stream, split, acc, distance);

  // Ambient light: the diffuse parts plus what was not sampled.
  const bool wanted = computes(split, ComponentId::indirect_diffuse);
  const rad::Color rcoef = h.rdiff + h.runsamp;
  if (maxChannel(rcoef) > kTiny) {
    noteCoefficient(split, ComponentId::indirect_diffuse, rcoef);
    if (wanted)
      acc.add(ComponentId::indirect_diffuse, ambient(rcoef, hit, h.pnorm, h.pnorm, path, diffuse_stream,
                                                     noiseSink(split, ComponentId::indirect_diffuse, path)));
  }
  const rad::Color tcoef = h.tdiff + h.tunsamp;
  if (maxChannel(tcoef) > kTiny) {
    noteCoefficient(split, ComponentId::indirect_diffuse, tcoef);
    if (wanted) {
      SurfaceHit at = hit;
      if (h.thick != 0) at.point_world += h.thick * hit.normal_world;  // the proxy's other side
      acc.add(ComponentId::indirect_diffuse, ambient(tcoef, at, h.pnorm, -h.pnorm, path, diffuse_stream,
                                                     noiseSink(split, ComponentId::indirect_diffuse, path)));
    }
  }
  // Light sources.
  h.sampler = &direct_stream;
  if (!sd.transmits() && maxChannel(h.tdiff) <= kTiny) {
    h.mode = BsdfHit::Mode::reflection;
    directAt(hit, h.pnorm, path, direct_stream, split, acc, {&h, &bsdfCoefficient});
  } else if (h.thick == 0) {
    h.mode = BsdfHit::Mode::both;
    directAt(hit, h.pnorm, path, direct_stream, split, acc, {&h, &bsdfCoefficient});
  } else {
    h.mode = BsdfHit::Mode::reflection;
    directAt(hit, h.pnorm, path, direct_stream, split, acc, {&h, &bsdfCoefficient});
    SurfaceHit below = hit;
    below.point_world -= h.thick * hit.normal_world;
    h.mode = BsdfHit::Mode::transmission;
    directAt(below, h.pnorm, path, direct_stream, split, acc, {&h, &bsdfCoefficient});
  }
  return {acc.total, distance};
}

// sample_sdf() and sample_sdcomp(): a distribution's rays, or, below -st,
// its directional-hemispherical value left to the ambient.
void RayEngine::sampleDistribution(BsdfHit& h, bool xmit, bool hitfront, const Ray& ray, const SurfaceHit& hit,
                                   const Path& path, Sampler& s, const Split* split, Accum& acc,
                                   double& distance) const {
  const ComponentId id = xmit ? ComponentId::glass_transmission : ComponentId::indirect_glossy;
  bool hasthru = xmit && !(path.ancestry & (kSpecularBits | kAmbientBits)) && maxChannel(h.cthru) > kTiny;
  rad::Color& unsampled = xmit ? h.tunsamp : h.runsamp;
  unsampled = {};
  const bsdf::Bsdf& sd = *h.sd;
  const bsdf::Component* dfp = xmit ? h.transmission(hitfront) : hitfront ? sd.rf.get() : sd.rb.get();
  if (!dfp) return;
  double b = 0;
  rad::Color thru_coef = h.cthru;
  Path thru_child;
  if (hasthru) {  // aBSDF's view ray straight through
    noteCoefficient(split, id, h.cthru);
    if (spawn(path, hit.t, RayKind::trans, &thru_coef, thru_child, s))
      b = rad::brightness(h.cthru);
    else
      hasthru = false;
  }
  // Drawn before the through ray is traced, so that what goes to the
  // ambient does not depend on whether that ray is (capict's passes).
  const Dir vjit = jitter(h, h.sr_vpsa[1], s);
  if (hasthru && computes(split, id)) {
    routeNoise(split, id, thru_child);
    const Result r = traceRay(continuation(ray, hit, ray.dir_world), thru_child, s, nullptr);
    acc.add(id, mul(r.color, thru_coef));
    distance = hit.t + r.distance;
  }
  if (dfp->maxHemispherical() - b <= kTiny)
    b = 0;
  else
    b = std::max(0.0, sd.specularHemispherical(vjit, xmit) - b);
  if (b <= options_.specular_threshold + kTiny) {
    if (b > kTiny) unsampled = xmit ? scaled(h.pcol, b) : grey(b);  // no pattern on reflection
    return;
  }
  noteCoefficient(split, id, xmit ? scaled(h.pcol, b) : grey(b));
  if (!computes(split, id)) return;
  const double ss = options_.specular_sampling;
  int nstarget = 1;
  if (ss > 1.5) {
    nstarget = static_cast<int>(ss * path.weight + .5);
    nstarget += !nstarget;
  }
  for (int n = 0; n < nstarget; ++n) {
    double xrand;
    if (nstarget == 1) {
      xrand = s.next1D();
      if (ss < 1.) xrand = .5 + ss * (xrand - .5);
    } else {
      xrand = (n + s.next1D()) / nstarget;
    }
    const Dir vinc = jitter(h, h.sr_vpsa[0], s);
    const double u = s.next1D(), v = s.next1D();
    Dir out;
    double y = 0;
    if (!dfp->sample(vinc, xrand, u, v, out, y)) break;  // nothing to sample
    if (hasthru) {  // too close to the view ray already traced
      const double dx = vinc[0] + out[0], dy = vinc[1] + out[1];
      if (dx * dx + dy * dy <= h.sr_vpsa[0] * h.sr_vpsa[0]) continue;
    }
    const Vec3 dir = h.world(out);
    if (nstarget > 1) y /= nstarget;
    rad::Color coef = grey(y);
    if (xmit) coef = mul(coef, h.pcol);
    Path child;
    if (!spawn(path, hit.t, xmit ? RayKind::tspecular : RayKind::rspecular, &coef, child, s)) {
      if (n == 0 && nstarget > 1) {  // fewer, heavier samples
        const int was = nstarget;
        nstarget = static_cast<int>(nstarget * child.weight / (options_.min_weight + 1e-20));
        if (nstarget == was) break;
        n = -1;
      }
      continue;
    }
    routeNoise(split, id, child);
    Ray r = xmit ? continuation(ray, hit, dir) : rayFrom(hit.point_world, dir);
    if (xmit && h.thick != 0) r.origin_world -= h.thick * hit.normal_world;
    const Result traced = traceRay(r, child, s, nullptr);
    acc.add(id, mul(traced.color, coef));
  }
}

}  // namespace engine
