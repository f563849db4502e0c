#pragma once
// The renderers' reader of instanced octrees (Radiance's getscene()): the
// file found along RAYPATH; a frozen octree's objects, or the scene files an
// octree records, read again as rpict reads them.
#include <string>

#include "engine/geometry/instance_geometry.h"
#include "parser/scene.h"

namespace engine {

// `options` read the recorded scene files (their inline commands, their
// RAYPATH); `raypath` finds the octrees.
OctreeLoader octreeLoader(const std::string& raypath, const parser::ParseOptions& options);

}  // namespace engine
