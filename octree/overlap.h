#pragma once
// The overlap tests of the shapes that are not polygons or cones (those are
// in face.h and cone.h): spheres and bubbles, and the boxes of instances and
// meshes, as real oconv computes them (sphere.c, o_instance.c).
#include <array>

#include "octree/cube.h"

namespace octree {

struct Sphere {
  Vec3 center{0, 0, 0};
  double radius = 0.0;  // positive; at most kTiny: a sphere that meets nothing
};

// Radiance's transform matrices: row vectors, p' = p * m.
using Matrix4 = std::array<std::array<double, 4>, 4>;

// p * m, rounded as Radiance's multp3.
Vec3 transformPoint(const Vec3& p, const Matrix4& m);
// a * b, rounded as Radiance's multmat4.
Matrix4 multiply(const Matrix4& a, const Matrix4& b);

// An instanced octree's cube, or a mesh's, placed in the scene by `forward`
// (`inverse` takes scene points back).
struct Volume {
  Cube cube;
  Matrix4 forward{};
  Matrix4 inverse{};
};

Overlap sphereOverlap(const Sphere& s, const Cube& cube);
// kIn when the cube lies wholly inside the placed cube.
Overlap volumeOverlap(const Volume& v, const Cube& cube);

}  // namespace octree
