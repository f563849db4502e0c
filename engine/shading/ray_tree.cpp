// The ray-tree core of RayEngine (Radiance's raytrace.c and rayorigin()):
// tracing a ray, finding what shades a hit, passing straight through
// surfaces, escaping to distant sources, spawning child rays within the
// limits, and the ambient term (multambient()).
#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

#include "engine/shading/shade_internal.h"
#include "parser/error.h"

namespace engine {

using namespace shade_detail;

namespace {

// The path of a primary ray arriving at a recorded first hit: the trans
// ancestry bit of pass-through surfaces is not recorded since nothing tests
// it (only shadow, ambient and specular bits change how surfaces shade).
Path primaryPath(double travelled, const Medium& medium) {
  Path p;
  p.ancestry = bit(RayKind::primary);
  p.eye_distance = travelled;
  p.medium = medium;
  return p;
}

// srcmatch(): whether source `s` is the one `id` names: an emitting
// surface's name, or for a relayed source the relaying surfaces' names,
// each followed by '>', then the source's.
bool sourceMatches(const parser::Scene& scene, const LightSources& lights, std::int32_t s, std::string_view id) {
  for (std::size_t cut; (cut = id.find('>')) != std::string_view::npos; id.remove_prefix(cut + 1)) {
    const LightSource& relay = lights.sources[static_cast<std::size_t>(s)];
    if (!(relay.flags & kSrcVirtual) || scene.objects()[static_cast<std::size_t>(relay.object)].name != id.substr(0, cut))
      return false;
    s = relay.parent;
  }
  const LightSource& source = lights.sources[static_cast<std::size_t>(s)];
  return !(source.flags & kSrcVirtual) && scene.objects()[static_cast<std::size_t>(source.object)].name == id;
}

}  // namespace

RayEngine::RayEngine(const parser::Scene& scene, const RenderOptions& options, Intersector intersector,
                     double scene_size, const Vec3& scene_min)
    : scene_(scene),
      options_(options),
      intersect_(intersector),
      scene_size_(scene_size),
      // The materials are decoded while the patterns are, so that function
      // materials compile into the same program.
      patterns_(scene, options.function_path,
                [&](FunctionCompiler& functions) { materials_ = buildMaterials(scene, functions); }) {
  lights_ = buildLightSources(scene, materials_, options_, &patterns_);
  scatter_options_ = options_;
  scatter_options_.source_subdivision = 0;  // one sample of the whole source
  // Each mist's sources by name, the last source of a name (as Radiance looks
  // them up); unknown and repeated names are left out, as Radiance does
  // after its warning.
  for (std::size_t i = 0; i < scene.objects().size(); ++i) {
    const auto* mist = std::get_if<MistMaterial>(&materials_[i]);
    if (!mist) continue;
    if (mist_sources_.size() <= static_cast<std::size_t>(mist->sources))
      mist_sources_.resize(static_cast<std::size_t>(mist->sources) + 1);
    ScatterSources& list = mist_sources_[static_cast<std::size_t>(mist->sources)];
    for (const std::string_view name : mist->source_names) {
      for (auto s = static_cast<std::int32_t>(lights_.sources.size()); s-- > 0;) {
        if (!sourceMatches(scene, lights_, s, name)) continue;
        if (!list.contains(s)) list.index[static_cast<std::size_t>(list.count++)] = s;
        break;
      }
    }
  }
  if (options_.max_reflections <= 0 && options_.min_weight <= 0)
    throw parser::SceneError("zero ray weight in Russian roulette (-lr <= 0 needs -lw > 0)");
  if (options_.ambient_bounces > 0 && options_.ambient_divisions > 0) {
    ambient_ = std::make_unique<AmbientCalculator>(options_, scene_size, scene_min);
    // -ae/-ai by modifier name (Radiance tests the surface's own modifier,
    // as written): with an include set, everything else is excluded.
    if (options_.ambient_set != RenderOptions::AmbientSet::none) {
      const std::vector<std::string>& names = options_.ambient_set_names;
      const bool include = options_.ambient_set == RenderOptions::AmbientSet::include;
      ambient_excluded_.assign(scene.objects().size(), 0);
      for (std::size_t i = 0; i < ambient_excluded_.size(); ++i) {
        const bool listed = std::find(names.begin(), names.end(), scene.objects()[i].name) != names.end();
        ambient_excluded_[i] = listed != include;
      }
    }
  }
}

RayEngine::~RayEngine() = default;

TraceResult RayEngine::trace(const Ray& ray, const RayState& state, Sampler& sampler) const {
  Path path;
  path.kind = state.kind;
  path.ancestry = bit(state.kind) | (state.diffuse_ancestry ? bit(RayKind::rambient) : 0);
  path.weight = state.weight;
  path.level = state.reflection_level;
  path.medium = globalMedium();
  if (state.kind == RayKind::primary) {  // as tpict and capict compute it
    Components split;
    PrimaryMedium medium;
    Split s{&split};
    s.medium = &medium;
    const Result r = traceRay(ray, path, sampler, &s);
    applyPrimaryMedium(medium, split, nullptr, true);
    return {split.total(), r.distance};
  }
  const Result r = traceRay(ray, path, sampler, nullptr);
  return {r.color, r.distance};
}

Components RayEngine::traceComponents(const Ray& ray, Sampler& sampler, double* distance) const {
  Components split;
  PrimaryMedium medium;
  Split s{&split};
  s.medium = &medium;
  const Result r = traceRay(ray, primaryPath(0.0, globalMedium()), sampler, &s);
  applyPrimaryMedium(medium, split, nullptr, true);
  if (distance) *distance = r.distance;
  return split;
}

std::optional<PrimaryHit> RayEngine::tracePrimary(const Ray& ray, const Sampler& sampler) const {
  PrimaryHit first{ray, SurfaceHit{}, sampler, 0.0, Medium{}, ScatterSources{}, PrimaryMedium{}, 1.0, {}};
  bool captured = false;
  Components unused;
  Split s{&unused, nullptr, 0, &first, &captured};
  s.medium = &first.segments;
  Sampler scratch = sampler;  // pass-throughs draw nothing; kept apart anyway
  traceRay(ray, primaryPath(0.0, globalMedium()), scratch, &s);
  if (!captured) return std::nullopt;
  return first;
}

ComponentSample RayEngine::shadeComponents(const PrimaryHit& first, ComponentMask mask) const {
  ComponentSample out;
  const Split s{&out.radiance, &out.coefficient, mask & kAllComponents, nullptr, nullptr, &out.variance};
  Sampler sampler = first.sampler;
  Path path = primaryPath(first.travelled, first.medium);
  path.medium.sources = first.scatter.count > 0 ? &first.scatter : nullptr;
  path.weight = first.weight;
  path.clip = first.clip;
  Result r = shadeHit(first.ray, first.hit, path, sampler, &s);
  // The first hit's own segment, in place, as traceRay() does it (with the
  // medium its shader may have said it came through), then the segments
  // before it that tracePrimary() recorded.
  PrimaryMedium own;
  Split in_place = s;
  in_place.medium = &own;
  Sampler at_start = first.sampler;
  participate(r, first.ray, first.hit.t, path, at_start, &in_place);
  applyPrimaryMedium(first.segments, out.radiance, &out.coefficient, s.wants(ComponentId::direct));
  out.coefficient[static_cast<std::size_t>(ComponentId::direct)] = {1.f, 1.f, 1.f};
  return out;
}

RayEngine::Result RayEngine::traceRay(const Ray& ray, const Path& path, Sampler& sampler, const Split* split) const {
  ray_count_.add();
  // The segment's extinction and in-scattering once what lies behind it is
  // known (rayparticipate()); a primary segment draws from its stream as it
  // was here.
  Sampler at_start = split && split->medium ? sampler : Sampler(0, 0);
  // The weight a first hit is reached with (a mist lowers it), as the ray
  // arrives at it: a mixture's sides shade with shares of it.
  if (split && split->capture) split->capture->weight = path.weight;
  Result r;
  double length = kHuge;
  if (const auto hit = intersect_(ray)) {
    r = shadeHit(ray, *hit, path, sampler, split);
    length = hit->t;
  } else if (!std::isfinite(ray.tmax)) {
    r = escape(ray, path, sampler, split);  // an absorbing medium leaves nothing of a distant source
  }  // else stopped by the aft clipping plane (-va): black, not the sky
  if (path.medium.present() || r.sets_extinction || r.participated || (split && split->medium))
    participate(r, ray, length, path, split && split->medium ? at_start : sampler, split);
  return r;
}

RayEngine::Result RayEngine::shadeHit(const Ray& ray, const SurfaceHit& hit, const Path& arriving, Sampler& sampler,
                                      const Split* split) const {
  const std::int32_t modifier = shadingModifier(hit);
  // A surface of a modifier some antimatter cuts: its transmitted children
  // count the crossing, and a ray that ignores it passes straight through
  // (raycont()).
  const Path* noted = &arriving;
  Path counted;
  if (const int slot = materials_.clipSlot(modifier); slot >= 0) {
    counted = arriving;
    counted.clip.noteHit(slot, hit.rod(ray) > 0);
    noted = &counted;
    if (counted.clip.ignores(slot)) return passThrough(ray, hit, counted, sampler, split);
  }
  const Path& path = *noted;
  if (modifier == parser::kVoid) return passThrough(ray, hit, path, sampler, split);
  const std::int32_t material = patterns_.entry(modifier).material;
  if (material == parser::kVoid) return passThrough(ray, hit, path, sampler, split);
  // A mesh's interpolated normals perturb the surface before any texture.
  return shadeMaterial(modifier, ray, hit, path, sampler, split, PatternState{{1.f, 1.f, 1.f}, hit.perturbation});
}

std::int32_t RayEngine::shadingModifier(const SurfaceHit& hit) const {
  return hit.modifier >= 0 ? hit.modifier : scene_.objects()[static_cast<std::size_t>(hit.object)].modifier;
}

RayEngine::Result RayEngine::shadeMaterial(std::int32_t entry, const Ray& ray, const SurfaceHit& hit,
                                           const Path& path, Sampler& sampler, const Split* split,
                                           const PatternState& incoming) const {
  const Patterns::Entry& e = patterns_.entry(entry);
  PatternState state = incoming;
  if (e.before_count > 0) patterns_.applyBefore(e, patternHit(ray, hit, path), state);
  if (e.material == parser::kVoid) return passThrough(ray, hit, path, sampler, split);
  if (const Patterns::Mixture* mix = patterns_.mixture(e.material))
    return shadeMixture(*mix, state, ray, hit, path, sampler, split);
  const MaterialParams& params = materials_[static_cast<std::size_t>(e.material)];
  // -i (Radiance's raytirrad()): view rays, and rays passed straight on from
  // them, measure irradiance. Checked here, where every material is reached
  // (an object's, a mixture's, an illum's or mirror's alternate, what
  // antimatter shows inside), as rpict checks it in rayshade(): transparent
  // materials and BSDF proxies are passed through, light sources and
  // antimatter keep their own shading, and every other material becomes a
  // Lambertian of reflectance pi, so that its radiance is the irradiance.
  if (options_.irradiance && !(path.ancestry & ~(bit(RayKind::primary) | bit(RayKind::trans)))) {
    if (isTransparent(params) || isBsdfProxy(params)) return passThrough(ray, hit, path, sampler, split);
    if (!std::holds_alternative<EmitterMaterial>(params) && !std::holds_alternative<AntimatterMaterial>(params) &&
        !std::holds_alternative<std::monostate>(params)) {
      static constexpr auto kPiF = static_cast<float>(kPi);
      static constexpr NormalMaterial kLambertian{{kPiF, kPiF, kPiF}, 0, 0, 0, 0, false, false};
      // Radiance sets the pattern colour to white but keeps the normal's
      // perturbation (a texture's, or a mesh's interpolated normals).
      return shadeNormal(kLambertian, Texturing{nullptr, PatternState{{1.f, 1.f, 1.f}, state.perturbation}}, ray,
                         hit, path, sampler, split);
    }
  }
  const Texturing tx{&e, state};
  return std::visit(
      [&](const auto& m) -> Result {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, NormalMaterial>) return shadeNormal(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, GlassMaterial>) return shadeGlass(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, MirrorMaterial>) return shadeMirror(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, EmitterMaterial>) return shadeEmitter(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, FunctionMaterial>) return shadeFunction(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, BrtdfMaterial>) return shadeBrtdf(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, AnisoMaterial>) return shadeAniso(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, AshikMaterial>) return shadeAshik(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, WgmdMaterial>) return shadeWgmd(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, MistMaterial>) return shadeMist(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, DielectricMaterial>)
          return shadeDielectric(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, AntimatterMaterial>) return shadeAntimatter(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, PrismMaterial>) return shadePrism(m, tx, ray, hit, path, sampler, split);
        else if constexpr (std::is_same_v<T, BsdfMaterial>) return shadeBsdf(m, tx, ray, hit, path, sampler, split);
        else return passThrough(ray, hit, path, sampler, split);  // not a material: Radiance's raytrans
      },
      params);
}

PatternHit RayEngine::patternHit(const Ray& ray, const SurfaceHit& hit, const Path& path) const {
  const bool shadow = path.ancestry & kShadowBits;
  return PatternHit{&ray, &hit, path.eye_distance, shadow ? path.eye_distance - path.shadow_origin : 0.0};
}

PatternState RayEngine::texture(const Texturing& tx, const Ray& ray, const SurfaceHit& hit, const Path& path) const {
  PatternState state = tx.before;
  if (tx.entry && tx.entry->after_count > 0) patterns_.applyAfter(*tx.entry, patternHit(ray, hit, path), state);
  return state;
}

// raymixture(): each side shaded with its share of the ray's weight, a side
// without a material letting the ray through, the results mixed. At a first
// hit each side fills a split of its own, mixed into the ray's.
RayEngine::Result RayEngine::shadeMixture(const Patterns::Mixture& mix, const PatternState& state, const Ray& ray,
                                          const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                          const Split* split) const {
  double coef = patterns_.mixtureCoefficient(mix, patternHit(ray, hit, path));
  if (!(coef >= 0)) return passThrough(ray, hit, path, sampler, split);  // compute error: no material
  coef = std::min(coef, 1.0);
  struct Side {
    Components radiance;
    std::array<rad::Color, kComponentCount> coefficient{};
    std::array<double, kComponentCount> variance{};
    Result result;
  };
  const auto shade_side = [&](std::int32_t entry, double share, Side& out) {
    Path p = path;
    p.weight *= share;
    Split own;
    const Split* s = nullptr;
    if (split) {
      own = *split;
      own.radiance = &out.radiance;
      own.coefficient = split->coefficient ? &out.coefficient : nullptr;
      own.variance = split->variance ? &out.variance : nullptr;
      s = &own;
    }
    out.result = entry == parser::kVoid ? passThrough(ray, hit, p, sampler, s)
                                        : shadeMaterial(entry, ray, hit, p, sampler, s, state);
  };
  Side fore, back;
  if (coef > kTiny) shade_side(mix.fore, coef, fore);
  if (coef < 1.0 - kTiny) shade_side(mix.back, 1.0 - coef, back);
  if (split) {
    for (std::size_t k = 0; k < kComponentCount; ++k) {
      split->radiance->radiance[k] += scaled(fore.radiance.radiance[k], coef) +
                                      scaled(back.radiance.radiance[k], 1.0 - coef);
      if (split->coefficient)
        (*split->coefficient)[k] += scaled(fore.coefficient[k], coef) + scaled(back.coefficient[k], 1.0 - coef);
      if (split->variance)
        (*split->variance)[k] += coef * coef * fore.variance[k] + (1 - coef) * (1 - coef) * back.variance[k];
    }
  }
  Result r;
  r.color = scaled(fore.result.color, coef) + scaled(back.result.color, 1.0 - coef);
  const double bf = coef * rad::brightness(fore.result.color), bb = (1 - coef) * rad::brightness(back.result.color);
  r.distance = coef <= kTiny ? back.result.distance : coef >= 1.0 - kTiny || bf > bb ? fore.result.distance
                                                                                     : back.result.distance;
  return r;
}

// raytrans(): the ray continues unchanged behind the surface, whatever the
// limits, and keeps its component split (it has not really hit anything).
RayEngine::Result RayEngine::passThrough(const Ray& ray, const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                         const Split* split) const {
  Path child = path;
  child.kind = RayKind::trans;
  child.ancestry |= bit(RayKind::trans);
  child.clip = path.clip.child(true);
  child.eye_distance += hit.t;
  Result r = traceRay(continuation(ray, hit, ray.dir_world), child, sampler, split);
  r.distance = std::min(kHuge, hit.t + r.distance);
  return r;
}

// A ray that left the scene sees the distant sources (scene-format.md §5.1).
RayEngine::Result RayEngine::escape(const Ray& ray, const Path& path, Sampler& sampler, const Split* split) const {
  if (split && split->capture) return {};  // no first hit: tracePrimary() gives nullopt
  const auto in_cone = [&](const LightSource& s) {
    return 2.0 * kPi * (1.0 - ray.dir_world.dot(s.location_world)) <= s.size;
  };
  int found = -1;
  if (path.aimed_source >= 0) {
    const LightSource& s = lights_.sources[static_cast<std::size_t>(path.aimed_source)];
    if ((s.flags & (kSrcDistant | kSrcVirtual)) == kSrcDistant && in_cone(s)) found = path.aimed_source;
  } else {
    int glow = -1, transparent_illum = -1;
    for (const std::int32_t i : lights_.distant) {
      const LightSource& s = lights_.sources[static_cast<std::size_t>(i)];
      if (!in_cone(s)) continue;
      if (s.flags & kSrcSkip) {
        if (glow < 0) glow = i;
        continue;
      }
      const auto& m = std::get<EmitterMaterial>(materials_[static_cast<std::size_t>(s.material)]);
      if (m.kind == EmitterKind::illum && m.alternate < 0) {
        if (transparent_illum < 0) transparent_illum = i;
        continue;
      }
      found = i;
      break;
    }
    if (found < 0) {
      // An ambient or specular sample through a window-like illum would count
      // the light twice (the illum is a source in the direct calculation).
      if (transparent_illum >= 0 && (path.ancestry & (kAmbientBits | kSpecularBits))) return {};
      found = glow;
    }
  }
  if (found < 0) return {};
  const LightSource& s = lights_.sources[static_cast<std::size_t>(found)];
  SurfaceHit hit;
  hit.t = kHuge;
  hit.point_world = ray.origin_world + kHuge * ray.dir_world;
  hit.normal_world = -ray.dir_world;
  hit.object = s.object;
  Result r = shadeMaterial(scene_.objects()[static_cast<std::size_t>(s.object)].modifier, ray, hit, path, sampler,
                           split);
  r.distance = kHuge;
  return r;
}

std::optional<RayEngine::SpecularChild> RayEngine::specularChild(ComponentId id, RayKind kind, rad::Color coef,
                                                                 const Ray& child_ray, const SurfaceHit& hit,
                                                                 const Path& path, Sampler& sampler,
                                                                 const Split* split, Accum& acc,
                                                                 const Medium* child_medium) const {
  noteCoefficient(split, id, coef);
  Path child;
  if (!computes(split, id) || !spawn(path, hit.t, kind, &coef, child, sampler)) return std::nullopt;
  routeNoise(split, id, child);
  if (child_medium) child.medium = *child_medium;
  SpecularChild out{traceRay(child_ray, child, sampler, nullptr), {}};
  out.added = mul(out.traced.color, coef);
  acc.add(id, out.added);
  return out;
}

bool RayEngine::spawn(const Path& parent, double parent_t, RayKind kind, rad::Color* coef, Path& child,
                      Sampler& sampler) const {
  const double rw = coef ? std::min(1.0, maxChannel(*coef)) : 1.0;
  child = parent;
  child.kind = kind;
  child.ancestry |= bit(kind);
  child.weight = parent.weight * rw;
  child.eye_distance = parent.eye_distance + parent_t;
  // The medium the parent crossed lowers the child's weight (rayorigin()'s
  // estimate, on the least extinguished channel).
  child.weight *= weightAfter(parent.medium, parent_t);
  child.clip = parent.clip.child(!(bit(kind) & kReflectedBits));
  if (bit(kind) & kReflectedBits) {
    ++child.level;
    child.aimed_source = -1;
  }
  if (child.weight <= 0) return false;
  if (child.ancestry & kShadowBits) return true;  // shadow rays ignore the limits
  const int lr = options_.max_reflections;
  const double lw = options_.min_weight;
  if (lr <= 0 && coef) {  // Russian roulette
    if (lr < 0 && child.level > -lr) return false;
    if (child.weight >= lw) return true;
    if (sampler.next1D() > child.weight / lw) return false;
    *coef = scaled(*coef, lw / child.weight);  // the survivor carries the lost ones' share
    child.weight = lw;
    return true;
  }
  return child.weight >= lw && child.level <= std::abs(lr);
}

// multambient(): `coef` times the indirect light at the hit. Sample rays are
// rayorigin()'s RAMBIENT/TAMBIENT children of the arriving ray: weight and
// -lr/-lw/roulette from spawn(), ambient depth + 1 handed to every
// descendant, and the ancestry bit that makes light sources black to them
// (the direct calculation already counted those).
rad::Color RayEngine::ambient(const rad::Color& coef, const SurfaceHit& hit, const Vec3& surface_normal_world,
                              const Vec3& shading_normal_world, const Path& path, Sampler& sampler,
                              double* noise_sink) const {
  if (!ambient_) return mul(coef, options_.ambient_value);
  AmbientQuery q;
  q.point_world = hit.point_world;
  q.surface_normal_world = surface_normal_world;
  q.shading_normal_world = shading_normal_world;
  q.coefficient = coef;
  q.ray_weight = path.weight;
  q.ambient_depth = path.ambient_depth;
  if (!ambient_excluded_.empty()) {
    const std::int32_t mod = shadingModifier(hit);
    q.excluded = mod >= 0 && ambient_excluded_[static_cast<std::size_t>(mod)];
  }
  // Captures by reference: lives on the stack for the call, no allocation.
  const auto trace_sample = [&](const AmbientSampleRay& s) -> AmbientSampleResult {
    rad::Color c = s.coefficient;
    Path child;
    if (!spawn(path, hit.t, s.transmitted ? RayKind::tambient : RayKind::rambient, &c, child, sampler)) return {};
    child.ambient_depth = s.ambient_depth;
    const Result r = traceRay(s.ray, child, sampler, nullptr);
    AmbientSampleResult out{r.color, r.distance, true};
    // A roulette survivor's coefficient was raised: the estimate needs the
    // same boost (the calculator does not apply the coefficient itself).
    const double before = maxChannel(s.coefficient);
    if (before > 0) {
      const double boost = maxChannel(c) / before;
      if (boost != 1.0) out.radiance = scaled(out.radiance, boost);
    }
    return out;
  };
  // Deeper estimates' noise is already in the spread of the samples above
  // them: only the top one of a path counts.
  const bool wants_noise = noise_sink && path.ambient_depth == 0;
  double variance = 0.0;
  // The leak guard's wall test: any surface at all, as Radiance's localhit.
  const auto wall_between = [&](const Vec3& origin, const Vec3& dir, double length) {
    return intersect_(Ray{origin, dir, 0.0, length}).has_value();
  };
  const LeakTestFn leak_test(wall_between);
  const rad::Color value =
      ambient_->ambient(q, sampler, trace_sample, wants_noise ? &variance : nullptr, &leak_test);
  if (wants_noise && variance > 0.0) {
    const double scale = path.weight * rad::brightness(coef);
    *noise_sink += scale * scale * variance;
  }
  return mul(coef, value);
}


}  // namespace engine
