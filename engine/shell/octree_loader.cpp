#include "engine/shell/octree_loader.h"

#include <optional>
#include <utility>

#include "parser/error.h"
#include "parser/octree_file.h"
#include "rad/error.h"
#include "rad/raypath.h"

namespace engine {

OctreeLoader octreeLoader(const std::string& raypath, const parser::ParseOptions& options) {
  return [raypath, options](const std::string& file, const parser::Place& where) {
    const auto path = rad::findOnRaypath(file, raypath);
    if (!path) throw rad::IoError(where.loc, where.explain("cannot find octree file \"" + file + "\""));
    parser::OctreeReadOptions what;
    what.tree = false;  // the renderer builds its own acceleration structure
    std::optional<parser::OctreeFile> read;
    try {
      read = parser::readOctreeFile(*path, what);
    } catch (const rad::FormatError& e) {
      // A bad octree is named with the instance that wants it.
      throw parser::SceneError(where, e.what());
    }
    parser::OctreeFile& octree = *read;
    if (octree.frozen()) {
      // Its meshes are read as rpict reads them (getmeshinst()): along
      // RAYPATH, their stored modifiers joining the octree's objects.
      parser::Scene scene = std::move(*octree.scene);
      scene.loadMeshes(options);
      return scene;
    }
    // As rpict: the recorded names, read again from the current directory.
    return parser::parseFiles(octree.scene_files, options);
  };
}

}  // namespace engine
