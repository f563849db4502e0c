#pragma once
// obj2mesh's conversion (Radiance's wfconv.c, cvmesh.c, mesh.c and
// writemesh.c): a Wavefront model's faces broken into triangles, each
// triangle's vertex normals kept only where the surface bends, the triangles
// sorted into an octree as oconv sorts faces, then gathered into patches of
// up to 256 vertices in the order a walk of the octree meets them, and the
// whole written as a Radiance compiled mesh (.rtm) with the modifiers its
// triangles use.
#include <cstdint>
#include <string>
#include <vector>

#include "octree/wavefront.h"
#include "parser/scene.h"

namespace octree {

struct MeshCompileOptions {
  int set_limit = 9;      // -n: triangles per leaf before it splits
  int resolution = 16384; // -r: the smallest cube is the mesh cube over this
  // The header's command line (Radiance's printargs: without the output file).
  std::string command_line;
};

// What obj2mesh -v reports (Radiance's printmeshstats()), counted on the
// mesh as written.
struct MeshStatistics {
  std::int64_t materials = 0;
  std::int64_t patches = 0;
  std::int64_t vertices = 0;
  std::int64_t normals = 0;          // vertices with a (non-zero) normal code
  std::int64_t normal_slots = 0;     // vertices of patches that store normals
  std::int64_t uvs = 0;              // vertices whose encoded u is not 0 (Radiance's test)
  std::int64_t uv_slots = 0;         // vertices of patches that store (u,v)
  std::int64_t local_triangles = 0;
  std::int64_t join1_triangles = 0;  // one vertex in another patch
  std::int64_t join2_triangles = 0;  // two vertices in other patches
  std::int64_t empty_leaves = 0;
  std::int64_t full_leaves = 0;
  std::int64_t leaf_objects = 0;     // the full leaves' set sizes summed
};

// printmeshstats()'s text, "Mesh statistics:\n" and five indented lines;
// the memory estimate uses the sizes of Radiance's structures on a 64-bit
// build, as the real program prints them.
std::string formatMeshStatistics(const MeshStatistics& stats);

// Compiles `model` (read from `name`) with the modifiers of `materials` (the
// -a/-l files; their objects are stored up to the last one a triangle uses).
// Returns the file's bytes; `warnings` gets obj2mesh's warnings ("degenerate
// triangle", "N of M statements unrecognized", "mesh is empty", ...).
// Throws rad::FormatError "name:line: what" (an undefined modifier) or
// without a line for a mesh obj2mesh refuses (no polygons, a triangle
// without a material when there are materials, a stored non-modifier).
std::string compileMesh(const Wavefront& model, const std::string& name, const parser::Scene& materials,
                        const MeshCompileOptions& options, std::vector<std::string>& warnings,
                        MeshStatistics* statistics = nullptr);

}  // namespace octree
