#pragma once
// The cubes of the octrees and meshes that instance and mesh objects name,
// which is all oconv and getbbox read of them (Radiance's IO_BOUNDS).
#include <functional>
#include <string>

#include "octree/cube.h"
#include "parser/command.h"

namespace octree {

// Files are found along commands.raypath (from commands.cwd) as Radiance's
// getpath finds them, each read once however many objects name it. The
// functions throw rad::IoError for a file not found or unreadable,
// parser::SceneError for a corrupt one.
struct CubeLookup {
  std::function<Cube(const std::string&)> instance;
  std::function<Cube(const std::string&)> mesh;
};
CubeLookup fileCubes(const parser::CommandContext& commands);

}  // namespace octree
