#pragma once
// Shirley and Chiu's area-preserving map between the unit square and the
// unit disk ("LBNL/Shirley-Chiu", the coordinates of tensor-tree BSDFs),
// with Radiance's conventions: the square's centre is the disk's, its
// corner regions are the disk's quadrants around the axes, and radii are
// scaled by 1 - 1e-13 so that the square's edge stays inside the disk.
#include <array>

namespace bsdf {

// [0,1]^2 to the disk.
std::array<double, 2> squareToDisk(double sx, double sy);
// The disk (radius up to 1) to [0,1]^2.
std::array<double, 2> diskToSquare(double dx, double dy);

}  // namespace bsdf
