#pragma once
// Radiance's polygon triangulation (triangulate.c, used by obj2mesh for
// faces of more than three vertices), reproduced so that the triangles come
// out in the same order with the same corners: ear clipping of the outline
// made counter-clockwise, starting from the last vertex, with colinear
// corners dropped and coincident points (seams of holes) ignored by the
// inside test.
#include <array>
#include <span>
#include <vector>

namespace octree {

struct Point2 {
  double x = 0, y = 0;
};

// The signed area (positive counter-clockwise), as polyArea().
double outlineArea(std::span<const Point2> outline);

// The triangles, as indices into `outline`, in Radiance's order; false (with
// those found so far) when the outline is not simple.
bool clipEars(std::span<const Point2> outline, std::vector<std::array<int, 3>>& triangles);

}  // namespace octree
