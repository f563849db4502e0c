#pragma once
// What the parts of RayEngine (ray_tree.cpp, direct.cpp, normal_material.cpp,
// glass.cpp, mirror.cpp, emitter.cpp) share: ray-kind bits, colour helpers,
// the accumulator of a shaded hit and the rules of a primary ray's component
// split. Private to engine/shading/.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/shading/shade.h"

namespace engine::shade_detail {

// Ray kinds as bits of an ancestry mask (Radiance's crtype).
constexpr std::uint16_t bit(RayKind k) { return static_cast<std::uint16_t>(1u << static_cast<unsigned>(k)); }
inline constexpr std::uint16_t kShadowBits = bit(RayKind::rshadow) | bit(RayKind::tshadow);
inline constexpr std::uint16_t kAmbientBits = bit(RayKind::rambient) | bit(RayKind::tambient);
inline constexpr std::uint16_t kSpecularBits = bit(RayKind::rspecular) | bit(RayKind::tspecular);
inline constexpr std::uint16_t kReflectedBits =
    bit(RayKind::rshadow) | bit(RayKind::reflected) | bit(RayKind::rambient) | bit(RayKind::rspecular);

inline rad::Color mul(const rad::Color& a, const rad::Color& b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
inline rad::Color scaled(const rad::Color& a, double s) {
  return {static_cast<float>(a[0] * s), static_cast<float>(a[1] * s), static_cast<float>(a[2] * s)};
}
inline double maxChannel(const rad::Color& c) { return std::max({c[0], c[1], c[2]}); }
inline double meanChannel(const rad::Color& c) { return (double{c[0]} + c[1] + c[2]) / 3.0; }
inline rad::Color grey(double v) {
  const auto f = static_cast<float>(v);
  return {f, f, f};
}

inline Ray rayFrom(const Vec3& origin, const Vec3& dir) {
  Ray r;
  r.origin_world = origin;
  r.dir_world = dir;
  return r;
}

// A transmitted ray goes on where `ray` stopped at `hit`, keeping what is
// left of its aft clipping distance (reflected rays start unclipped).
inline Ray continuation(const Ray& ray, const SurfaceHit& hit, const Vec3& dir) {
  Ray r = rayFrom(hit.point_world, dir);
  if (std::isfinite(ray.tmax)) r.tmax = std::max(0.0, ray.tmax - hit.t);
  return r;
}

// raynormal(): the normal plus a texture's perturbation, kept on the side
// of the surface the ray arrived at; returns its cosine with the ray.
inline double perturbedNormal(const Vec3& normal, double rod, const Vec3& perturbation, const Vec3& dir, Vec3& out) {
  out = normal + perturbation;
  const double length = out.norm();
  if (length == 0) {
    out = normal;
    return rod;
  }
  out /= length;
  double dot = -out.dot(dir);
  if ((dot > 0) != (rod > 0)) {
    out += 2.0 * dot * dir;
    dot = -dot;
  }
  return dot;
}

using Split = RayEngine::Split;
using Path = RayEngine::Path;

// Records a component's material coefficient at the first hit (summed when
// two parts, e.g. reflected and transmitted diffuse, share a component).
inline void noteCoefficient(const Split* split, ComponentId id, const rad::Color& c) {
  if (split && split->coefficient) (*split->coefficient)[static_cast<std::size_t>(id)] += c;
}

// Whether a component's work is to be done here: always below the first
// hit, only for masked components at it.
inline bool computes(const Split* split, ComponentId id) { return !split || split->wants(id); }

// The stream a component's work at this hit draws from: at a primary ray's
// first hit its own fork of the pixel's stream (which nothing else draws
// from), so that its value does not depend on which other components are
// computed; below the first hit, the ray's own stream.
inline Sampler& componentStream(const Split* split, ComponentId id, Sampler& sampler, Sampler& storage) {
  if (!split) return sampler;
  storage = sampler.fork(static_cast<std::uint32_t>(id));
  return storage;
}

// Where the Monte Carlo variance gathered for component `id` at this hit
// goes: at a first hit the component's slot, below it the path's own sink.
inline double* noiseSink(const Split* split, ComponentId id, const Path& path) {
  if (!split) return path.noise_sink;
  return split->variance ? &(*split->variance)[static_cast<std::size_t>(id)] : nullptr;
}

// At a first hit, the child rays of component `id` send the variance of what
// they gather to that component (below it they keep their parent's sink,
// copied by spawn()).
inline void routeNoise(const Split* split, ComponentId id, Path& child) {
  child.noise_sink = noiseSink(split, id, child);
}

// tracePrimary(): the first shaded hit is reached; record where it is and
// what path arrived there (shadeComponents() resumes from exactly this).
inline bool capture(const Split* split, const Ray& ray, const SurfaceHit& hit, const Path& path) {
  if (!split || !split->capture) return false;
  split->capture->ray = ray;
  split->capture->hit = hit;
  split->capture->travelled = path.eye_distance;
  split->capture->medium = path.medium;
  split->capture->scatter = path.medium.sources ? *path.medium.sources : ScatterSources{};
  split->capture->medium.sources = nullptr;
  split->capture->clip = path.clip;
  *split->captured = true;
  return true;
}

}  // namespace engine::shade_detail

namespace engine {

// What a shaded hit adds up: its total, and at a first hit each component's
// share of it.
struct RayEngine::Accum {
  rad::Color total;
  const Split* split = nullptr;
  void add(ComponentId id, const rad::Color& c) {
    total += c;
    if (split) split->radiance->radiance[static_cast<std::size_t>(id)] += c;
  }
};

}  // namespace engine
