#pragma once
// A polygon prepared as oconv prepares it (Radiance's getface): the plane's
// unit normal and offset, the area, the axis nearest the normal, and the
// vertex count with a closing vertex that repeats the first one dropped.
// The overlap test and the bounding box use exactly these numbers.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "octree/cube.h"

namespace octree {

struct Face {
  const double* vertices = nullptr;  // 3 * count values, the object's own
  int count = 0;
  int axis = 0;           // 0, 1 or 2: the largest component of the normal
  Vec3 normal{0, 0, 0};
  double offset = 0.0;    // dot(normal, p) == offset on the plane
  double area = 0.0;      // 0: a degenerate face that meets nothing
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};  // the box of the vertices (a quick exact miss)

  const double* vertex(int i) const { return vertices + 3 * i; }
};

// Prepares a polygon from its real arguments (a multiple of 3, at least 9).
// `warnings` gets "zero area" or "non-planar vertex" as oconv would warn.
Face makeFace(std::span<const double> reals, std::vector<std::string>& warnings);

// Radiance's inface: is point p (on the plane) inside the polygon, edges
// counting as inside.
bool insideFace(const Vec3& p, const Face& f);

// The polygon against a cube (Radiance's o_face).
Overlap faceOverlap(const Face& f, const Cube& cube);

}  // namespace octree
