#pragma once
// The scene arguments of the renderers, as rpict and oconv take them: scene
// files, "!command" arguments whose output is scene text (or an octree), or
// one octree (recognised by its header, whatever its name). An octree that
// records its scene files has them read again, by the recorded names,
// relative to the current directory (options.commands.cwd), as rpict does;
// a frozen one brings its objects. Meshes are loaded (Scene::loadMeshes).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "parser/octree_file.h"
#include "parser/scene.h"

namespace parser {

struct SceneInput {
  Scene scene;
  // From an octree: its cube (the scene's bounds for rpict: -ar, the
  // irradiance cache) and the header lines rpict copies into its pictures
  // (all but FORMAT=, "#?RADIANCE" first).
  std::optional<OctreeCube> cube;
  std::vector<std::string> octree_header;
};

// Reads the arguments in order. An octree must be the only argument (rpict
// takes one); a missing or changed recorded file, or an octree whose object
// count or tree no longer fits its files, is an error naming the octree.
SceneInput readSceneArguments(const std::vector<std::string>& arguments, const ParseOptions& options = {});

// rpict's scene when it is given no argument: the octree held in `bytes`
// (all of standard input), named `name` in messages. Only an octree, as
// rpict reads there: anything else is a SceneError ("not an octree").
SceneInput readOctreeStream(std::string_view bytes, const std::string& name, const ParseOptions& options = {});

}  // namespace parser
