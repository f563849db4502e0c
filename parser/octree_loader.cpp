#include "parser/octree_loader.h"

#include <cstdint>
#include <optional>
#include <utility>

#include "parser/command.h"
#include "rad/error.h"
#include "rad/raypath.h"

namespace parser {

namespace {

// Re-reads the files an octree records, with every error naming the octree.
// (Meshes' modifiers are not yet loaded: the octree does not count them.)
Scene readRecordedFiles(const OctreeFile& oct, const std::string& name, const ParseOptions& options) {
  try {
    Scene scene;
    for (const std::string& f : oct.scene_files) scene.readFile(f, options);
    return scene;
  } catch (const SceneError& e) {
    throw SceneError(rad::FileLoc{name}, std::string("in its recorded scene files: ") + e.what());
  } catch (const rad::IoError& e) {
    throw rad::IoError(rad::FileLoc{name}, std::string("recorded scene file ") + e.what());
  }
}

// rpict's checks that the recorded files still are what the octree was made
// of: the same number of objects, and no modifier where the tree has a
// surface (the tree is kept for octrees that record files only).
void checkStale(const OctreeFile& oct, const Scene& scene, const std::string& name) {
  if (static_cast<std::int64_t>(scene.objects().size()) != oct.object_count)
    throw SceneError(rad::FileLoc{name}, "bad object count (" + std::to_string(oct.object_count) +
                                             " in the octree, " + std::to_string(scene.objects().size()) +
                                             " in its scene files); octree stale?");
  for (std::size_t s = 0; s < oct.tree.setCount(); ++s)
    for (const std::int32_t i : oct.tree.set(static_cast<OctreeTree::Node>(-static_cast<std::int64_t>(s) - 2))) {
      const Object& o = scene.objects()[static_cast<std::size_t>(i)];
      if (isModifier(o.type))
        throw SceneError(rad::FileLoc{name}, "modifier in tree (" + std::string(typeName(o.type)) + " '" +
                                                 std::string(o.name) + "' at " + scene.location(o) +
                                                 "); octree stale?");
    }
}

}  // namespace

LoadedOctree loadOctree(OctreeFile octree, const std::string& name, const ParseOptions& options) {
  LoadedOctree out;
  out.cube = octree.cube;
  out.header = octree.header.withoutFormat().lines;
  out.scene = octree.frozen() ? std::move(*octree.scene) : readRecordedFiles(octree, name, options);
  checkStale(octree, out.scene, name);
  out.scene.loadMeshes(options);
  return out;
}

Scene loadInstanceOctree(const std::string& file, const Place& where, const ParseOptions& options) {
  const std::optional<std::string> found = rad::findOnRaypath(file, options.commands.raypath, options.commands.cwd);
  if (!found) throw rad::IoError(where.loc, where.explain("cannot find octree file \"" + file + "\""));
  // Every problem is named with the instance that wants the octree.
  try {
    const std::string path = joinPath(options.commands.cwd, *found);
    return loadOctree(readOctreeFile(path, kLoadReadOptions), path, options).scene;
  } catch (const SceneError& e) {
    throw SceneError(where, e.what());
  } catch (const rad::IoError& e) {
    throw rad::IoError(where.loc, where.explain(e.what()));
  } catch (const rad::FormatError& e) {
    throw SceneError(where, e.what());
  }
}

}  // namespace parser
