#include "engine/sampling/aperture.h"

#include <gtest/gtest.h>

#include <cmath>

namespace engine {
namespace {

rad::View perspective(double focus) {
  rad::View v;
  v.origin_world = rad::Vec3(1, 2, 3);
  v.direction_world = rad::Vec3(0, focus, 0);  // its length is the focus distance
  v.horizontal_deg = 60;
  v.vertical_deg = 40;
  return v;
}

TEST(Aperture, NoDiameterLeavesTheRay) {
  const rad::ViewFrame f = rad::setupView(perspective(4));
  const rad::ViewRay r = *rad::viewRay(f, .3, .7);
  const auto same = throughAperture(f, r, 0, {.2, .9, .5});
  ASSERT_TRUE(same);
  EXPECT_EQ(same->origin_world, r.origin_world);
  EXPECT_EQ(same->direction_unit, r.direction_unit);
}

TEST(Aperture, PerspectiveRaysMeetOnThePlaneOfFocus) {
  const double focus = 4, diameter = .5;
  const rad::ViewFrame f = rad::setupView(perspective(focus));
  rad::Vec3 mean_offset(0, 0, 0);
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const rad::ViewRay r = *rad::viewRay(f, (i % 7 + .5) / 7, (i % 5 + .5) / 5);
    const ApertureSample s{(i % 20 + .5) / 20, (i / 20 + .5) / 20, .5};
    const auto j = throughAperture(f, r, diameter, s);
    ASSERT_TRUE(j);
    // The lens: a disk of the diameter about the view point, across the view direction.
    const rad::Vec3 offset = j->origin_world - f.view.origin_world;
    EXPECT_NEAR(offset.dot(f.direction_unit), 0, 1e-12);
    EXPECT_LE(offset.norm(), diameter / 2 + 1e-12);
    mean_offset += offset / n;
    // The point the unjittered ray reaches on the plane at the focus distance
    // lies on the jittered ray.
    const rad::Vec3 focal = r.origin_world + focus / r.direction_unit.dot(f.direction_unit) * r.direction_unit;
    const rad::Vec3 to = focal - j->origin_world;
    EXPECT_NEAR(to.normalized().dot(j->direction_unit), 1, 1e-12);
    EXPECT_NEAR(j->direction_unit.norm(), 1, 1e-12);
  }
  EXPECT_LT(mean_offset.norm(), .01);  // centred on the view point
}

TEST(Aperture, ForeClippingAppliedFromTheLens) {
  rad::View v = perspective(3);
  v.fore_clip_world = 2;
  const rad::ViewFrame f = rad::setupView(v);
  const rad::ViewRay r = *rad::viewRay(f, .9, .1);
  const auto j = throughAperture(f, r, 1, {.1, .8, .3});
  ASSERT_TRUE(j);
  // The origin lies on the fore clipping plane, 2 along the view direction.
  EXPECT_NEAR((j->origin_world - v.origin_world).dot(f.direction_unit), 2, 1e-12);
}

TEST(Aperture, FisheyeRaysMeetAtTheFocusDistanceAlongTheRay) {
  rad::View v = perspective(5);
  v.type = rad::kViewAngular;
  v.horizontal_deg = v.vertical_deg = 180;
  const rad::ViewFrame f = rad::setupView(v);
  const rad::ViewRay r = *rad::viewRay(f, .6, .45);
  const auto j = throughAperture(f, r, .4, {.7, .2, .9});
  ASSERT_TRUE(j);
  const rad::Vec3 focal = v.origin_world + 5 * r.direction_unit;
  EXPECT_NEAR((focal - j->origin_world).normalized().dot(j->direction_unit), 1, 1e-12);
  // Shifted along the view direction by up to pi/8 of the diameter.
  EXPECT_LE(std::abs((j->origin_world - v.origin_world).dot(f.direction_unit)), rad::kPi / 8 * .4 + 1e-12);
}

}  // namespace
}  // namespace engine
