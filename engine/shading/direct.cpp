// Direct lighting (Radiance's direct() and srcvalue()): every light-source
// sample's unoccluded contribution, then shadow rays for the brightest,
// adaptively (-dt, -dc), with the untested rest scaled by the hit rates
// learnt at this point.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "engine/shading/direct_scratch.h"
#include "engine/shading/prism.h"
#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

namespace {

constexpr std::size_t kMinShadowTests = 2;  // MINSHADCNT

}  // namespace

rad::Color RayEngine::sourceRadiance(int index, const Ray& ray, const Path& path, int depth) const {
  const LightSource& s = lights_.sources[static_cast<std::size_t>(index)];
  if (s.flags & kSrcVirtual) {
    // The image exists only through its mirror: reach the mirror, then aim
    // the reflected ray at the source it images.
    const ObjectShape& mirror = lights_.shapes[static_cast<std::size_t>(s.shape)];
    Vec3 n;
    const auto t = mirror.intersect(ray, &n);
    if (!t) return {};
    if (depth > 64) return {};
    const std::int32_t relay = scene_.objects()[static_cast<std::size_t>(s.object)].material;
    if (const auto* p = std::get_if<PrismMaterial>(&materials_[static_cast<std::size_t>(relay)])) {
      // Through a prism: the redirection that made the image, aimed at its source.
      SurfaceHit at;
      at.t = *t;
      at.point_world = ray.origin_world + *t * ray.dir_world;
      at.normal_world = n;
      at.object = s.object;
      at.flat = true;
      const LightSource& target = lights_.sources[static_cast<std::size_t>(s.parent)];
      const Vec3 toward = (target.flags & kSrcDistant) ? target.location_world
                                                       : (target.location_world - at.point_world).normalized();
      const auto r = redirect(*p, s.projection, patterns_, patternHit(ray, at, path), toward);
      if (!r || r->coefficient <= 0) return {};
      Path relayed = path;
      relayed.eye_distance += *t;
      return scaled(sourceRadiance(s.parent, rayFrom(at.point_world, r->dir_world), relayed, depth + 1),
                    r->coefficient);
    }
    const double rod = -ray.dir_world.dot(n);
    if (rod <= 0 || depth > 64) return {};
    const std::int32_t material = scene_.objects()[static_cast<std::size_t>(s.object)].material;
    const auto* m = std::get_if<MirrorMaterial>(&materials_[static_cast<std::size_t>(material)]);
    if (!m) return {};
    const Vec3 dir = (ray.dir_world + 2.0 * rod * n).normalized();
    Path relayed = path;
    relayed.eye_distance += *t;
    const rad::Color value =
        mul(m->color, sourceRadiance(s.parent, rayFrom(ray.origin_world + *t * ray.dir_world, dir), relayed, depth + 1));
    return path.medium.present() ? mul(value, transmittance(path.medium, *t, path.ancestry & kShadowBits)) : value;
  }
  SurfaceHit hit;
  hit.object = s.object;
  if (s.flags & kSrcDistant) {
    if (2.0 * kPi * (1.0 - ray.dir_world.dot(s.location_world)) > s.size) return {};
    hit.t = kHuge;
    hit.normal_world = -ray.dir_world;
  } else {
    const auto t = lights_.shapes[static_cast<std::size_t>(s.shape)].intersect(ray, &hit.normal_world);
    if (!t) return {};
    hit.t = *t;
  }
  if (hit.rod(ray) < 0) return {};  // the back of a source is black
  const auto& m = std::get<EmitterMaterial>(materials_[static_cast<std::size_t>(s.material)]);
  if (m.kind == EmitterKind::spotlight && outsideSpot(m, -ray.dir_world)) return {};
  // The source's patterns (a luminaire's distribution, the sky's brightness)
  // at the point the shadow ray reaches.
  const std::int32_t modifier = scene_.objects()[static_cast<std::size_t>(s.object)].modifier;
  const Patterns::Entry& e = patterns_.entry(modifier);
  // The medium between here and the source (srcvalue()'s rayparticipate()).
  const auto in_medium = [&](const rad::Color& value) {
    return path.medium.present() ? mul(value, transmittance(path.medium, hit.t, path.ancestry & kShadowBits))
                                 : value;
  };
  if (e.before_count == 0 && e.after_count == 0) return in_medium(m.radiance);
  hit.point_world = ray.origin_world + hit.t * ray.dir_world;
  PatternState state;
  const PatternHit at = patternHit(ray, hit, path);
  patterns_.applyBefore(e, at, state);
  patterns_.applyAfter(e, at, state);
  return in_medium(mul(m.radiance, state.color));
}

void RayEngine::direct(const Vec3& point, const Vec3& normal, const Path& path, Accum& accum,
                       Sampler& sampler, SourceCoefficient coefficient, double shadow_weight) const {
  if (lights_.sources.empty()) return;
  const ScratchLease lease;
  DirectScratch& scratch = lease.scratch();
  auto& list = scratch.contributions;
  list.clear();
  if (scratch.tests_hits.size() < lights_.sources.size()) scratch.tests_hits.resize(lights_.sources.size());

  Path shadow_path = path;
  shadow_path.ancestry |= bit(RayKind::rshadow);
  shadow_path.shadow_origin = path.eye_distance;
  // Every source sample with a non-zero coefficient, and its unoccluded value.
  std::array<SourceSample, kMaxSourceParts> samples;
  for (int s = 0; s < static_cast<int>(lights_.sources.size()); ++s) {
    const int n = sampleSource(lights_, s, point, shadow_weight, options_, materials_, sampler, samples.data());
    for (int k = 0; k < n; ++k) {
      const SourceSample& sample = samples[static_cast<std::size_t>(k)];
      const rad::Color coef = coefficient(sample.dir_world, sample.solid_angle_sr);
      if (maxChannel(coef) <= 0) continue;
      const rad::Color value = mul(coef, sourceRadiance(s, rayFrom(point, sample.dir_world), shadow_path, 0));
      const double b = rad::brightness(value);
      if (b <= 0) continue;
      list.push_back({s, sample.dir_world, coef, value, b, 0.0, 0});
    }
  }
  const std::size_t count = list.size();
  if (count == 0) return;
  // Brightest first; ties keep sampling order (a total order, so the result
  // never depends on the sort's implementation; std::sort does not allocate).
  for (std::size_t k = 0; k < count; ++k) list[k].order = static_cast<int>(k);
  std::sort(list.begin(), list.end(), [](const Contribution& a, const Contribution& b) {
    return a.brightness != b.brightness ? a.brightness > b.brightness : a.order < b.order;
  });
  double tail = 0;
  for (std::size_t k = count; k-- > 0;) list[k].tail = (tail += list[k].brightness);

  // Test the brightest first; stop once what is left could not change the
  // result by more than -dt (relative to the ray's importance).
  const auto lookahead = static_cast<std::size_t>(std::pow(static_cast<double>(count), options_.shadow_certainty) + 0.5);
  const double threshold = options_.shadow_threshold / path.weight;
  // Hit rates start at 1/2 and learn from this point's tests only, so that
  // pictures do not depend on which pixels a thread rendered before.
  const auto rate = [&](int s) {
    const auto& th = scratch.tests_hits[static_cast<std::size_t>(s)];
    return (th[1] + 1.0) / (th[0] + 2.0);
  };
  std::size_t tested = 0;
  int hits = 0;
  double expected_hits = 0;
  for (; tested < count; ++tested) {
    Contribution& c = list[tested];
    if (tested >= kMinShadowTests) {
      const double potential =
          tested + lookahead >= count ? c.tail : c.tail - list[tested + lookahead].tail;
      if (potential < threshold * rad::brightness(accum.total)) break;
    }
    auto& th = scratch.tests_hits[static_cast<std::size_t>(c.source)];
    ++th[0];
    const LightSource& source = lights_.sources[static_cast<std::size_t>(c.source)];
    const bool through = normal.dot(c.dir_world) <= 0;  // thrudir(): towards the back side
    Path shadow = path;
    shadow.kind = through ? RayKind::tshadow : RayKind::rshadow;
    shadow.ancestry |= bit(shadow.kind);
    shadow.clip = path.clip.child(through);
    shadow.aimed_source = c.source;
    shadow.shadow_origin = path.eye_distance;
    const Ray ray = rayFrom(point, c.dir_world);
    ray_count_.add();
    bool blocked = false;
    const auto hit = intersect_(ray);
    // The source itself ends the test, unless the shadow ray ignores it
    // (antimatter cutting it) and goes on.
    if (hit && (hit->object != source.object || (source.flags & kSrcVirtual) ||
                shadow.clip.ignores(materials_.clipSlot(shadingModifier(*hit))))) {
      // Something else first (or a mirror relaying an image): follow the
      // shadow ray through whatever lets it pass.
      Result r = shadeHit(ray, *hit, shadow, sampler, nullptr);
      if (meanChannel(r.color) <= kTiny) {
        blocked = true;
      } else {
        participate(r, ray, hit->t, shadow, sampler, nullptr);  // the medium before that surface
        c.value = mul(r.color, c.coef);
      }
    }
    if (!blocked) {
      accum.add(ComponentId::direct, c.value);
      ++hits;
      ++th[1];
    }
    expected_hits += rate(c.source);
  }
  const double hit_rate = expected_hits > kTiny ? hits / expected_hits : 0.5;
  for (std::size_t k = tested; k < count; ++k) {
    const Contribution& c = list[k];
    const double probability = hit_rate * rate(c.source);
    accum.add(ComponentId::direct, probability < 1.0 ? scaled(c.value, probability) : c.value);
  }
}

void RayEngine::directAt(const SurfaceHit& hit, const Vec3& normal, const Path& path, Sampler& sampler,
                         const Split* split, Accum& acc, SourceCoefficient coefficient) const {
  if (split && !split->wants(ComponentId::direct)) return;
  Path here = path;
  here.eye_distance += hit.t;
  const double shadow_weight = path.weight * weightAfter(path.medium, hit.t);
  if (!split) {
    direct(hit.point_world, normal, here, acc, sampler, coefficient, shadow_weight);
    return;
  }
  Accum own{{}, split};
  direct(hit.point_world, normal, here, own, sampler, coefficient, shadow_weight);
  acc.total += own.total;
}

}  // namespace engine
