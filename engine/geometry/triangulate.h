#pragma once
// Triangulation of a planar polygon already projected to 2D (the polygon's own
// plane coordinates, any consistent units). Handles convex and concave
// outlines and Radiance's "seam" holes: an outline that runs in to a hole
// along an edge, round the hole, and back out along the same edge, so that
// some vertices (and two edges) coincide.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "rad/maths.h"

namespace engine {

using rad::Vec2;

// Triangles as indices into `points`, each counter-clockwise in the 2D frame
// when the outline is counter-clockwise (the orientation of a clockwise
// outline is reversed first, so every triangle has positive area). Zero-area
// spikes and straight vertices produce no triangle. Ear clipping, O(n^2) per
// clipped ear at worst; outlines that are not weakly simple (crossing edges)
// still terminate and give a best-effort cover.
std::vector<std::array<std::uint32_t, 3>> triangulatePolygon(std::span<const Vec2> points);

// The same into `triangles` (cleared first), with working memory the caller
// keeps from one polygon to the next: a scene of a million triangles then
// costs no allocation per polygon.
struct TriangulationScratch {
  std::vector<std::uint32_t> next, prev;
};
void triangulatePolygon(std::span<const Vec2> points, std::vector<std::array<std::uint32_t, 3>>& triangles,
                        TriangulationScratch& scratch);

// Twice the signed area of the 2D outline (positive when counter-clockwise).
double signedArea2(std::span<const Vec2> points);

}  // namespace engine
