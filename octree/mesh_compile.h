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

// Compiles `model` (read from `name`) with the modifiers of `materials` (the
// -a/-l files; their objects are stored up to the last one a triangle uses).
// Returns the file's bytes; `warnings` gets obj2mesh's warnings ("degenerate
// triangle", "N of M statements unrecognized", "mesh is empty", ...).
// Throws rad::FormatError "name:line: what" (an undefined modifier) or
// without a line for a mesh obj2mesh refuses (no polygons, a triangle
// without a material when there are materials, a stored non-modifier).
std::string compileMesh(const Wavefront& model, const std::string& name, const parser::Scene& materials,
                        const MeshCompileOptions& options, std::vector<std::string>& warnings);

}  // namespace octree
