#pragma once
// The triangles of `mesh` objects (Radiance's o_mesh.c): each mesh's
// vertices placed by the object's transform, intersected in double precision
// with signed volumes of the ray and each edge (an edge shared by two
// triangles gives both the same sign, so no ray slips between them), and what
// a hit on one of them carries beyond the geometric normal: the interpolated
// vertex normals (as a perturbation), the local (u,v) coordinates, and the
// triangle's own material when the mesh object's modifier is void.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/geometry/shapes.h"
#include "engine/shading/pattern.h"
#include "parser/scene.h"

namespace engine {

// One placed triangle.
struct MeshFacet {
  std::array<Vec3, 3> vertex_world;
  // Radiance's orientation: the mesh's (v0 - v2) x (v1 - v0), placed as a
  // direction by the transform (so a mirroring transform turns it).
  Vec3 normal_world;
  // The vertices' indices (unique per mesh object), which orient each edge
  // the same way for both triangles that share it.
  std::array<std::uint32_t, 3> id{};
  std::int32_t object = -1;     // the mesh object
  std::uint32_t placement = 0;  // index into the MeshPlacements
  std::uint32_t triangle = 0;   // index into the mesh file's triangles
};

bool intersect(const MeshFacet& f, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit);

// A mesh object: its file, its transform, and its vertices' unit normals
// placed in the world. The file is shared with the scene, so that the
// geometry stays valid when the parser::Scene it was built from is gone.
struct MeshPlacement {
  std::shared_ptr<const parser::MeshFile> file;
  std::int32_t modifier = -1;        // the mesh object's modifier (parser::kVoid when void)
  std::int32_t first_material = -1;  // where the file's modifiers are among the scene's objects
  FunctionTransform transform;       // forward: mesh to world (patterns on the triangles' own materials)
  std::vector<Vec3> normal_world;    // per vertex, unit (unused for vertices without one)
};

// Stable addresses: hits point at their transforms.
using MeshPlacements = std::vector<std::unique_ptr<MeshPlacement>>;

// Adds the triangles of mesh object `index` (parser::Scene::mesh() has its
// file) to `facets`, with their exact bounds in `boxes`. Throws
// parser::SceneError for a bad transform.
void addMesh(const parser::Scene& scene, std::int32_t index, std::vector<MeshFacet>& facets, std::vector<Box>& boxes,
             MeshPlacements& placements);

// Completes a hit found on `facet` (point, t and geometric normal set): the
// perturbation, (u,v), material and flatness as o_mesh() sets them.
void finishMeshHit(const MeshPlacements& placements, const MeshFacet& facet, SurfaceHit& hit);

}  // namespace engine
