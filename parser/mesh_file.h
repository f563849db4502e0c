#pragma once
// Radiance's compiled triangle meshes (.rtm files, written by obj2mesh, read
// for `mesh` objects): an information header (FORMAT=Radiance_tmesh), the
// size of the writer's object indices, the bounding cube and the range of
// the local (u,v) coordinates, the mesh's octree of triangle IDs, the
// modifiers its triangles use (objects in Radiance's binary encoding), and
// patches of up to 256 vertices with their triangles. Positions, normals and
// (u,v) are stored quantised (to 2^-32 of the cube or of the (u,v) range;
// normals in a 4-byte direction code); this reader decodes them as Radiance's
// getmeshvert() does and flattens the patches into one vertex and one
// triangle list. The octree is checked and skipped: the engine builds its own
// BVH.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "parser/binary_objects.h"

namespace parser {

struct MeshVertex {
  std::array<double, 3> position{};
  std::array<double, 3> normal{};  // unit; only when has_normal
  std::array<double, 2> uv{};      // only when has_uv
  bool has_normal = false;
  bool has_uv = false;
};

struct MeshTriangle {
  std::array<std::uint32_t, 3> vertex{};  // indices into MeshFile::vertices
  std::int32_t material = -1;              // index into MeshFile::materials, or -1 (void)
};

struct MeshFile {
  std::array<double, 3> origin{};  // the bounding cube's corner
  double size = 0;                 // ... and its side
  std::array<double, 2> uv_min{}, uv_max{};
  std::vector<BinaryObject> materials;  // modifiers, each one's modifier void or an earlier one
  std::vector<MeshVertex> vertices;
  // In Radiance's triangle-ID order: per patch, its own triangles, then those
  // joining one other patch, then those joining two.
  std::vector<MeshTriangle> triangles;
};

// Decodes a file's bytes (`name` for messages). Throws SceneError naming it
// for anything malformed: "mesh.rtm: truncated mesh file",
// "mesh.rtm: bad local triangle index".
MeshFile readMeshFile(std::span<const std::uint8_t> bytes, const std::string& name);

// Reads and decodes the file at `path` (named `name` in messages); rad::IoError
// when it cannot be read.
MeshFile loadMeshFile(const std::string& path, const std::string& name);

// Radiance's 4-byte direction code (dircode.c): a unit vector to 13-bit
// fractions of its two smaller components, and back. 0 is "no normal".
std::int32_t encodeDirection(const std::array<double, 3>& unit);
std::array<double, 3> decodeDirection(std::int32_t code);

}  // namespace parser
