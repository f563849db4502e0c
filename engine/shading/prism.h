#pragma once
// prism1 and prism2 (Radiance's m_direct.c): surfaces that redirect light
// by functions. Each of a prism's one or two redirections is a coefficient
// and a direction, expressions of the ray variables and of DxA DyA DzA (the
// direction to the light source a shadow ray is after, 0 otherwise). A ray
// that reaches a prism goes on in each redirected direction, weighted by the
// coefficient; with -dr, a light source seen through a prism is a virtual
// source, the real one moved by the projection that takes the ray from it
// through the prism's centre to the redirected ray (a shear, and a mirror
// image when the direction crosses back over the prism's plane).
#include <array>
#include <optional>

#include "engine/ray.h"
#include "engine/shading/material.h"
#include "engine/shading/pattern.h"

namespace engine {

struct ObjectShape;
struct LightSource;

// One redirection at a hit: its coefficient and unit world direction.
struct Redirection {
  double coefficient = 0;
  Vec3 dir_world{0, 0, 0};
};

// Redirection `index` (0 or 1) of `m` at `at`, with `source_dir_world` the
// unit direction to the targeted source (zero when none). std::nullopt for
// Radiance's "compute error" (not a number, or a zero direction).
std::optional<Redirection> redirect(const PrismMaterial& m, int index, const Patterns& patterns, const PatternHit& at,
                                    const Vec3& source_dir_world);

// Radiance's projection matrices, row vectors: p' = p * linear + offset.
struct Projection {
  std::array<std::array<double, 3>, 3> linear{};
  Vec3 offset{0, 0, 0};
  Vec3 point(const Vec3& p) const { return vector(p) + offset; }
  Vec3 vector(const Vec3& v) const {
    return {v[0] * linear[0][0] + v[1] * linear[1][0] + v[2] * linear[2][0],
            v[0] * linear[0][1] + v[1] * linear[1][1] + v[2] * linear[2][1],
            v[0] * linear[0][2] + v[1] * linear[1][2] + v[2] * linear[2][2]};
  }
};

// dir_proj(): the projection through redirection `index` of prism `object`
// (flat, `shape`) of source `s`, evaluated on the ray from the source to the
// prism's centre; std::nullopt when there is none (the ray parallels the
// prism or misses it, the coefficient is negligible, the new direction
// parallels it, a compute error, or the projection changes nothing).
std::optional<Projection> prismProjection(const PrismMaterial& m, int index, const Patterns& patterns,
                                          std::int32_t object, const ObjectShape& shape, const LightSource& s);

}  // namespace engine
