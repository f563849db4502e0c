// The participating medium (Radiance's m_mist.c, rayparticipate() in
// raytrace.c and srcscatter() in source.c): mist boundaries that change the
// medium a ray travels in, the extinction and in-scattering along every
// segment, and the light of a mist's sources scattered towards the eye,
// which is what makes a spotlight's beam visible.
#include <algorithm>
#include <cmath>

#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

namespace {

// Forks of a primary ray's stream for its segments' in-scattering, apart
// from the components' (tagged by ComponentId).
constexpr std::uint32_t kMediumStreamTag = 0x6D697374u;

// add2slist(): `from`'s sources not yet in `to`, appended.
void addSources(ScatterSources& to, const ScatterSources& from) {
  for (int i = from.count; i-- > 0;) {
    const std::int32_t s = from.index[static_cast<std::size_t>(i)];
    if (!to.contains(s) && to.count < kMaxScatterSources) to.index[static_cast<std::size_t>(to.count++)] = s;
  }
}

}  // namespace

Medium RayEngine::globalMedium() const {
  Medium m;
  m.extinction = options_.medium_extinction;
  m.albedo = options_.medium_albedo;
  m.eccentricity = options_.medium_eccentricity;
  return m;
}

void RayEngine::applyPrimaryMedium(const PrimaryMedium& m, Components& radiance,
                                   std::array<rad::Color, kComponentCount>* coefficient, bool wants_direct) {
  if (m.segments == 0) return;
  for (std::size_t k = 0; k < kComponentCount; ++k) {
    radiance.radiance[k] = mul(radiance.radiance[k], m.transmittance);
    if (coefficient) (*coefficient)[k] = mul((*coefficient)[k], m.transmittance);
  }
  if (wants_direct) radiance.radiance[index(ComponentId::direct)] += m.inscatter;
}

void RayEngine::participate(Result& r, const Ray& ray, double length, const Path& path, Sampler& sampler,
                            const Split* split) const {
  PrimaryMedium* record = split ? split->medium : nullptr;
  const bool in_place = record && !record->first_done;
  if (in_place) record->first_done = true;
  if (r.participated) {
    r.participated = false;
    r.sets_extinction = false;
    return;
  }
  // A shader that knew better (a dielectric hit from inside) said which
  // medium the ray came through: a clear one of that extinction.
  Path own;
  const Path* p = &path;
  if (r.sets_extinction) {
    r.sets_extinction = false;
    own = path;
    own.medium.extinction = r.extinction;
    own.medium.albedo = {0.f, 0.f, 0.f};
    own.medium.eccentricity = 0;
    p = &own;
  }
  const Medium& m = p->medium;
  if (!m.present()) return;
  const bool shadow = p->ancestry & kShadowBits;
  const rad::Color t = transmittance(m, length, shadow);
  rad::Color added;
  if (!shadow && m.scatters()) {
    added = ambientInscatter(m, options_.ambient_value, t);
    if (record) {
      Sampler stream = sampler.fork(in_place ? kMediumStreamTag - 1 : kMediumStreamTag + record->segments);
      added += sourceScatter(ray, length, *p, stream);
    } else {
      added += sourceScatter(ray, length, *p, sampler);
    }
  }
  r.color = mul(r.color, t) + added;
  if (in_place) {
    // Everything the split holds came through this segment; what it
    // scattered in is direct light.
    for (auto& c : split->radiance->radiance) c = mul(c, t);
    if (split->coefficient)
      for (auto& c : *split->coefficient) c = mul(c, t);
    if (split->wants(ComponentId::direct)) split->radiance->radiance[index(ComponentId::direct)] += added;
  } else if (record) {
    record->transmittance = mul(record->transmittance, t);
    record->inscatter = mul(record->inscatter, t) + added;
    ++record->segments;
  }
}

rad::Color RayEngine::sourceScatter(const Ray& ray, double length, const Path& path, Sampler& sampler) const {
  const Medium& m = path.medium;
  if (length >= 0.99 * kHuge || m.eccentricity >= 1.0 - kTiny) return {};  // no scattering can be seen
  if (!m.sources || m.sources->count == 0) return {};
  const int samples = scatterSampleCount(length, options_.medium_sampling);
  rad::Color sum;
  for (int i = m.sources->count; i-- > 0;) {
    const std::int32_t index = m.sources->index[static_cast<std::size_t>(i)];
    const LightSource& source = lights_.sources[static_cast<std::size_t>(index)];
    for (int j = 0; j < samples; ++j) {
      const double t = length * (j + sampler.next1D()) / samples;
      const rad::Color before = transmittance(m, t, false);  // between the ray's origin and the sample point
      if (Medium::maxOf(before) <= kTiny * kTiny) break;     // too far in to be seen
      const Vec3 point = ray.origin_world + t * ray.dir_world;
      SourceSample sample;
      if (sampleSource(lights_, index, point, 1.0, scatter_options_, materials_, sampler, &sample) == 0) continue;
      // The shadow ray from the sample point, through the scene (and any
      // mist boundary on its way), in the ray's medium.
      Path shadow;
      shadow.kind = RayKind::rshadow;
      shadow.ancestry = kShadowBits;
      shadow.aimed_source = index;
      shadow.eye_distance = path.eye_distance + t;
      shadow.shadow_origin = shadow.eye_distance;
      shadow.medium = m;
      const Ray to_source = rayFrom(point, sample.dir_world);
      ray_count_.add();
      rad::Color value;
      const auto hit = intersect_(to_source);
      if (hit && (hit->object != source.object || (source.flags & kSrcVirtual))) {
        Result r = shadeHit(to_source, *hit, shadow, sampler, nullptr);
        participate(r, to_source, hit->t, shadow, sampler, nullptr);
        value = r.color;
      } else {
        value = sourceRadiance(index, to_source, shadow, 0);
      }
      if (rad::brightness(value) <= kTiny) continue;
      const double phase = henyeyGreenstein4Pi(m.eccentricity, ray.dir_world.dot(sample.dir_world));
      const double d = phase * sample.solid_angle_sr * length / (4.0 * kPi * samples);
      sum += mul(mul(mul(scaled(value, d), m.extinction), m.albedo), before);
    }
  }
  return sum;
}

// m_mist(): entering the volume (the front of its boundary) adds its
// extinction, albedo, eccentricity and sources to the ray's medium; leaving
// takes them away again. A ray that leaves a volume it never entered (it
// started inside, as a view ray from an eye in the mist) learns only then
// that its own segment was in it: that segment's medium is fixed here.
RayEngine::Result RayEngine::shadeMist(const MistMaterial& m, const Texturing& tx, const Ray& ray,
                                       const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                       const Split* split) const {
  const Sampler at_start = sampler;  // the arriving segment's stream, as participate() would fork it
  rad::Color extinction;
  if (m.has_extinction) extinction = mul(m.extinction, texture(tx, ray, hit, path).color);
  Path child;
  if (!spawn(path, hit.t, RayKind::trans, nullptr, child, sampler)) return {};
  const ScatterSources& mine = mist_sources_[static_cast<std::size_t>(m.sources)];
  ScatterSources list;  // the child's sources; lives while it is traced
  if (path.medium.sources) list = *path.medium.sources;
  Path arriving = path;
  ScatterSources arriving_list = list;
  bool fixed = false;
  if (hit.rod(ray) > 0) {
    child.medium.extinction += extinction;
    if (m.has_albedo) child.medium.albedo = m.albedo;
    if (m.has_eccentricity) child.medium.eccentricity = m.eccentricity;
    addSources(list, mine);
  } else {
    if (mine.count > 0) {
      ScatterSources kept;
      for (int j = 0; j < list.count; ++j)
        if (!mine.contains(list.index[static_cast<std::size_t>(j)]))
          kept.index[static_cast<std::size_t>(kept.count++)] = list.index[static_cast<std::size_t>(j)];
      if (list.count - kept.count < mine.count) {  // some were never added: the ray started inside
        fixed = true;
        arriving.medium.extinction += extinction;
        if (m.has_albedo) arriving.medium.albedo = m.albedo;
        if (m.has_eccentricity) arriving.medium.eccentricity = m.eccentricity;
        addSources(arriving_list, mine);
        arriving.medium.sources = &arriving_list;
      }
      list = kept;
    }
    const Medium global = globalMedium();
    for (int i = 0; i < 3; ++i)
      child.medium.extinction[i] =
          std::max(arriving.medium.extinction[i] - extinction[i], global.extinction[i]);
    if (m.has_albedo) child.medium.albedo = global.albedo;
    if (m.has_eccentricity) child.medium.eccentricity = global.eccentricity;
  }
  child.medium.sources = list.count > 0 ? &list : nullptr;
  child.kind = RayKind::trans;
  Result r = traceRay(continuation(ray, hit, ray.dir_world), child, sampler, split);
  r.distance = std::min(kHuge, hit.t + r.distance);
  if (fixed) {
    Sampler stream = at_start;
    participate(r, ray, hit.t, arriving, split ? stream : sampler, split);
    r.participated = true;
  }
  return r;
}

}  // namespace engine
