#pragma once
// The noise functions of Radiance's rtrace (noise3, noise3x/y/z, fnoise3),
// computed so that their values equal Radiance's to the last bit.
//
// noise3 is Ken Perlin's "improved noise" (Improving Noise, SIGGRAPH 2002):
// gradients from a fixed permutation of 0..255 at the corners of the unit
// cell, blended with the quintic fade 6t^5 - 15t^4 + 10t^3; its value is in
// [-1, 1]. noise3x/y/z are its slopes along each axis, as Radiance computes
// them: a backward difference over a step of 0.0005. fnoise3 is Radiance's
// fractal noise: a midpoint subdivision of cubes of side 1 down to 0.0005,
// each new point the average of its neighbours plus a pseudo-random offset
// proportional to the cube's size, so that it has detail at every scale.
namespace cal {

double noise3(double x, double y, double z);
// axis 0, 1, 2: the slope along x, y, z.
double noise3Slope(int axis, double x, double y, double z);
double fnoise3(double x, double y, double z);

}  // namespace cal
