// prism1 and prism2 (Radiance's m_direct.c): the redirections, the
// projections that make virtual sources of the light seen through a prism,
// and shading a ray that reaches one.
#include "engine/shading/prism.h"

#include <algorithm>
#include <cmath>

#include "engine/shading/light_source.h"
#include "engine/shading/shade_internal.h"

namespace engine {

using namespace shade_detail;

namespace {

// A direction from a function's coordinates to the world's (Radiance's
// multv3 by the forward transform; its scale does not matter, the
// directions are normalised or only compared).
Vec3 worldDirection(const FunctionTransform& xf, const Vec3& d) {
  if (xf.identity) return d;
  const auto& f = xf.forward.m;
  return {d[0] * f[0][0] + d[1] * f[1][0] + d[2] * f[2][0], d[0] * f[0][1] + d[1] * f[1][1] + d[2] * f[2][1],
          d[0] * f[0][2] + d[1] * f[1][2] + d[2] * f[2][2]};
}

// The coefficient and the (unnormalised, world) direction of redirection
// `index`, or false for a compute error.
bool evaluate(const PrismMaterial& m, int index, const Patterns& patterns, const PatternHit& at,
              const Vec3& source_dir_world, double& coefficient, Vec3& dir_world) {
  MaterialVariables v;
  v.source_direction_world = source_dir_world;
  const FunctionTransform xf = placedTransform(m.transform, *at.hit);
  Patterns::MaterialScope scope = patterns.materialScope(at, xf, m.args, v);
  const auto& e = m.redirections[static_cast<std::size_t>(index)];
  coefficient = scope.value(e[0]);
  Vec3 d(scope.value(e[1]), scope.value(e[2]), scope.value(e[3]));
  if (std::isnan(coefficient) || std::isnan(d[0]) || std::isnan(d[1]) || std::isnan(d[2])) return false;
  dir_world = worldDirection(xf, d);
  return true;
}

}  // namespace

std::optional<Redirection> redirect(const PrismMaterial& m, int index, const Patterns& patterns, const PatternHit& at,
                                    const Vec3& source_dir_world) {
  Redirection r;
  Vec3 d;
  if (!evaluate(m, index, patterns, at, source_dir_world, r.coefficient, d)) return std::nullopt;
  const double length = d.norm();
  if (length == 0) return std::nullopt;
  r.dir_world = d / length;
  return r;
}

std::optional<Projection> prismProjection(const PrismMaterial& m, int index, const Patterns& patterns,
                                          std::int32_t object, const ObjectShape& shape, const LightSource& s) {
  // The test ray: from the source through the middle of the prism.
  Vec3 centre;
  shape.maxDisk(centre);
  Ray tr;
  if (s.flags & kSrcDistant) {
    tr.dir_world = -s.location_world;
    tr.origin_world = centre - tr.dir_world;
  } else {
    tr.dir_world = centre - s.location_world;
    const double d = tr.dir_world.norm();
    if (d == 0) return std::nullopt;  // at the source
    tr.dir_world /= d;
    tr.origin_world = s.location_world;
  }
  const Vec3& nv = shape.normal_world;
  const double od = shape.plane_offset;
  const double old_dot = tr.dir_world.dot(nv);
  if (std::abs(old_dot) <= kTiny) return std::nullopt;  // the ray parallels the prism
  SurfaceHit hit;
  const auto t = shape.intersect(tr, &hit.normal_world);
  if (!t) return std::nullopt;
  hit.t = *t;
  hit.point_world = tr.origin_world + *t * tr.dir_world;
  hit.object = object;
  hit.flat = true;
  double coefficient = 0;
  Vec3 new_dir;
  if (!evaluate(m, index, patterns, PatternHit{&tr, &hit, 0.0, 0.0}, Vec3::Zero(), coefficient, new_dir))
    return std::nullopt;
  if (coefficient <= kTiny) return std::nullopt;  // insignificant
  const double new_dot = new_dir.dot(nv);
  if (std::abs(new_dot) <= kTiny) return std::nullopt;
  // The shear that keeps the prism's plane and takes the old direction to
  // the new one, and a reflection in the plane when the new one crosses back.
  const Vec3 h = new_dir / new_dot - tr.dir_world / old_dot;
  Projection p;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.linear[i][j] = (i == j ? 1.0 : 0.0) + nv[i] * h[j];
  p.offset = -od * h;
  if ((new_dot > 0) != (old_dot > 0)) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) p.linear[i][j] -= 2 * nv[i] * nv[j];
    p.offset += 2 * od * nv;
  }
  bool identity = p.offset.cwiseAbs().maxCoeff() <= kTiny;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) identity = identity && std::abs(p.linear[i][j] - (i == j ? 1.0 : 0.0)) <= kTiny;
  if (identity) return std::nullopt;
  return p;
}

// m_direct(): a shadow ray after another source is stopped; any other ray
// goes on in each redirection (a shadow ray after one of this prism's
// virtual sources only in the one that made it, aimed at its source),
// weighted by the coefficient. What it brings is `direct`, as the light of
// mirrors' virtual sources is.
RayEngine::Result RayEngine::shadePrism(const PrismMaterial& m, const Texturing& /*tx*/, const Ray& ray,
                                        const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                        const Split* split) const {
  const LightSource* aimed =
      path.aimed_source >= 0 ? &lights_.sources[static_cast<std::size_t>(path.aimed_source)] : nullptr;
  if (aimed && aimed->object != hit.object) return {rad::Color{}, hit.t};
  if (capture(split, ray, hit, path)) return {};
  Accum acc{{}, split};
  if (!computes(split, ComponentId::direct)) return {rad::Color{}, hit.t};
  Sampler storage = sampler;
  Sampler& stream = componentStream(split, ComponentId::direct, sampler, storage);
  Vec3 toward = Vec3::Zero();
  if (aimed) {
    const LightSource& target = lights_.sources[static_cast<std::size_t>(aimed->parent)];
    toward = (target.flags & kSrcDistant) ? target.location_world
                                          : (target.location_world - hit.point_world).normalized();
  }
  const PatternHit at = patternHit(ray, hit, path);
  double distance = 0;
  for (int k = 0; k < m.count; ++k) {
    if (aimed && aimed->projection != k) continue;
    const auto r = redirect(m, k, patterns_, at, toward);
    if (!r) continue;  // rpict warns of a compute error and adds nothing
    rad::Color coef = grey(r->coefficient);
    Path child;
    if (!spawn(path, hit.t, RayKind::trans, &coef, child, stream)) continue;
    routeNoise(split, ComponentId::direct, child);
    if (aimed) child.aimed_source = aimed->parent;
    const Result traced = traceRay(continuation(ray, hit, r->dir_world), child, stream, nullptr);
    acc.add(ComponentId::direct, mul(traced.color, coef));
    if (hit.flat) distance = traced.distance;
  }
  return {acc.total, std::min(kHuge, hit.t + distance)};
}

}  // namespace engine
