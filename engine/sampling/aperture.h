#pragma once
// Depth of field (rpict -pd): a primary ray moved to a random point of a
// lens of the given diameter and turned so that it still meets its original
// ray at the focus distance, the view direction's length (-vd), as
// Radiance's jitteraperture() does.
#include <optional>

#include "rad/view.h"

namespace engine {

// Three uniform numbers in [0,1): two for the point on the lens, one for
// the fisheye and cylindrical views' shift along the view direction.
struct ApertureSample {
  double u = 0, v = 0, w = 0;
};

// `ray` as viewRay() made it for `frame`; returns it moved through the
// aperture of `diameter` (world units; <= 1e-6: unchanged), or std::nullopt
// when the turned direction vanishes (rpict leaves such a pixel black).
// For perspective and parallel views the lens lies in the image plane
// through the view point, scaled by the view's image vectors, and every
// ray aims at the point the unit-depth ray meets at the focus distance
// (divided by the ray's cosine to the view direction in perspective: a
// plane of focus); as rpict, a parallel view's rays then all start near
// the view point. Other views shift the lens point along the view
// direction by up to pi/8 diameters and aim at the focus distance along
// the ray. The fore clipping distance (-vo) is applied again from the new
// origin, the aft one (max_distance_world) is kept.
std::optional<rad::ViewRay> throughAperture(const rad::ViewFrame& frame, const rad::ViewRay& ray, double diameter,
                                            const ApertureSample& sample);

}  // namespace engine
