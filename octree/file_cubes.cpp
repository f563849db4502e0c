#include "octree/file_cubes.h"

#include <map>
#include <memory>
#include <optional>

#include "parser/mesh_file.h"
#include "parser/octree_file.h"
#include "rad/error.h"
#include "rad/raypath.h"

namespace octree {

CubeLookup fileCubes(const parser::CommandContext& commands) {
  // One read per file, however many objects use it.
  auto octrees = std::make_shared<std::map<std::string, Cube>>();
  auto meshes = std::make_shared<std::map<std::string, Cube>>();
  const auto find = [commands](const std::string& name, const char* what) {
    const std::optional<std::string> path = rad::findOnRaypath(name, commands.raypath, commands.cwd);
    if (!path) throw rad::IoError("cannot find " + std::string(what) + " file \"" + name + "\"");
    return parser::joinPath(commands.cwd, *path);
  };
  CubeLookup lookup;
  lookup.instance = [octrees, find](const std::string& name) {
    auto it = octrees->find(name);
    if (it == octrees->end()) {
      const parser::OctreeFile f = parser::readOctreeFile(find(name, "octree"), {.tree = false, .objects = false});
      it = octrees->emplace(name, Cube{f.cube.origin, f.cube.size}).first;
    }
    return it->second;
  };
  lookup.mesh = [meshes, find](const std::string& name) {
    auto it = meshes->find(name);
    if (it == meshes->end()) {
      const parser::MeshFile m = parser::loadMeshFile(find(name, "mesh"), name);
      it = meshes->emplace(name, Cube{m.origin, m.size}).first;
    }
    return it->second;
  };
  return lookup;
}

}  // namespace octree
