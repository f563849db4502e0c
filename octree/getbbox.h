#pragma once
// Radiance's getbbox: the bounding box of the surfaces in scene files, as
// oconv computes it (add2bbox), without resolving modifiers (a file of
// geometry whose materials are elsewhere has a box too).
#include <functional>
#include <string>
#include <vector>

#include "octree/cube.h"
#include "parser/command.h"

namespace octree {

struct BoundsOutput {
  Box box;  // empty when there is no surface (FHUGE, -FHUGE)
  std::vector<std::string> warnings;
};

// `inputs`: files, "-" (standard input) or "!command". `instance_cube`
// gives the cube of an instanced octree (empty function: instances are
// refused), as for oconv (scene_shapes.h).
BoundsOutput sceneBounds(const std::vector<std::string>& inputs, const parser::CommandContext& commands,
                         const std::function<Cube(const std::string&)>& instance_cube = {},
                         const std::function<Cube(const std::string&)>& mesh_cube = {});

// getbbox's report: the column names unless `no_header`, then
// "%9g %9g %9g %9g %9g %9g" (x min max, y min max, z min max).
std::string formatBounds(const Box& box, bool no_header);

}  // namespace octree
