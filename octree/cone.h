#pragma once
// Cones, cups, cylinders, tubes and rings prepared as oconv prepares them
// (Radiance's getcone), and their overlap test (o_cone). Preparing may change
// the object, as it does in oconv: negative radii turn a cone into a cup (a
// cylinder into a tube) and back, a cone with equal radii becomes a cylinder
// with 7 arguments, radii within kTiny of zero become zero. A frozen octree
// stores the object so changed.
#include <optional>
#include <string>
#include <vector>

#include "octree/cube.h"
#include "parser/types.h"

namespace octree {

struct Cone {
  Vec3 p0{0, 0, 0}, p1{0, 0, 0};  // the end points (equal for a ring)
  double r0 = 0.0, r1 = 0.0;       // their radii, r0 <= r1 for cones and rings
  Vec3 axis{0, 0, 0};              // unit axis (a ring's normal)
};

// Prepares a cone-family object; `type` and `reals` are changed as described
// above. std::nullopt for an object oconv leaves out of the octree ("illegal
// radii", "unknown orientation": in `warnings`). Counts are checked by the
// parser already.
std::optional<Cone> makeCone(parser::Type& type, std::vector<double>& reals,
                             std::vector<std::string>& warnings);

// The cone against a cube. Where the nearest segment of the cone neither
// misses nor crosses the cube, the cube is split and its octants are tried,
// down to `min_cube`.
Overlap coneOverlap(const Cone& c, const Cube& cube, double min_cube);

}  // namespace octree
