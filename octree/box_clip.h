#pragma once
// Where a point lies against a box, and whether a segment crosses a box:
// the Cohen-Sutherland tests every overlap test of oconv is built on, with
// Radiance's tolerance (a point within kTiny of the box counts as inside).
#include "octree/cube.h"

namespace octree {

// Location bits of a point: for each axis, below (1) or above (2) the box,
// shifted by two bits per axis (x: bits 0-1, y: 2-3, z: 4-5). Zero means
// inside. Two points with a common bit lie on the same side.
inline constexpr int kBelowBits = 025;
inline constexpr int kAboveBits = 052;

int locatePoint(const Vec3& p, const Vec3& min, const Vec3& max);

// True when some part of the segment a-b lies in the box [min, max] (within
// kTiny). The clipping moves a and b, hence by value.
bool clipSegment(Vec3 a, Vec3 b, const Vec3& min, const Vec3& max);

}  // namespace octree
