#include "engine/shading/light_source.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "engine/shading/prism.h"
#include "parser/error.h"

namespace engine {
namespace {

using parser::Type;
// Radiance's FHUGE stands for "no distance" (distant sources).
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Radius correction factors that make a square (flat, distant) or a box of
// sampling vectors (sphere) cover a circle of the same area (setflatss and
// sphsetsrc size their vectors for the area, so the trim must undo it).
constexpr double kFlatCircleCorrection = 1.12837917;  // 2/sqrt(pi)
constexpr double kSphereAxisFraction = 0.7236;
constexpr double kCylinderAxisFraction = 0.8559;

[[noreturn]] void fail(const parser::Scene& scene, const parser::Object& o, const std::string& what) {
  throw parser::SceneError(scene.place(o), std::string(parser::typeName(o.type)) + " '" +
                                               std::string(o.name) + "': " + what);
}

// Point-in-polygon by crossings, in the plane of the two axes in which the
// polygon's projection is largest.
bool insidePolygon(const std::vector<Vec3>& vertices, const Vec3& normal, const Vec3& p) {
  int drop = 0;
  if (std::abs(normal.y()) > std::abs(normal[drop])) drop = 1;
  if (std::abs(normal.z()) > std::abs(normal[drop])) drop = 2;
  const int a = (drop + 1) % 3, b = (drop + 2) % 3;
  bool inside = false;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec3& vi = vertices[i];
    const Vec3& vj = vertices[j];
    if ((vi[b] > p[b]) != (vj[b] > p[b])) {
      const double x = vj[a] + (p[b] - vj[b]) * (vi[a] - vj[a]) / (vi[b] - vj[b]);
      if (p[a] < x) inside = !inside;
    }
  }
  return inside;
}

Vec3 reflectPoint(const Vec3& p, const Vec3& n, double offset) { return p - 2.0 * (n.dot(p) - offset) * n; }
Vec3 reflectVector(const Vec3& v, const Vec3& n) { return v - 2.0 * n.dot(v) * n; }

// A source part in Radiance's fixed-point partition coordinates: the whole
// source spans [-kMaxSourceParts, kMaxSourceParts] per axis.
struct Part {
  std::array<int, 3> center;
  std::array<int, 3> size;
};
constexpr Part kWholeSource{{0, 0, 0}, {kMaxSourceParts, kMaxSourceParts, kMaxSourceParts}};

// flt_partit: halve the longer side until each part is small enough for its
// distance (d^2 >= du2 and dv2) or the part budget runs out.
void partitionFlat(const Vec3& point, Part part, const Vec3& center, Vec3 u, Vec3 v, double du2, double dv2,
                   int budget, Part* out, int& count) {
  const double d2 = (point - center).squaredNorm();
  if (budget < 2 || (d2 >= du2 && d2 >= dv2)) {
    out[count++] = part;
    return;
  }
  int axis;
  Vec3 half;
  if (du2 > dv2) {
    axis = 0, half = 0.5 * u, u = half, du2 *= 0.25;
  } else {
    axis = 1, half = 0.5 * v, v = half, dv2 *= 0.25;
  }
  part.size[axis] >>= 1;
  Part lower = part, upper = part;
  lower.center[axis] -= part.size[axis];
  upper.center[axis] += part.size[axis];
  partitionFlat(point, lower, center - half, u, v, du2, dv2, budget / 2, out, count);
  partitionFlat(point, upper, center + half, u, v, du2, dv2, budget / 2, out, count);
}

// cyl_partit: slices along the axis.
void partitionCylinder(const Vec3& point, Part part, const Vec3& center, const Vec3& axis, double d2_limit,
                       int budget, Part* out, int& count) {
  if (budget < 2 || (point - center).squaredNorm() >= d2_limit) {
    out[count++] = part;
    return;
  }
  const Vec3 half = 0.5 * axis;
  part.size[0] >>= 1;
  Part lower = part, upper = part;
  lower.center[0] -= part.size[0];
  upper.center[0] += part.size[0];
  partitionCylinder(point, lower, center - half, half, d2_limit * 0.25, budget / 2, out, count);
  partitionCylinder(point, upper, center + half, half, d2_limit * 0.25, budget / 2, out, count);
}

// The parts of source `s` seen from `point`; 0 when the point cannot see it.
int partition(const LightSource& s, const Vec3& point, double ray_weight, double size_ratio, Part* out) {
  int count = 0;
  if (size_ratio <= kTiny) {
    out[count++] = kWholeSource;
    return count;
  }
  if (s.flags & kSrcFlat) {
    if ((point - s.location_world).dot(s.normal_world) <= 0) return 0;  // behind the source
    const double d = 2.0 * ray_weight / size_ratio;
    const double du2 = d * d * s.axes_world[0].squaredNorm();
    const double dv2 = d * d * s.axes_world[1].squaredNorm();
    partitionFlat(point, kWholeSource, s.location_world, s.axes_world[0], s.axes_world[1], du2, dv2, kMaxSourceParts, out,
                  count);
    return count;
  }
  if (s.flags & kSrcCylinder) {
    const Vec3& axis = s.axes_world[0];
    const double radius2 = 1.365 * s.axes_world[1].squaredNorm();
    const Vec3 v = point - s.location_world;
    const double axis2 = axis.squaredNorm();
    const double along = v.dot(axis);
    const double centre2 = v.squaredNorm();
    const double perp2 = centre2 - along * along / axis2;
    if (perp2 <= radius2) return 0;  // inside the extended cylinder
    const double safe2 = axis2 * 4.0 * ray_weight * ray_weight / (size_ratio * size_ratio);
    if (perp2 <= 4.0 * radius2 || centre2 >= safe2) {
      out[count++] = kWholeSource;
      return count;
    }
    partitionCylinder(point, kWholeSource, s.location_world, axis, safe2, kMaxSourceParts, out, count);
    return count;
  }
  out[count++] = kWholeSource;
  return count;
}

void setFlatAxes(LightSource& s) {
  Vec3 u, v;
  orthonormalBasis(s.normal_world, u, v);
  s.axes_world[0] = 0.5 * std::sqrt(s.size) * u;
  s.axes_world[1] = s.normal_world.cross(s.axes_world[0]);
  s.axes_world[2] = Vec3::Zero();
}

double distanceToLine2(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const Vec3 ap = p - a;
  const double t = ap.dot(ab) / ab.squaredNorm();
  return (ap - t * ab).squaredNorm();
}

// A real source on `object` shaded by emitter `m`; sets geometry and flags.
LightSource makeSource(const parser::Scene& scene, const parser::Object& object, const ObjectShape& shape,
                       const EmitterMaterial& m) {
  LightSource s;
  switch (shape.kind) {
    case ObjectShape::Kind::polygon: {
      if (shape.area == 0) fail(scene, object, "zero source area");
      s.location_world = shape.center_world;
      if (!insidePolygon(shape.vertices_world, shape.normal_world, s.location_world))
        fail(scene, object, "cannot hit source center");
      s.flags |= kSrcFlat;
      s.normal_world = shape.normal_world;
      s.size = shape.area;
      for (const Vec3& v : shape.vertices_world)
        s.radius = std::max(s.radius, (v - s.location_world).norm());
      const auto& vs = shape.vertices_world;
      if (vs.size() == 4) {  // parallelogram: the half edges
        s.axes_world[0] = 0.5 * (vs[1] - vs[0]);
        s.axes_world[1] = 0.5 * (vs[3] - vs[0]);
      } else if (vs.size() == 3) {  // triangle: an inscribed square of the centre's nearest edge distance
        int nearest = 2;
        double dmin2 = distanceToLine2(s.location_world, vs[2], vs[0]);
        for (int i = 0; i < 2; ++i) {
          const double d2 = distanceToLine2(s.location_world, vs[i], vs[i + 1]);
          if (d2 < dmin2) nearest = i, dmin2 = d2;
        }
        const Vec3 edge = (vs[(nearest + 1) % 3] - vs[nearest]).normalized();
        s.axes_world[0] = std::sqrt(dmin2) * edge;
        s.axes_world[1] = s.normal_world.cross(s.axes_world[0]);
      } else {
        setFlatAxes(s);
      }
      break;
    }
    case ObjectShape::Kind::ring:
      if (shape.radius_outer <= kTiny) fail(scene, object, "illegal source radius");
      if (shape.radius_inner > 0) fail(scene, object, "cannot hit source center");
      s.flags |= kSrcFlat | kSrcCircular;
      s.location_world = shape.center_world;
      s.normal_world = shape.normal_world;
      s.radius = shape.radius_outer;
      s.size = kPi * s.radius * s.radius;
      setFlatAxes(s);
      break;
    case ObjectShape::Kind::sphere:
      if (shape.radius_outer <= kTiny) fail(scene, object, "illegal source radius");
      s.flags |= kSrcCircular;
      s.location_world = shape.center_world;
      s.radius = shape.radius_outer;
      s.size = kPi * s.radius * s.radius;
      for (int i = 0; i < 3; ++i) s.axes_world[i] = Vec3::Unit(i) * (kSphereAxisFraction * s.radius);
      break;
    case ObjectShape::Kind::cylinder: {
      if (shape.radius_outer <= kTiny) fail(scene, object, "illegal source radius");
      s.flags |= kSrcCylinder;
      const Vec3& axis = shape.normal_world;
      s.location_world = shape.center_world + 0.5 * shape.length * axis;
      s.radius = 0.5 * shape.length;
      s.size = 2.0 * shape.radius_outer * shape.length;
      s.axes_world[0] = 0.5 * shape.length * axis;
      Vec3 u, v;
      orthonormalBasis(axis, u, v);
      s.axes_world[2] = kCylinderAxisFraction * shape.radius_outer * u;
      s.axes_world[1] = s.axes_world[2].cross(axis);
      break;
    }
    case ObjectShape::Kind::distant: {
      const double half_angle = kPi / 180.0 / 2.0 * object.reals[3];
      if (half_angle <= kTiny) fail(scene, object, "zero size");
      s.flags |= kSrcDistant | kSrcCircular;
      s.location_world = shape.normal_world;
      s.size = 2.0 * kPi * (1.0 - std::cos(half_angle));
      s.radius = std::sqrt(s.size / kPi);
      s.normal_world = s.location_world;
      setFlatAxes(s);
      break;
    }
  }
  if (m.kind == EmitterKind::glow) {
    s.flags |= kSrcProximity;
    s.glow_radius = m.glow_radius;
    if (s.flags & kSrcDistant) s.flags |= kSrcSkip;  // a sky: only seen, never sampled
  } else if (m.kind == EmitterKind::spotlight && !(s.flags & kSrcDistant)) {
    s.flags |= kSrcSpot;
    s.spot_focal_length = m.spot_focal_length;
    if (s.flags & kSrcFlat) {
      // checkspot: a cone entirely behind a flat source can never be seen.
      const double d = m.spot_aim_world.dot(s.normal_world);
      const double d1 = 1.0 - m.spot_solid_angle / (2.0 * kPi);
      if (!(d > kTiny) && !(1.0 - kTiny - d * d < d1 * d1)) s.flags |= kSrcSkip;
    }
  }
  return s;
}

struct VirtualBuilder {
  LightSources& out;
  std::vector<std::int32_t> mirror_objects;  // object indices
  std::vector<std::int32_t> mirror_shapes;   // their shapes in out.shapes
  std::vector<const PrismMaterial*> prisms;  // per relay: its prism material, null for a mirror
  const Patterns* patterns = nullptr;
  static constexpr std::size_t kMaxVirtualSources = 4096;  // guards -dr with many facing mirrors

  // mir_proj's test: can the mirror see any part of the source?
  static bool facesMirror(const LightSource& s, const ObjectShape& mirror) {
    const Vec3& n = mirror.normal_world;
    const double offset = (s.flags & kSrcDistant) ? 0.0 : mirror.plane_offset;
    double corr = 1.0;
    if (s.flags & kSrcCircular) corr = (s.flags & (kSrcFlat | kSrcDistant)) ? kFlatCircleCorrection : 1.0 / kSphereAxisFraction;
    double front = n.dot(s.location_world);
    const int axes = (s.flags & (kSrcFlat | kSrcDistant)) ? 2 : 3;
    for (int i = 0; i < axes; ++i) front += corr * std::abs(n.dot(s.axes_world[i]));
    return front > offset + kTiny;
  }

  // getdisk() for a relay of a virtual source: the next mirror must be
  // reachable through the previous one.
  bool relayPossible(const LightSource& s, const ObjectShape& mirror) const {
    Vec3 disk_center;
    const double radius2 = mirror.maxDisk(disk_center);
    if (radius2 <= kTiny) return false;
    if (!(s.flags & kSrcVirtual)) return true;
    const ObjectShape& relay = out.shapes[static_cast<std::size_t>(s.shape)];
    double rd = relay.normal_world.dot(s.location_world);
    if (!(s.flags & kSrcDistant)) rd -= relay.plane_offset;
    const double d = relay.normal_world.dot(disk_center) - relay.plane_offset;
    if ((d > 0) != (rd > 0)) return true;
    if (d * d >= radius2) return false;
    const double cosine = relay.normal_world.dot(mirror.normal_world);
    return !(d * d >= radius2 * (1 - cosine * cosine));
  }

  // vproject() through prism k: a virtual source for each redirection that
  // projects the source (prism.h).
  void addPrismImages(std::int32_t source_index, std::size_t k, int relays_left) {
    for (int n = 0; n < prisms[k]->count; ++n) {
      const LightSource s = out.sources[static_cast<std::size_t>(source_index)];
      const ObjectShape& shape = out.shapes[static_cast<std::size_t>(mirror_shapes[k])];
      const auto p = prismProjection(*prisms[k], n, *patterns, mirror_objects[k], shape, s);
      if (!p || !relayPossible(s, shape)) continue;
      const Vec3 location = (s.flags & kSrcDistant) ? p->vector(s.location_world).normalized()
                                                    : p->point(s.location_world);
      if (s.flags & kSrcProximity) {
        if (s.flags & kSrcDistant) continue;
        Vec3 c;
        shape.maxDisk(c);
        if ((c - location).norm() > s.glow_radius) continue;
      }
      if (out.sources.size() >= kMaxVirtualSources) return;
      LightSource v = s;
      v.flags |= kSrcVirtual;
      v.parent = source_index;
      v.object = mirror_objects[k];
      v.shape = mirror_shapes[k];
      v.projection = static_cast<std::int8_t>(n);
      v.location_world = location;
      for (auto& axis : v.axes_world) axis = p->vector(axis);
      v.normal_world = p->vector(s.normal_world);
      if (v.normal_world.squaredNorm() > 0) v.normal_world.normalize();
      out.sources.push_back(v);
      addVirtuals(static_cast<std::int32_t>(out.sources.size() - 1), relays_left - 1);
    }
  }

  void addVirtuals(std::int32_t source_index, int relays_left) {
    if (relays_left <= 0) return;
    if (out.sources[static_cast<std::size_t>(source_index)].flags & kSrcSkip) return;
    for (std::size_t k = 0; k < mirror_objects.size(); ++k) {
      const LightSource s = out.sources[static_cast<std::size_t>(source_index)];
      if (s.object == mirror_objects[k]) continue;  // a mirror cannot image itself
      const ObjectShape& mirror = out.shapes[static_cast<std::size_t>(mirror_shapes[k])];
      if (prisms[k]) {
        addPrismImages(source_index, k, relays_left);
        if (out.sources.size() >= kMaxVirtualSources) return;
        continue;
      }
      if (!facesMirror(s, mirror) || !relayPossible(s, mirror)) continue;
      if ((s.flags & kSrcProximity)) {
        if (s.flags & kSrcDistant) continue;
        Vec3 c;
        mirror.maxDisk(c);
        if ((c - reflectPoint(s.location_world, mirror.normal_world, mirror.plane_offset)).norm() > s.glow_radius)
          continue;
      }
      if (out.sources.size() >= kMaxVirtualSources) return;
      LightSource v = s;
      v.flags |= kSrcVirtual;
      v.parent = source_index;
      v.object = mirror_objects[k];
      v.shape = mirror_shapes[k];
      const Vec3& n = mirror.normal_world;
      if (s.flags & kSrcDistant) {
        v.location_world = reflectVector(s.location_world, n).normalized();
      } else {
        v.location_world = reflectPoint(s.location_world, n, mirror.plane_offset);
      }
      for (auto& axis : v.axes_world) axis = reflectVector(axis, n);
      v.normal_world = reflectVector(s.normal_world, n);
      if (v.normal_world.squaredNorm() > 0) v.normal_world.normalize();
      out.sources.push_back(v);
      addVirtuals(static_cast<std::int32_t>(out.sources.size() - 1), relays_left - 1);
    }
  }
};

}  // namespace

std::optional<ObjectShape> makeShape(const parser::Object& o) {
  ObjectShape s;
  const auto& r = o.reals;
  switch (o.type) {
    case Type::polygon: {
      if (r.size() < 9 || r.size() % 3) return std::nullopt;
      for (std::size_t i = 0; i + 2 < r.size(); i += 3) s.vertices_world.emplace_back(r[i], r[i + 1], r[i + 2]);
      if (s.vertices_world.size() > 3 && (s.vertices_world.back() - s.vertices_world.front()).norm() <= kTiny)
        s.vertices_world.pop_back();
      Vec3 sum = Vec3::Zero();
      const Vec3& v0 = s.vertices_world[0];
      for (std::size_t i = 1; i + 1 < s.vertices_world.size(); ++i)
        sum += (s.vertices_world[i] - v0).cross(s.vertices_world[i + 1] - v0);
      s.area = 0.5 * sum.norm();
      if (s.area == 0) return s;  // degenerate: callers report it
      s.normal_world = sum.normalized();
      s.plane_offset = s.normal_world.dot(v0);
      s.center_world = Vec3::Zero();
      for (const Vec3& v : s.vertices_world) s.center_world += v;
      s.center_world /= static_cast<double>(s.vertices_world.size());
      s.kind = ObjectShape::Kind::polygon;
      return s;
    }
    case Type::ring: {
      if (r.size() != 8) return std::nullopt;
      s.kind = ObjectShape::Kind::ring;
      s.center_world = Vec3(r[0], r[1], r[2]);
      const Vec3 n(r[3], r[4], r[5]);
      if (n.norm() == 0) return std::nullopt;
      s.normal_world = n.normalized();
      s.plane_offset = s.normal_world.dot(s.center_world);
      s.radius_inner = std::min(r[6], r[7]);
      s.radius_outer = std::max(r[6], r[7]);
      s.area = kPi * (s.radius_outer * s.radius_outer - s.radius_inner * s.radius_inner);
      return s;
    }
    case Type::sphere:
    case Type::bubble:
      if (r.size() != 4) return std::nullopt;
      s.kind = ObjectShape::Kind::sphere;
      s.center_world = Vec3(r[0], r[1], r[2]);
      s.radius_outer = std::abs(r[3]);
      return s;
    case Type::cylinder:
    case Type::tube: {
      if (r.size() != 7) return std::nullopt;
      s.kind = ObjectShape::Kind::cylinder;
      s.center_world = Vec3(r[0], r[1], r[2]);
      const Vec3 axis = Vec3(r[3], r[4], r[5]) - s.center_world;
      s.length = axis.norm();
      if (s.length == 0) return std::nullopt;
      s.normal_world = axis / s.length;
      s.radius_outer = std::abs(r[6]);
      return s;
    }
    case Type::source: {
      if (r.size() != 4) return std::nullopt;
      s.kind = ObjectShape::Kind::distant;
      const Vec3 d(r[0], r[1], r[2]);
      if (d.norm() == 0) return std::nullopt;
      s.normal_world = d.normalized();
      return s;
    }
    default:
      return std::nullopt;
  }
}

std::optional<double> ObjectShape::intersect(const Ray& ray, Vec3* normal_out) const {
  const Vec3& o = ray.origin_world;
  const Vec3& d = ray.dir_world;
  switch (kind) {
    case Kind::polygon:
    case Kind::ring: {
      const double denom = normal_world.dot(d);
      if (std::abs(denom) < 1e-12) return std::nullopt;
      const double t = (plane_offset - normal_world.dot(o)) / denom;
      if (!(t > kTiny && t < ray.tmax)) return std::nullopt;
      const Vec3 p = o + t * d;
      if (kind == Kind::polygon) {
        if (!insidePolygon(vertices_world, normal_world, p)) return std::nullopt;
      } else {
        const double r2 = (p - center_world).squaredNorm();
        if (r2 < radius_inner * radius_inner || r2 > radius_outer * radius_outer) return std::nullopt;
      }
      if (normal_out) *normal_out = normal_world;
      return t;
    }
    case Kind::sphere: {
      const Vec3 oc = o - center_world;
      const double b = oc.dot(d);
      const double c = oc.squaredNorm() - radius_outer * radius_outer;
      const double disc = b * b - c;
      if (disc < 0) return std::nullopt;
      const double root = std::sqrt(disc);
      for (double t : {-b - root, -b + root}) {
        if (t > kTiny && t < ray.tmax) {
          if (normal_out) *normal_out = (o + t * d - center_world).normalized();
          return t;
        }
      }
      return std::nullopt;
    }
    case Kind::cylinder: {
      const Vec3& a = normal_world;
      const Vec3 oc = o - center_world;
      const Vec3 dp = d - d.dot(a) * a;
      const Vec3 op = oc - oc.dot(a) * a;
      const double qa = dp.squaredNorm();
      if (qa < 1e-18) return std::nullopt;
      const double qb = op.dot(dp);
      const double qc = op.squaredNorm() - radius_outer * radius_outer;
      const double disc = qb * qb - qa * qc;
      if (disc < 0) return std::nullopt;
      const double root = std::sqrt(disc);
      for (double t : {(-qb - root) / qa, (-qb + root) / qa}) {
        if (!(t > kTiny && t < ray.tmax)) continue;
        const Vec3 p = oc + t * d;
        const double along = p.dot(a);
        if (along < 0 || along > length) continue;
        if (normal_out) *normal_out = (p - along * a).normalized();
        return t;
      }
      return std::nullopt;
    }
    case Kind::distant:
      return std::nullopt;
  }
  return std::nullopt;
}

double ObjectShape::maxDisk(Vec3& center_out) const {
  switch (kind) {
    case Kind::polygon: {
      center_out = center_world;
      double r2 = 0;
      for (const Vec3& v : vertices_world) r2 = std::max(r2, (v - center_world).squaredNorm());
      return r2;
    }
    case Kind::ring:
      center_out = center_world;
      return radius_outer * radius_outer;
    default:
      center_out = center_world;
      return 0;
  }
}

LightSources buildLightSources(const parser::Scene& scene, const MaterialTable& materials,
                               const RenderOptions& options, const Patterns* patterns) {
  LightSources out;
  const auto& objects = scene.objects();
  std::vector<std::int32_t> mirrors;
  // The scene's own objects only: as in Radiance (marksources() stops at
  // nsceneobjs), what emits inside an instance glows but lights nothing.
  for (std::size_t i = 0; i < scene.sceneObjectCount(); ++i) {
    const parser::Object& o = objects[i];
    if ((!parser::isSurface(o.type) && o.type != Type::source) || o.material == parser::kVoid) continue;
    const MaterialParams& params = materials[static_cast<std::size_t>(o.material)];
    const bool relays = std::holds_alternative<MirrorMaterial>(params) ||
                        (patterns && std::holds_alternative<PrismMaterial>(params));
    if (relays && (o.type == Type::polygon || o.type == Type::ring)) {
      mirrors.push_back(static_cast<std::int32_t>(i));
      continue;
    }
    const auto* m = std::get_if<EmitterMaterial>(&params);
    if (!m) continue;
    if (!(m->radiance[0] > 1e-6f || m->radiance[1] > 1e-6f || m->radiance[2] > 1e-6f)) continue;
    if (m->kind == EmitterKind::glow && o.type != Type::source && m->glow_radius <= kTiny) continue;
    const bool can_emit = o.type == Type::polygon || o.type == Type::ring || o.type == Type::sphere ||
                          o.type == Type::cylinder || o.type == Type::source;
    std::optional<ObjectShape> shape = can_emit ? makeShape(o) : std::nullopt;
    if (!shape) fail(scene, o, "illegal material");
    LightSource s = makeSource(scene, o, *shape, *m);
    s.object = static_cast<std::int32_t>(i);
    s.material = o.material;
    s.shape = static_cast<std::int32_t>(out.shapes.size());
    out.shapes.push_back(std::move(*shape));
    if (s.flags & kSrcDistant) out.distant.push_back(static_cast<std::int32_t>(out.sources.size()));
    out.sources.push_back(s);
  }
  if (options.virtual_relays > 0 && !mirrors.empty() && !out.sources.empty()) {
    VirtualBuilder builder{out, {}, {}, {}, patterns};
    for (std::int32_t index : mirrors) {
      std::optional<ObjectShape> shape = makeShape(objects[static_cast<std::size_t>(index)]);
      if (!shape || shape->area == 0) continue;
      builder.prisms.push_back(std::get_if<PrismMaterial>(
          &materials[static_cast<std::size_t>(objects[static_cast<std::size_t>(index)].material)]));
      builder.mirror_objects.push_back(index);
      builder.mirror_shapes.push_back(static_cast<std::int32_t>(out.shapes.size()));
      out.shapes.push_back(std::move(*shape));
    }
    // Radiance adds the images of the last source first; the order only
    // changes which samples come first, never their sum.
    for (auto i = static_cast<std::int32_t>(out.sources.size()); i-- > 0;)
      builder.addVirtuals(i, options.virtual_relays);
  }
  return out;
}

int sampleSource(const LightSources& all, int index, const Vec3& point, double ray_weight,
                 const RenderOptions& options, const MaterialTable& materials, Sampler& sampler,
                 SourceSample* out) {
  const LightSource& s = all.sources[static_cast<std::size_t>(index)];
  if (s.flags & kSrcSkip) return 0;
  if ((s.flags & (kSrcProximity | kSrcDistant)) == kSrcProximity) {
    const double reach = s.glow_radius + s.radius;
    if ((point - s.location_world).squaredNorm() > reach * reach) return 0;
  }
  Part parts[kMaxSourceParts];  // uninitialised: partition() writes what it returns
  const int part_count = partition(s, point, ray_weight, options.source_subdivision, parts);
  const EmitterMaterial* spot = nullptr;
  if ((s.flags & kSrcSpot) && !(s.flags & kSrcVirtual))
    spot = std::get_if<EmitterMaterial>(&materials[static_cast<std::size_t>(s.material)]);
  const bool flat = s.flags & kSrcFlat;
  constexpr double kScale = 1.0 / kMaxSourceParts;
  int count = 0;
  for (int p = 0; p < part_count; ++p) {
    const Part& part = parts[p];
    std::array<double, 3> pos{0, 0, 0};
    if (options.source_jitter > kTiny) {
      const int dims = flat ? 2 : 3;
      for (int i = 0; i < dims; ++i)
        pos[static_cast<std::size_t>(i)] =
            options.source_jitter * (1.0 - 2.0 * sampler.next1D()) * part.size[static_cast<std::size_t>(i)] * kScale;
    }
    for (int i = 0; i < 3; ++i) pos[static_cast<std::size_t>(i)] += part.center[static_cast<std::size_t>(i)] * kScale;
    // Keep samples of round sources on the disk/ball, not on the square/box
    // of sampling vectors, or they would miss the source.
    if ((s.flags & kSrcCircular) && (part_count > 1 || options.source_jitter > 0.7)) {
      std::array<double, 3> trim{0, 0, 0};
      if (s.flags & (kSrcFlat | kSrcDistant)) {
        trim[0] = kFlatCircleCorrection * std::sqrt(1.0 - 0.5 * pos[1] * pos[1]);
        trim[1] = kFlatCircleCorrection * std::sqrt(1.0 - 0.5 * pos[0] * pos[0]);
      } else {
        const double sum2 = pos[0] * pos[0] + pos[1] * pos[1] + pos[2] * pos[2];
        const double max2 = std::max({pos[0] * pos[0], pos[1] * pos[1], pos[2] * pos[2]});
        const double f = sum2 > kTiny * kTiny ? std::sqrt(max2 / sum2) / kSphereAxisFraction : 0.0;
        trim = {f, f, f};
      }
      for (int i = 0; i < 3; ++i) pos[static_cast<std::size_t>(i)] *= trim[static_cast<std::size_t>(i)];
    }
    Vec3 dir = s.location_world + pos[0] * s.axes_world[0] + pos[1] * s.axes_world[1] + pos[2] * s.axes_world[2];
    if (!(s.flags & kSrcDistant)) dir -= point;
    double distance = dir.norm();
    if (distance == 0) continue;  // at the source
    dir /= distance;
    double omega;
    if (flat) {
      omega = -s.normal_world.dot(dir) * part.size[0] * part.size[1] * kScale * kScale;
    } else if (s.flags & kSrcCylinder) {
      const double along = dir.dot(s.axes_world[0]);
      omega = std::sqrt(std::max(0.0, 1.0 - along * along / s.axes_world[0].squaredNorm())) * part.size[0] * kScale;
    } else {
      omega = part.size[0] * part.size[1] * static_cast<double>(part.size[2]) * kScale * kScale * kScale;
    }
    if (s.flags & kSrcDistant) {
      out[count++] = {dir, omega * s.size, kInfinity};
      continue;
    }
    if (omega <= 1e-4) continue;  // seen edge-on or from behind
    omega *= s.size / (distance * distance);
    if ((s.flags & kSrcProximity) && distance > s.glow_radius) continue;
    if (s.flags & kSrcSpot) {
      if (spot && outsideSpot(*spot, -dir)) continue;
      // The cone's apex is behind the source: its solid angle is the one
      // seen from the focus.
      omega *= distance * distance;
      const double from_focus = distance + s.spot_focal_length;
      omega /= from_focus * from_focus;
    }
    out[count++] = {dir, omega, distance};
  }
  return count;
}

}  // namespace engine
