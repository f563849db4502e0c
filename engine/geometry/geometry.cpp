#include "engine/geometry/geometry.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "engine/geometry/instance_geometry.h"
#include "engine/geometry/mesh_geometry.h"
#include "engine/geometry/shapes.h"
#include "engine/geometry/triangulate.h"
#include "parser/error.h"

#include <tbb/parallel_for.h>

namespace engine {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Radiance's VERTEPS: allowed relative deviation of a polygon vertex from the plane.
constexpr double kVertexEps = 1e-5;

// Precedence of an object's material in a coincident-hit tie (Radiance's
// rayreject): no material < transparent < opaque.
enum class TieRank : std::uint8_t { none = 0, transparent = 1, opaque = 2 };

struct TieKey {
  TieRank rank = TieRank::none;
  std::int32_t modifier = parser::kVoid;
};

// Radiance's istransp(): the materials a coincident opaque surface beats.
bool isTransparent(parser::Type t) {
  using parser::Type;
  switch (t) {
    case Type::trans: case Type::trans2: case Type::dielectric: case Type::interface:
    case Type::mist: case Type::glass: case Type::aBSDF:
      return true;
    default:
      return false;
  }
}

// Float bounds that contain the double ones after rounding.
float floatDown(double x) { return std::nextafter(static_cast<float>(x), -std::numeric_limits<float>::infinity()); }
float floatUp(double x) { return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity()); }

}  // namespace

// One Embree user geometry's primitives of one shape type, with their float
// boxes: each exact box rounded outwards when the shape is added, padded once
// the scene's size is known, handed to Embree by the bounds callback and
// freed once Embree has built its tree (32 bytes a primitive, only while
// building).
template <class Shape>
struct ShapeSet {
  std::vector<Shape> shapes;
  std::vector<RTCBounds> bounds;
};

// The built geometry (SceneGeometry::Impl is this; a namespace-level type so
// the helpers below can name it). Each instanced octree's own surfaces are
// one too, in `octrees`, with an Embree scene that its placements share.
struct GeometryData {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ShapeSet<FlatTriangle> triangles;
  ShapeSet<Sphere> spheres;
  ShapeSet<Cone> cones;
  ShapeSet<Ring> rings;
  ShapeSet<MeshFacet> mesh_facets;
  MeshPlacements mesh_placements;
  unsigned mesh_geometry = RTC_INVALID_GEOMETRY_ID;
  std::vector<TieKey> tie;  // per scene object
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // exact bounds of the shapes (when `any`)
  bool any = false;
  Box padded_box{Vec3::Zero(), Vec3::Zero()};
  double size = 0.0;
  std::vector<std::int32_t> sources;
  std::vector<std::string> warnings;
  std::vector<std::unique_ptr<GeometryData>> octrees;
  std::vector<Placement> placements;
  std::vector<std::int32_t> placement_of_geometry;  // Embree geometry ID in `scene` -> placement, or -1
  // The coordinates the own materials of a mesh inside an instance see
  // (Radiance's rox: the mesh's transform, then the instance's): for
  // placement k whose objects keep their materials, mesh_frames from
  // mesh_frame_first[k], one per mesh object of its octree.
  std::vector<std::size_t> mesh_frame_first;
  std::vector<FunctionTransform> mesh_frames;

  GeometryData() = default;
  GeometryData(const GeometryData&) = delete;
  GeometryData& operator=(const GeometryData&) = delete;
  ~GeometryData() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

struct SceneGeometry::Impl : GeometryData {};

namespace {

// The per-call state of one query. Embree hands the callbacks our
// RTCIntersectContext pointer; it is this struct's first member. The double
// ray lives here, so Embree's float ray only steers the BVH traversal.
struct QueryContext {
  RTCIntersectContext rtc;
  const std::vector<TieKey>* tie = nullptr;
  const GeometryData* data = nullptr;
  Vec3 o, d;           // the ray, double precision
  double t_lo = 0.0;   // hits must lie beyond this (kTiny or the ray's tmin)
  double t_max = kInf; // ... and before this
  double eps = kTiny;  // tie window
  double shift = 0.0;  // Embree's ray starts at o + shift d (at the scene box)
  // The best hit so far.
  double t = kInf;
  Vec3 n = Vec3::Zero();
  std::int32_t object = -1;
  std::int32_t placement = -1;  // the instance placement the best hit is in, -1 for the scene's own
  bool flat = false;
  // The ray in the coordinates of the placement Embree last entered.
  unsigned local_instance = RTC_INVALID_GEOMETRY_ID;
  std::int32_t local_placement = -1;
  LocalRay local;

  // The ray as the surfaces under Embree instance `inst` see it (null for the
  // scene's own surfaces), made once per instance entered.
  const LocalRay* localRay(unsigned inst) {
    if (inst == RTC_INVALID_GEOMETRY_ID) return nullptr;
    if (inst != local_instance) {
      local_instance = inst;
      local_placement = data->placement_of_geometry[inst];
      local = toLocal(data->placements[static_cast<std::size_t>(local_placement)].transform, o, d);
    }
    return &local;
  }

  // Radiance's rayreject, inverted: whether the candidate replaces the best.
  bool offer(const ShapeHit& h, std::int32_t obj, bool is_flat, std::int32_t in_placement) {
    bool take;
    if (object < 0 || h.t < t - eps) {
      take = true;
    } else if (obj == object && in_placement == placement) {
      take = false;  // the same surface again (a shared triangle edge)
    } else {
      const TieKey& a = (*tie)[static_cast<std::size_t>(obj)];
      const TieKey& b = (*tie)[static_cast<std::size_t>(object)];
      const bool front_new = -d.dot(h.normal_world) > 0.0, front_old = -d.dot(n) > 0.0;
      if (a.rank != b.rank) take = a.rank > b.rank;
      else if (front_new != front_old) take = front_new;
      // Later modifier wins (Radiance); for the same modifier the later
      // object, so the answer does not depend on the traversal order.
      else if (a.modifier != b.modifier) take = a.modifier > b.modifier;
      else if (obj != object) take = obj > object;
      else take = in_placement > placement;  // one object in two placements
    }
    if (!take) return false;
    t = h.t;
    n = h.normal_world;
    object = obj;
    placement = in_placement;
    flat = is_flat;
    return true;
  }

  // Embree's tfar for a double distance: a little beyond it, so float
  // round-off in the traversal never culls a box that holds a valid hit.
  float embreeFar(double t_world) const {
    if (!std::isfinite(t_world)) return std::numeric_limits<float>::infinity();
    return floatUp((t_world - shift) * (1.0 + 1e-6) + 1e-6 * eps);
  }
};
// The callbacks turn Embree's context pointer back into ours.
static_assert(std::is_standard_layout_v<QueryContext> && offsetof(QueryContext, rtc) == 0);

template <class Shape>
void boundsCallback(const RTCBoundsFunctionArguments* args) {
  const auto& set = *static_cast<const ShapeSet<Shape>*>(args->geometryUserPtr);
  *args->bounds_o = set.bounds[args->primID];
}

template <class Shape, bool kFlat>
void intersectCallback(const RTCIntersectFunctionNArguments* args) {
  if (!args->valid[0]) return;
  auto& ctx = *reinterpret_cast<QueryContext*>(args->context);
  const auto& set = *static_cast<const ShapeSet<Shape>*>(args->geometryUserPtr);
  const Shape& shape = set.shapes[args->primID];
  ShapeHit h;
  // Candidates up to eps beyond the best hit still count: coincident hits.
  const double t_hi = std::min(ctx.t_max, ctx.t + ctx.eps);
  if (const LocalRay* local = ctx.localRay(args->context->instID[0])) {
    // Inside an instance: tested in the octree's coordinates, the hit
    // brought back (o_instance()'s distance scale and normal transform).
    const double k = local->scale;
    if (!intersect(shape, local->origin, local->dir, ctx.t_lo * k, t_hi * k, h)) return;
    const Placement& p = ctx.data->placements[static_cast<std::size_t>(ctx.local_placement)];
    h.t /= k;
    h.normal_world = normalToWorld(p.transform, h.normal_world);
    if (!ctx.offer(h, p.shading_object >= 0 ? p.shading_object : shape.object, kFlat, ctx.local_placement)) return;
  } else {
    if (!intersect(shape, ctx.o, ctx.d, ctx.t_lo, t_hi, h)) return;
    if (!ctx.offer(h, shape.object, kFlat, -1)) return;
  }
  auto* rayhit = reinterpret_cast<RTCRayHit*>(args->rayhit);  // N == 1 for rtcIntersect1
  rayhit->ray.tfar = ctx.embreeFar(std::min(ctx.t_max, ctx.t + ctx.eps));
  rayhit->hit.geomID = args->geomID;
  rayhit->hit.primID = args->primID;
}

template <class Shape>
void occludedCallback(const RTCOccludedFunctionNArguments* args) {
  if (!args->valid[0]) return;
  auto& ctx = *reinterpret_cast<QueryContext*>(args->context);
  const auto& set = *static_cast<const ShapeSet<Shape>*>(args->geometryUserPtr);
  ShapeHit h;
  if (const LocalRay* local = ctx.localRay(args->context->instID[0])) {
    const double k = local->scale;
    if (!intersect(set.shapes[args->primID], local->origin, local->dir, ctx.t_lo * k, ctx.t_max * k, h)) return;
  } else if (!intersect(set.shapes[args->primID], ctx.o, ctx.d, ctx.t_lo, ctx.t_max, h)) {
    return;
  }
  reinterpret_cast<RTCRay*>(args->ray)->tfar = -std::numeric_limits<float>::infinity();  // Embree's "occluded"
}

// Returns the geometry's ID (RTC_INVALID_GEOMETRY_ID when the set is empty).
template <class Shape, bool kFlat>
unsigned attach(RTCDevice device, RTCScene scene, ShapeSet<Shape>& set, const Vec3& pad) {
  if (set.shapes.empty()) return RTC_INVALID_GEOMETRY_ID;
  for (RTCBounds& b : set.bounds)
    b = RTCBounds{floatDown(b.lower_x - pad.x()), floatDown(b.lower_y - pad.y()), floatDown(b.lower_z - pad.z()), 0.0f,
                  floatUp(b.upper_x + pad.x()),   floatUp(b.upper_y + pad.y()),   floatUp(b.upper_z + pad.z()),   0.0f};
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(set.shapes.size()));
  rtcSetGeometryUserData(geom, &set);
  rtcSetGeometryBoundsFunction(geom, &boundsCallback<Shape>, nullptr);
  rtcSetGeometryIntersectFunction(geom, &intersectCallback<Shape, kFlat>);
  rtcSetGeometryOccludedFunction(geom, &occludedCallback<Shape>);
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  return id;
}

// What preparing a polygon found, for the messages the builder then gives in
// object order.
enum PolygonNote : std::uint8_t {
  kBadArguments = 1,  // not 3n reals, n >= 3
  kNoNormal = 2,      // zero area before triangulating
  kNonPlanar = 4,
  kNoTriangles = 8,   // zero area after triangulating
};

// The working memory of preparePolygon, kept from polygon to polygon.
struct PolygonScratch {
  std::vector<Vec3> vertices;
  std::vector<Vec2> flat;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  TriangulationScratch triangulation;
};

// The most triangles a polygon object can make (room reserved for it).
std::size_t maxTriangles(const parser::Object& o) {
  return o.type == parser::Type::polygon && o.reals.size() >= 9 ? o.reals.size() / 3 - 2 : 0;
}

// A polygon's triangles at `shapes` and their float boxes at `bounds` (at
// most maxTriangles(o)), with `lo`/`hi` grown to hold them (`any` set);
// returns how many, and what Radiance would say of it in `notes`. Touches
// nothing else, so polygons are prepared in parallel.
std::size_t preparePolygon(const parser::Object& o, std::int32_t index, PolygonScratch& scratch, FlatTriangle* shapes,
                           RTCBounds* bounds, Vec3& lo, Vec3& hi, bool& any, std::uint8_t& notes) {
  const auto r = o.reals;
  if (r.size() < 9 || r.size() % 3) {
    notes = kBadArguments;
    return 0;
  }
  std::size_t n = r.size() / 3;
  std::vector<Vec3>& v = scratch.vertices;
  v.resize(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = Vec3(r[3 * i], r[3 * i + 1], r[3 * i + 2]);
  if (n > 3 && (v[0] - v[n - 1]).squaredNorm() <= kTiny * kTiny) v.resize(--n);  // last == first
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 2; i < n; ++i) sum += (v[i - 1] - v[0]).cross(v[i] - v[0]);
  const double len = sum.norm();
  if (!(len > 0.0)) {
    notes = kNoNormal;  // Radiance warns and the polygon is never hit
    return 0;
  }
  const Vec3 normal = sum / len;
  // Radiance puts the plane at the mean offset of the vertices.
  double offset = 0.0;
  for (const Vec3& p : v) offset += normal.dot(p);
  offset /= static_cast<double>(n);
  Vec3 vlo = v[0], vhi = v[0];
  for (const Vec3& p : v) {
    vlo = vlo.cwiseMin(p);
    vhi = vhi.cwiseMax(p);
  }
  const double tol = kVertexEps * std::max(std::abs(offset), (vhi - vlo).maxCoeff());
  bool planar = true;
  for (const Vec3& p : v) planar &= std::abs(normal.dot(p) - offset) <= tol;
  notes = n > 3 && !planar ? kNonPlanar : 0;

  // Triangulate in the projection that drops the normal's largest
  // component, relative to the first vertex to keep km scenes exact.
  int drop = 0;
  normal.cwiseAbs().maxCoeff(&drop);
  const int au = (drop + 1) % 3, av = (drop + 2) % 3;
  std::vector<Vec2>& flat = scratch.flat;
  flat.resize(n);
  for (std::size_t i = 0; i < n; ++i) flat[i] = Vec2(v[i][au] - v[0][au], v[i][av] - v[0][av]);
  std::vector<std::array<std::uint32_t, 3>>& tris = scratch.triangles;
  triangulatePolygon(flat, tris, scratch.triangulation);
  if (tris.empty()) notes |= kNoTriangles;
  for (std::size_t k = 0; k < tris.size(); ++k) {
    const Vec3 &a = v[tris[k][0]], &b = v[tris[k][1]], &c = v[tris[k][2]];
    shapes[k] = makeFlatTriangle(a, b, c, normal, offset, index);
    const Vec3 blo = a.cwiseMin(b).cwiseMin(c), bhi = a.cwiseMax(b).cwiseMax(c);
    bounds[k] = RTCBounds{floatDown(blo.x()), floatDown(blo.y()), floatDown(blo.z()), 0.0f,
                          floatUp(bhi.x()),   floatUp(bhi.y()),   floatUp(bhi.z()),   0.0f};
    lo = any ? lo.cwiseMin(blo) : blo;
    hi = any ? hi.cwiseMax(bhi) : bhi;
    any = true;
  }
  return tris.size();
}

// Reads the scene's surfaces into the shape sets, with Radiance's checks.
class Builder {
 public:
  // Objects [first, end) of `scene` into `out`; `tie` covers all of them.
  // `instanced`: instances are placed by the caller (else refused).
  // `in_octree`: the objects are an instanced octree's.
  Builder(const parser::Scene& scene, GeometryData& out, std::vector<TieKey>& tie, bool instanced,
          bool in_octree = false)
      : scene_(scene), out_(out), tie_(tie), instanced_(instanced), in_octree_(in_octree) {}

  void run(std::size_t first, std::size_t end) {
    preparePolygons(first, end);
    const auto& objects = scene_.objects();
    for (std::size_t i = first; i < end; ++i) {
      const parser::Object& o = objects[i];
      const auto index = static_cast<std::int32_t>(i);
      using parser::Type;
      switch (o.type) {
        case Type::polygon: polygon(o, i - first); break;
        case Type::sphere: case Type::bubble: sphere(o, index); break;
        case Type::cone: case Type::cup: cone(o, index); break;
        case Type::cylinder: case Type::tube: cylinder(o, index); break;
        case Type::ring: ring(o, index); break;
        case Type::source: out_.sources.push_back(index); break;
        case Type::mesh:
          // Inside an instanced octree the triangles are placed in the
          // octree's coordinates, as o_mesh() traces the instance's ray.
          mesh(index);
          break;
        case Type::instance:
          if (instanced_) break;
          throw parser::SceneError("type '" + std::string(parser::typeName(o.type)) +
                                   "' not supported yet: first used at " + scene_.location(o));
        default: break;  // modifiers
      }
      if (parser::isSurface(o.type) || o.type == Type::mesh || o.type == Type::instance) {
        TieKey& key = tie_[i];
        key.modifier = o.modifier;
        if (o.material != parser::kVoid) {
          const parser::Type m = objects[static_cast<std::size_t>(o.material)].type;
          key.rank = isTransparent(m) ? TieRank::transparent : TieRank::opaque;
        }
      }
    }
    // The polygons' triangles, moved up over the room left by those with
    // fewer triangles than the most they could have had.
    out_.triangles.shapes.resize(written_);
    out_.triangles.bounds.resize(written_);
    for (const Chunk& c : chunks_) {
      if (!c.any) continue;
      out_.lo = out_.any ? out_.lo.cwiseMin(c.lo) : c.lo;
      out_.hi = out_.any ? out_.hi.cwiseMax(c.hi) : c.hi;
      out_.any = true;
    }
  }

 private:
  // Objects a task of preparePolygons takes (and its bounds).
  static constexpr std::size_t kChunk = 4096;
  struct Chunk {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    bool any = false;
  };

  // Every polygon of objects [first, end) triangulated, in parallel, each
  // into room for the most triangles it can make (slot_[i]); its count and
  // notes kept for polygon() to finish in object order.
  void preparePolygons(std::size_t first, std::size_t end) {
    const auto& objects = scene_.objects();
    const std::size_t count = end - first;
    slot_.assign(count + 1, 0);
    for (std::size_t i = 0; i < count; ++i) slot_[i + 1] = slot_[i] + maxTriangles(objects[first + i]);
    base_ = out_.triangles.shapes.size();
    written_ = base_;
    out_.triangles.shapes.resize(base_ + slot_[count]);
    out_.triangles.bounds.resize(base_ + slot_[count]);
    made_.assign(count, 0);
    notes_.assign(count, 0);
    chunks_.assign((count + kChunk - 1) / kChunk, Chunk{});
    tbb::parallel_for(std::size_t{0}, chunks_.size(), [&](std::size_t c) {
      PolygonScratch scratch;
      Chunk& chunk = chunks_[c];
      for (std::size_t i = c * kChunk; i < std::min(count, (c + 1) * kChunk); ++i) {
        const parser::Object& o = objects[first + i];
        if (o.type != parser::Type::polygon) continue;
        const std::size_t at = base_ + slot_[i];
        made_[i] = static_cast<std::uint32_t>(
            preparePolygon(o, static_cast<std::int32_t>(first + i), scratch, &out_.triangles.shapes[at],
                           &out_.triangles.bounds[at], chunk.lo, chunk.hi, chunk.any, notes_[i]));
      }
    });
  }

  std::string where(const parser::Object& o, parser::Type t) const {
    return scene_.location(o) + ": " + std::string(parser::typeName(t)) + " '" + std::string(o.name) + "'";
  }
  void warn(const parser::Object& o, parser::Type t, const std::string& what) {
    out_.warnings.push_back(where(o, t) + ": " + what);
  }
  [[noreturn]] void fail(const parser::Object& o, parser::Type t, const std::string& what) const {
    throw parser::SceneError(scene_.place(o), std::string(parser::typeName(t)) + " '" +
                                                  std::string(o.name) + "': " + what);
  }
  void requireReals(const parser::Object& o, std::size_t n) const {
    if (o.reals.size() != n) fail(o, o.type, "bad # arguments");  // the parser checks this; be safe
  }
  static Vec3 vec(std::span<const double> r, std::size_t at) { return Vec3(r[at], r[at + 1], r[at + 2]); }

  template <class Shape>
  void add(ShapeSet<Shape>& set, const Shape& s, const Box& box) {
    set.shapes.push_back(s);
    bound(set, box);
  }

  // The shape's float box (rounded outwards), and the exact bounds grown.
  template <class Shape>
  void bound(ShapeSet<Shape>& set, const Box& box) {
    set.bounds.push_back(RTCBounds{floatDown(box.lo.x()), floatDown(box.lo.y()), floatDown(box.lo.z()), 0.0f,
                                   floatUp(box.hi.x()), floatUp(box.hi.y()), floatUp(box.hi.z()), 0.0f});
    out_.lo = out_.any ? out_.lo.cwiseMin(box.lo) : box.lo;
    out_.hi = out_.any ? out_.hi.cwiseMax(box.hi) : box.hi;
    out_.any = true;
  }

  void mesh(std::int32_t index) {
    std::vector<Box> boxes;
    const std::size_t before = out_.mesh_facets.shapes.size();
    addMesh(scene_, index, out_.mesh_facets.shapes, boxes, out_.mesh_placements);
    out_.mesh_facets.bounds.reserve(before + boxes.size());
    for (const Box& b : boxes) bound(out_.mesh_facets, b);
  }


  // Polygon `k` of the range preparePolygons() took: its messages, and its
  // triangles moved to follow the previous polygon's.
  void polygon(const parser::Object& o, std::size_t k) {
    const std::uint8_t notes = notes_[k];
    if (notes & kBadArguments) fail(o, o.type, "bad # arguments");
    if (notes & kNoNormal) {
      warn(o, o.type, "zero area");  // Radiance warns and the polygon is never hit
      return;
    }
    if (notes & kNonPlanar) warn(o, o.type, "non-planar vertex");
    if (notes & kNoTriangles) {
      warn(o, o.type, "zero area");
      return;
    }
    const std::size_t from = base_ + slot_[k], n = made_[k];
    if (from != written_) {
      auto& set = out_.triangles;
      std::copy(set.shapes.begin() + static_cast<std::ptrdiff_t>(from),
                set.shapes.begin() + static_cast<std::ptrdiff_t>(from + n),
                set.shapes.begin() + static_cast<std::ptrdiff_t>(written_));
      std::copy(set.bounds.begin() + static_cast<std::ptrdiff_t>(from),
                set.bounds.begin() + static_cast<std::ptrdiff_t>(from + n),
                set.bounds.begin() + static_cast<std::ptrdiff_t>(written_));
    }
    written_ += n;
  }

  void sphere(const parser::Object& o, std::int32_t index) {
    requireReals(o, 4);
    parser::Type type = o.type;
    double radius = o.reals[3];
    if (radius < -kTiny) {
      warn(o, type, "negative radius");  // Radiance turns it inside out
      type = type == parser::Type::sphere ? parser::Type::bubble : parser::Type::sphere;
      radius = -radius;
    } else if (radius <= kTiny) {
      fail(o, type, "zero radius");
    }
    Sphere s{vec(o.reals, 0), radius, type == parser::Type::bubble, index};
    add(out_.spheres, s, bounds(s));
  }

  // Sign of a radius with Radiance's FTINY dead zone.
  static int radiusSign(double r) { return r < -kTiny ? -1 : (r > kTiny ? 1 : 0); }

  void cone(const parser::Object& o, std::int32_t index) {
    requireReals(o, 8);
    parser::Type type = o.type;
    const int s0 = radiusSign(o.reals[6]), s1 = radiusSign(o.reals[7]);
    if (s0 + s1 == 0) fail(o, type, "illegal radii");  // both zero, or of opposite sign
    if (s0 < 0 || s1 < 0) {
      warn(o, type, "negative radii");
      type = type == parser::Type::cone ? parser::Type::cup : parser::Type::cone;
    }
    double r0 = o.reals[6] * s0, r1 = o.reals[7] * s1;
    if (std::abs(r1 - r0) <= kTiny) r1 = r0;  // Radiance makes it a cylinder (tube)
    addCone(o, type, index, vec(o.reals, 0), vec(o.reals, 3), r0, r1, type == parser::Type::cup);
  }

  void cylinder(const parser::Object& o, std::int32_t index) {
    requireReals(o, 7);
    parser::Type type = o.type;
    double r = o.reals[6];
    if (r < -kTiny) {
      warn(o, type, "negative radius");
      type = type == parser::Type::cylinder ? parser::Type::tube : parser::Type::cylinder;
      r = -r;
    } else if (r <= kTiny) {
      fail(o, type, "illegal radii");
    }
    addCone(o, type, index, vec(o.reals, 0), vec(o.reals, 3), r, r, type == parser::Type::tube);
  }

  void addCone(const parser::Object& o, parser::Type type, std::int32_t index, const Vec3& p0, const Vec3& p1,
               double r0, double r1, bool inward) {
    const Vec3 axis = p1 - p0;
    const double length = axis.norm();
    if (!(length > 0.0)) {
      warn(o, type, "unknown orientation");  // Radiance ignores it
      return;
    }
    Cone c{p0, axis / length, length, r0, r1, inward, index};
    add(out_.cones, c, bounds(c));
  }

  void ring(const parser::Object& o, std::int32_t index) {
    requireReals(o, 8);
    const int s0 = radiusSign(o.reals[6]), s1 = radiusSign(o.reals[7]);
    if (s0 < 0 || s1 < 0 || s0 + s1 == 0) fail(o, o.type, "illegal radii");
    double r0 = o.reals[6] * s0, r1 = o.reals[7] * s1;  // a radius within FTINY of 0 is 0
    if (r0 > r1) std::swap(r0, r1);
    if (r1 - r0 <= kTiny) fail(o, o.type, "illegal radii (inner and outer radius equal)");
    const Vec3 dir = vec(o.reals, 3);
    const double len = dir.norm();
    if (!(len > 0.0)) {
      warn(o, o.type, "unknown orientation");
      return;
    }
    Ring g{vec(o.reals, 0), dir / len, r0, r1, index};
    add(out_.rings, g, bounds(g));
  }

  const parser::Scene& scene_;
  GeometryData& out_;
  std::vector<TieKey>& tie_;
  bool instanced_;
  bool in_octree_;
  // preparePolygons()' results for polygon().
  std::vector<std::size_t> slot_;    // per object of the range, and one more
  std::vector<std::uint32_t> made_;  // triangles made
  std::vector<std::uint8_t> notes_;  // PolygonNote bits
  std::vector<Chunk> chunks_;
  std::size_t base_ = 0, written_ = 0;
};

}  // namespace

SceneGeometry::SceneGeometry() : impl_(std::make_unique<Impl>()) {}
SceneGeometry::SceneGeometry(SceneGeometry&&) noexcept = default;
SceneGeometry& SceneGeometry::operator=(SceneGeometry&&) noexcept = default;
SceneGeometry::~SceneGeometry() = default;

SceneGeometry SceneGeometry::build(const parser::Scene& scene) { return buildFrom(scene, nullptr); }
SceneGeometry SceneGeometry::build(const InstancedScene& scene) { return buildFrom(scene.objects(), &scene); }

namespace {

bool hasShapes(const GeometryData& g) {
  return !g.triangles.shapes.empty() || !g.spheres.shapes.empty() || !g.cones.shapes.empty() ||
         !g.rings.shapes.empty() || !g.mesh_facets.shapes.empty();
}

// Padding for Embree's float boxes: float rounding of the coordinates and of
// the (clipped) ray is ~6e-8 relative to the largest coordinate involved.
double padFor(const Vec3& lo, const Vec3& hi) {
  const double reach = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()) + (hi - lo).maxCoeff();
  return 1e-6 * reach + 1e-9;
}

// Embree has read the boxes once its tree is built (a static scene is never
// built again).
void releaseBounds(GeometryData& g) {
  g.triangles.bounds = {};
  g.spheres.bounds = {};
  g.cones.bounds = {};
  g.rings.bounds = {};
  g.mesh_facets.bounds = {};
}

RTCScene newShapeScene(RTCDevice device, GeometryData& g, const Vec3& pad) {
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  // Embree's binned SAH build. Its Morton build (low) starts a million
  // random triangles up in about 0.3 s less CPU time but traces them some 60%
  // slower (bench/octree_startup_bench.sh's scene lit, -ab 1): not worth it.
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
  attach<FlatTriangle, true>(device, scene, g.triangles, pad);
  attach<Sphere, false>(device, scene, g.spheres, pad);
  attach<Cone, false>(device, scene, g.cones, pad);
  attach<Ring, true>(device, scene, g.rings, pad);
  g.mesh_geometry = attach<MeshFacet, false>(device, scene, g.mesh_facets, pad);
  return scene;
}

// An Embree instance of `child` placed by `xf` (Embree's column-major 3x4:
// the images of the axes, then the translation; ours are row vectors).
RTCGeometry newInstance(RTCDevice device, RTCScene child, const InstanceTransform& xf) {
  RTCGeometry inst = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(inst, child);
  float m[12];
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 3; ++c) m[3 * r + c] = static_cast<float>(xf.forward.m[r][c]);
  rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m);
  rtcCommitGeometry(inst);
  return inst;
}

}  // namespace

SceneGeometry SceneGeometry::buildFrom(const parser::Scene& scene, const InstancedScene* instanced) {
  SceneGeometry g;
  Impl& m = *g.impl_;
  m.tie.resize(scene.objects().size());
  Builder(scene, m, m.tie, instanced != nullptr).run(0, scene.sceneObjectCount());
  bool any = m.any;

  if (instanced) {
    for (const InstancedOctree& oct : instanced->octrees()) {
      auto o = std::make_unique<GeometryData>();
      Builder(scene, *o, m.tie, true, true).run(static_cast<std::size_t>(oct.first), static_cast<std::size_t>(oct.end));
      m.warnings.insert(m.warnings.end(), o->warnings.begin(), o->warnings.end());
      m.octrees.push_back(std::move(o));
    }
    m.placements = flattenInstances(*instanced);
    m.mesh_frame_first.assign(m.placements.size(), 0);
    for (std::size_t k = 0; k < m.placements.size(); ++k) {
      const Placement& p = m.placements[k];
      m.mesh_frame_first[k] = m.mesh_frames.size();
      if (p.shading_object >= 0) continue;  // the instance's modifier shades, in its own frame
      for (const auto& mesh : m.octrees[static_cast<std::size_t>(p.octree)]->mesh_placements)
        m.mesh_frames.push_back(placedFrame(mesh->transform, p.transform));
    }
    // The scene's bounds hold every placed octree's box.
    for (const Placement& p : m.placements) {
      const GeometryData& o = *m.octrees[static_cast<std::size_t>(p.octree)];
      if (!hasShapes(o)) continue;
      for (int c = 0; c < 8; ++c) {
        const Vec3 corner((c & 1) ? o.hi.x() : o.lo.x(), (c & 2) ? o.hi.y() : o.lo.y(), (c & 4) ? o.hi.z() : o.lo.z());
        const Vec3 w = pointToWorld(p.transform, corner);
        m.lo = any ? m.lo.cwiseMin(w) : w;
        m.hi = any ? m.hi.cwiseMax(w) : w;
        any = true;
      }
    }
  }
  m.size = any ? (m.hi - m.lo).maxCoeff() : 0.0;

  const double world_pad = padFor(m.lo, m.hi);
  const Vec3 pad = Vec3::Constant(world_pad);
  m.padded_box = Box{m.lo - 2.0 * pad, m.hi + 2.0 * pad};

  m.device = rtcNewDevice(nullptr);
  if (!m.device) throw std::runtime_error("cannot create the Embree device");
  // Each octree's surfaces once. Embree moves the scene's float ray into
  // the octree's coordinates with a float matrix: the octree's boxes are
  // padded for the scene's round-off too, in the octree's units.
  std::vector<double> octree_pad(m.octrees.size());
  for (std::size_t k = 0; k < m.octrees.size(); ++k) octree_pad[k] = padFor(m.octrees[k]->lo, m.octrees[k]->hi);
  for (const Placement& p : m.placements) {
    double& op = octree_pad[static_cast<std::size_t>(p.octree)];
    op = std::max(op, 4.0 * world_pad * p.transform.inverse.scale);
  }
  for (std::size_t k = 0; k < m.octrees.size(); ++k) {
    GeometryData& o = *m.octrees[k];
    if (!hasShapes(o)) continue;
    o.scene = newShapeScene(m.device, o, Vec3::Constant(octree_pad[k]));
    rtcCommitScene(o.scene);
    releaseBounds(o);
  }
  m.scene = newShapeScene(m.device, m, pad);
  for (std::size_t k = 0; k < m.placements.size(); ++k) {
    const Placement& p = m.placements[k];
    const GeometryData& o = *m.octrees[static_cast<std::size_t>(p.octree)];
    if (!o.scene) continue;
    RTCGeometry inst = newInstance(m.device, o.scene, p.transform);
    const unsigned id = rtcAttachGeometry(m.scene, inst);
    rtcReleaseGeometry(inst);
    if (m.placement_of_geometry.size() <= id) m.placement_of_geometry.resize(id + 1, -1);
    m.placement_of_geometry[id] = static_cast<std::int32_t>(k);
  }
  rtcCommitScene(m.scene);
  releaseBounds(m);
  if (rtcGetDeviceError(m.device) != RTC_ERROR_NONE) throw std::runtime_error("Embree could not build the scene");
  return g;
}

namespace {

// Sets up the query: the double ray, its limits, and Embree's float ray
// clipped to start at the scene box (far origins would lose too much to
// float rounding). Returns false when the ray misses the box.
bool prepare(const GeometryData& m, const Ray& ray, QueryContext& ctx, RTCRay& er) {
  rtcInitIntersectContext(&ctx.rtc);
  ctx.tie = &m.tie;
  ctx.data = &m;
  ctx.o = ray.origin_world;
  ctx.d = ray.dir_world;
  // FTINY, widened for scenes so large or far that round-off exceeds it.
  ctx.eps = std::max(kTiny, 1e-10 * std::max(m.size, ctx.o.cwiseAbs().maxCoeff()));
  ctx.t_lo = std::max(ray.tmin, ctx.eps);
  ctx.t_max = ray.tmax;
  double enter = 0.0, leave = ray.tmax;
  for (int i = 0; i < 3; ++i) {
    if (ctx.d[i] == 0.0) {
      if (ctx.o[i] < m.padded_box.lo[i] || ctx.o[i] > m.padded_box.hi[i]) return false;
      continue;
    }
    double a = (m.padded_box.lo[i] - ctx.o[i]) / ctx.d[i], b = (m.padded_box.hi[i] - ctx.o[i]) / ctx.d[i];
    if (a > b) std::swap(a, b);
    enter = std::max(enter, a);
    leave = std::min(leave, b);
  }
  if (enter > leave || leave <= ctx.t_lo) return false;
  ctx.shift = enter;
  const Vec3 start = ctx.o + enter * ctx.d;
  er.org_x = static_cast<float>(start.x());
  er.org_y = static_cast<float>(start.y());
  er.org_z = static_cast<float>(start.z());
  er.dir_x = static_cast<float>(ctx.d.x());
  er.dir_y = static_cast<float>(ctx.d.y());
  er.dir_z = static_cast<float>(ctx.d.z());
  er.tnear = 0.0f;
  er.tfar = ctx.embreeFar(ray.tmax);
  er.time = 0.0f;
  er.mask = 0xFFFFFFFFu;
  er.id = 0;
  er.flags = 0;
  return true;
}

}  // namespace

std::optional<SurfaceHit> SceneGeometry::intersect(const Ray& ray) const {
  const Impl& m = *impl_;
  QueryContext ctx;
  RTCRayHit rh;
  if (!prepare(m, ray, ctx, rh.ray)) return std::nullopt;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(m.scene, &ctx.rtc, &rh);
  if (ctx.object < 0) return std::nullopt;
  SurfaceHit hit;
  hit.t = ctx.t;
  hit.point_world = ctx.o + ctx.t * ctx.d;
  hit.normal_world = ctx.n;
  hit.object = ctx.object;
  hit.flat = ctx.flat;
  if (ctx.placement >= 0) {
    const auto k = static_cast<std::size_t>(ctx.placement);
    const Placement& p = m.placements[k];
    const GeometryData& o = *m.octrees[static_cast<std::size_t>(p.octree)];
    if (p.framed) hit.placement = &p.frame;
    if (rh.hit.geomID == o.mesh_geometry && o.mesh_geometry != RTC_INVALID_GEOMETRY_ID) {
      // A mesh in the instance: finished in the octree's coordinates as
      // o_mesh() does there, then brought back as o_instance() brings the
      // perturbation and (u,v) (even under an instance with a modifier).
      const MeshFacet& facet = o.mesh_facets.shapes[rh.hit.primID];
      SurfaceHit local;
      local.point_world = pointToLocal(p.transform, hit.point_world);
      local.normal_world = facet.normal_world;
      finishMeshHit(o.mesh_placements, facet, local);
      hit.uv = local.uv;
      hit.perturbation = perturbationToWorld(p.transform, local.perturbation);
      if (p.shading_object < 0) {
        hit.modifier = local.modifier;
        hit.flat = local.flat;
        if (local.placement) hit.placement = &m.mesh_frames[m.mesh_frame_first[k] + facet.placement];
      }
    }
  } else if (rh.hit.geomID == m.mesh_geometry && m.mesh_geometry != RTC_INVALID_GEOMETRY_ID) {
    finishMeshHit(m.mesh_placements, m.mesh_facets.shapes[rh.hit.primID], hit);
  }
  return hit;
}

bool SceneGeometry::occluded(const Ray& ray) const {
  const Impl& m = *impl_;
  QueryContext ctx;
  RTCRay er;
  if (!prepare(m, ray, ctx, er)) return false;
  rtcOccluded1(m.scene, &ctx.rtc, &er);
  return er.tfar < 0.0f;
}

Vec3 SceneGeometry::boundsMin() const { return impl_->lo; }
Vec3 SceneGeometry::boundsMax() const { return impl_->hi; }
double SceneGeometry::size() const { return impl_->size; }
const std::vector<std::int32_t>& SceneGeometry::distantSources() const { return impl_->sources; }
const std::vector<std::string>& SceneGeometry::warnings() const { return impl_->warnings; }

SceneGeometry::Stats SceneGeometry::stats() const {
  Stats s;
  const auto count = [](const GeometryData& g) {
    return g.triangles.shapes.size() + g.spheres.shapes.size() + g.cones.shapes.size() + g.rings.shapes.size() +
           g.mesh_facets.shapes.size();
  };
  s.primitives = count(*impl_);
  for (const auto& o : impl_->octrees) s.primitives += count(*o);
  s.placements = impl_->placements.size();
  return s;
}

}  // namespace engine
