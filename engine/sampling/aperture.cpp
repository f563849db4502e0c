#include "engine/sampling/aperture.h"

#include <cmath>

#include "engine/ambient/ambient_hemisphere.h"

namespace engine {

std::optional<rad::ViewRay> throughAperture(const rad::ViewFrame& frame, const rad::ViewRay& ray, double diameter,
                                            const ApertureSample& sample) {
  if (diameter <= kTiny) return ray;
  const rad::View& view = frame.view;
  double dx = 0, dy = 0;
  squareToDisk(sample.u, sample.v, dx, dy);
  dx *= 0.5 * diameter;
  dy *= 0.5 * diameter;
  const rad::Vec3& eye = view.origin_world;
  const rad::Vec3& dir = ray.direction_unit;
  rad::Vec3 origin, towards;
  if (view.type == rad::kViewPerspective || view.type == rad::kViewParallel) {
    // The image vectors scaled to unit length: the lens is measured in
    // world units.
    const double depth = view.type == rad::kViewPerspective ? 1.0 / dir.dot(frame.direction_unit) : 1.0;
    origin = eye + dx / std::sqrt(frame.horizontal_scale2) * frame.horizontal_vec +
             dy / std::sqrt(frame.vertical_scale2) * frame.vertical_vec;
    towards = eye + depth * frame.focal_distance * dir - origin;
  } else {
    const double along = rad::kPi / 4 * diameter * (0.5 - sample.w);
    // Angular and planisphere views keep unit image vectors; a cylinder's
    // horizontal one is unit too.
    const bool unit_vectors = view.type == rad::kViewAngular || view.type == rad::kViewPlanisphere;
    if (!unit_vectors) {
      if (view.type != rad::kViewCylindrical) dx /= std::sqrt(frame.horizontal_scale2);
      dy /= std::sqrt(frame.vertical_scale2);
    }
    origin = eye + dx * frame.horizontal_vec + dy * frame.vertical_vec + along * frame.direction_unit;
    towards = eye + frame.focal_distance * dir - origin;
  }
  const double length = towards.norm();
  if (length == 0.0) return std::nullopt;
  rad::ViewRay out = ray;
  out.direction_unit = towards / length;
  out.origin_world = origin;
  if (view.fore_clip_world > kTiny) {
    double fore = view.fore_clip_world;
    if (view.type == rad::kViewPerspective) fore /= out.direction_unit.dot(frame.direction_unit);
    out.origin_world += fore * out.direction_unit;
  }
  return out;
}

}  // namespace engine
