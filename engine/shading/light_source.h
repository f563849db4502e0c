#pragma once
// The light sources of the direct calculation (rpict-options.md §6,
// scene-format.md §4.5): every emitting polygon, disk, sphere, cylinder and
// distant `source`, and their images in mirrors and through prisms (virtual
// sources, -dr; prism.h). Built once per Tracer; read-only afterwards.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/shading/material.h"
#include "engine/ray.h"
#include "engine/render_options.h"
#include "engine/sampler.h"
#include "parser/scene.h"

namespace engine {

// The shape of one emitter or mirror, for rays aimed at that object alone
// (Radiance tests a source sample against the source object only, then the
// whole scene for the shadow).
struct ObjectShape {
  enum class Kind : std::uint8_t { polygon, ring, sphere, cylinder, distant };
  Kind kind = Kind::polygon;
  std::vector<Vec3> vertices_world;  // polygon
  Vec3 center_world{0, 0, 0};        // ring/sphere centre, cylinder axis start, polygon vertex mean
  Vec3 normal_world{0, 0, 0};        // flat: unit normal; cylinder: unit axis; distant: unit direction
  double plane_offset = 0;           // flat: normal . point on the plane
  double radius_inner = 0, radius_outer = 0;  // ring; sphere and cylinder use radius_outer
  double length = 0;                 // cylinder
  double area = 0;                   // polygon area (world units^2)

  // Nearest intersection in (kTiny, ray.tmax) with this object alone; the
  // returned normal is the surface's own orientation (outward / given side).
  std::optional<double> intersect(const Ray& ray, Vec3* normal_world_out) const;
  // Radiance's getmaxdisk(): a disk containing a flat object (centre, radius^2).
  double maxDisk(Vec3& center_world_out) const;
};

// Builds the shape of a polygon, ring, sphere, cylinder or source object;
// std::nullopt for other types or degenerate geometry.
std::optional<ObjectShape> makeShape(const parser::Object& object);

enum SourceFlag : std::uint16_t {
  kSrcFlat = 1 << 0,
  kSrcCylinder = 1 << 1,
  kSrcDistant = 1 << 2,
  kSrcCircular = 1 << 3,
  kSrcSkip = 1 << 4,       // never sampled directly (distant glows)
  kSrcProximity = 1 << 5,  // glow: only within glow_radius
  kSrcSpot = 1 << 6,
  kSrcVirtual = 1 << 7,    // a mirror image of `parent`
};

struct LightSource {
  std::int32_t object = -1;     // emitting surface, or for a virtual source the mirror
  std::int32_t material = -1;   // emitter material of the real source
  std::uint16_t flags = 0;
  Vec3 location_world{0, 0, 0}; // centre, or unit direction for distant sources
  Vec3 normal_world{0, 0, 0};   // flat sources
  std::array<Vec3, 3> axes_world{};  // half-extent sampling vectors U, V, W (Radiance's ss)
  double size = 0;              // area, pi r^2, 2 r L, or solid angle (sr) when distant
  double radius = 0;            // radius of a sphere around the source (srad)
  double glow_radius = 0;       // kSrcProximity
  double spot_focal_length = 0; // kSrcSpot: distance of the virtual focus behind the source
  std::int32_t parent = -1;     // kSrcVirtual: the source this one mirrors (or a prism redirects)
  std::int8_t projection = 0;   // kSrcVirtual through a prism: which of its redirections
  std::int32_t shape = -1;      // index into LightSources::shapes of `object`
};

struct LightSources {
  std::vector<LightSource> sources;  // real ones in scene order, then virtual ones
  std::vector<ObjectShape> shapes;   // emitters' and mirrors' shapes
  std::vector<std::int32_t> distant; // indices (into sources) of distant real sources, scene order
};

// Finds every source of `scene` (materials decoded in `materials`) and, with
// options.virtual_relays > 0, their images in planar mirrors and prisms. Throws
// parser::SceneError for emitters on surfaces that cannot be light sources.
// Prisms' projections evaluate their functions with `patterns` (prisms
// make no virtual sources without it).
LightSources buildLightSources(const parser::Scene& scene, const MaterialTable& materials,
                               const RenderOptions& options, const Patterns* patterns = nullptr);

// One sample of a source as seen from a point.
struct SourceSample {
  Vec3 dir_world;         // unit, towards the sample point
  double solid_angle_sr;  // the part's solid angle (Radiance's dom)
  double distance;        // to the sample point; infinity for distant sources
};

// Most parts a source is split into (Radiance's MAXSPART).
inline constexpr int kMaxSourceParts = 64;

// The samples of source `index` seen from `point_world` by a ray of weight
// `ray_weight` (-ds partitioning, -dj jitter, proximity and spot limits),
// written to `out` (at most kMaxSourceParts); returns how many.
int sampleSource(const LightSources& all, int index, const Vec3& point_world, double ray_weight,
                 const RenderOptions& options, const MaterialTable& materials, Sampler& sampler,
                 SourceSample* out);

}  // namespace engine
