// The overlap tests on cases whose answers are known by construction.
#include <gtest/gtest.h>

#include <vector>

#include "octree/box_clip.h"
#include "octree/cone.h"
#include "octree/face.h"
#include "octree/instance_transform.h"
#include "octree/overlap.h"

namespace octree {
namespace {

const Cube kUnit{{0, 0, 0}, 1.0};

Face face(const std::vector<double>& v) {
  static std::vector<std::vector<double>> keep;  // the face points into its reals
  keep.push_back(v);
  std::vector<std::string> warnings;
  return makeFace(keep.back(), warnings);
}

TEST(ClipSegment, ThroughBesideAndAlongABox) {
  const Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  EXPECT_TRUE(clipSegment({-1, .5, .5}, {2, .5, .5}, lo, hi));
  EXPECT_FALSE(clipSegment({-1, 2, .5}, {2, 2, .5}, lo, hi));
  // Across the corner x=y=0: through the box when x+y > 0 on the way.
  EXPECT_TRUE(clipSegment({-.5, .6, .5}, {.6, -.5, .5}, lo, hi));
  EXPECT_FALSE(clipSegment({-.5, .4, .5}, {.4, -.5, .5}, lo, hi));
  // Within kTiny of a face counts as inside.
  EXPECT_TRUE(clipSegment({-1, 1 + 5e-7, .5}, {2, 1 + 5e-7, .5}, lo, hi));
}

TEST(FaceOverlap, VertexInsideEdgeThroughAndPlaneThrough) {
  EXPECT_EQ(faceOverlap(face({.5, .5, .5, 3, 0, 0, 0, 3, 0}), kUnit), Overlap::kHit);  // vertex inside
  EXPECT_EQ(faceOverlap(face({2, 2, 2, 3, 2, 2, 2, 3, 2}), kUnit), Overlap::kMiss);   // all beyond x=1
  // A big triangle whose vertices are all outside but whose plane z=.5
  // crosses the cube inside it.
  EXPECT_EQ(faceOverlap(face({-10, -10, .5, 10, -10, .5, 0, 10, .5}), kUnit), Overlap::kHit);
  // The same plane, the triangle beside the cube.
  EXPECT_EQ(faceOverlap(face({2, -10, .5, 10, -10, .5, 10, 10, .5}), kUnit), Overlap::kMiss);
  // A sliver whose edge passes through the cube.
  EXPECT_EQ(faceOverlap(face({-1, .5, .5, 2, .5, .5, 2, .5, .6}), kUnit), Overlap::kHit);
  // An edge across the corner x=y=0 that enters the cube; the plane z=5
  // above it.
  EXPECT_EQ(faceOverlap(face({-1, 1.5, .5, 1.5, -1, .5, 1.5, -1, .6}), kUnit), Overlap::kHit);
  EXPECT_EQ(faceOverlap(face({-1, 1.5, 5, 1.5, -1, 5, 1.5, 1.5, 5}), kUnit), Overlap::kMiss);
}

TEST(MakeFace, NormalAreaClosingVertexAndWarnings) {
  std::vector<std::string> warnings;
  const std::vector<double> square{0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0, 0, 0, 0};
  const Face f = makeFace(square, warnings);
  EXPECT_EQ(f.count, 4);  // the repeated first vertex is dropped
  EXPECT_DOUBLE_EQ(f.area, 4.0);
  EXPECT_EQ(f.normal, (Vec3{0, 0, 1}));
  EXPECT_EQ(f.axis, 2);
  EXPECT_TRUE(warnings.empty());
  const std::vector<double> line{0, 0, 0, 1, 1, 1, 2, 2, 2};
  EXPECT_EQ(makeFace(line, warnings).area, 0.0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "zero area");
  EXPECT_EQ(faceOverlap(makeFace(line, warnings), kUnit), Overlap::kMiss);
}

TEST(InsideFace, EdgesCountAsInside) {
  const Face f = face({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  EXPECT_TRUE(insideFace({.5, .5, 0}, f));
  EXPECT_TRUE(insideFace({1, .5, 0}, f));
  EXPECT_FALSE(insideFace({1.5, .5, 0}, f));
}

TEST(SphereOverlap, InsideOutsideAndThrough) {
  EXPECT_EQ(sphereOverlap({{.5, .5, .5}, .3}, kUnit), Overlap::kHit);   // inside the cube
  EXPECT_EQ(sphereOverlap({{.5, .5, .5}, 10}, kUnit), Overlap::kMiss);  // cube inside the sphere
  EXPECT_EQ(sphereOverlap({{3, 3, 3}, 1}, kUnit), Overlap::kMiss);
  EXPECT_EQ(sphereOverlap({{2, .5, .5}, 1.1}, kUnit), Overlap::kHit);  // cuts the face x=1
  // Near the corner (1,1,1) but not reaching it.
  EXPECT_EQ(sphereOverlap({{1.6, 1.6, 1.6}, 1.0}, kUnit), Overlap::kMiss);
  EXPECT_EQ(sphereOverlap({{.5, .5, .5}, 0}, kUnit), Overlap::kMiss);
}

TEST(MakeCone, ChangesObjectsAsOconvDoes) {
  std::vector<std::string> w;
  parser::Type t = parser::Type::cone;
  std::vector<double> equal{0, 0, 0, 0, 0, 1, .5, .5};
  ASSERT_TRUE(makeCone(t, equal, w));
  EXPECT_EQ(t, parser::Type::cylinder);
  EXPECT_EQ(equal.size(), 7u);
  t = parser::Type::cone;
  std::vector<double> negative{0, 0, 0, 0, 0, 1, -.2, -.5};
  const auto c = makeCone(t, negative, w);
  ASSERT_TRUE(c);
  EXPECT_EQ(t, parser::Type::cup);
  EXPECT_EQ(negative[6], .2);
  EXPECT_EQ(negative[7], .5);
  EXPECT_EQ(c->r0, .2);
  t = parser::Type::ring;
  std::vector<double> bad{0, 0, 0, 0, 0, 1, .5, .5};
  EXPECT_FALSE(makeCone(t, bad, w));
  EXPECT_EQ(w.back(), "illegal radii");
  t = parser::Type::cylinder;
  std::vector<double> no_axis{1, 1, 1, 1, 1, 1, .5};
  EXPECT_FALSE(makeCone(t, no_axis, w));
  EXPECT_EQ(w.back(), "unknown orientation");
}

TEST(ConeOverlap, CylinderThroughAroundAndBeside) {
  std::vector<std::string> w;
  parser::Type t = parser::Type::cylinder;
  std::vector<double> thin{.5, .5, -1, .5, .5, 2, .1};
  const Cone through = *makeCone(t, thin, w);
  EXPECT_EQ(coneOverlap(through, kUnit, 1e-3), Overlap::kHit);
  std::vector<double> wide{.5, .5, -1, .5, .5, 2, 5};
  const Cone around = *makeCone(t, wide, w);
  EXPECT_EQ(coneOverlap(around, kUnit, 1e-3), Overlap::kMiss);  // the cube is inside it
  std::vector<double> beside{3, 3, -1, 3, 3, 2, .5};
  EXPECT_EQ(coneOverlap(*makeCone(t, beside, w), kUnit, 1e-3), Overlap::kMiss);
  t = parser::Type::ring;
  std::vector<double> disc{.5, .5, .5, 0, 0, 1, 0, .2};
  EXPECT_EQ(coneOverlap(*makeCone(t, disc, w), kUnit, 1e-3), Overlap::kHit);
}

TEST(VolumeOverlap, InsidePartlyAndOutside) {
  const std::vector<std::string_view> none;
  Volume v;
  v.cube = {{-5, -5, -5}, 10};
  const auto id = instanceTransform(none);
  ASSERT_TRUE(id);
  v.forward = id->forward;
  v.inverse = id->inverse;
  EXPECT_EQ(volumeOverlap(v, kUnit), Overlap::kIn);
  EXPECT_EQ(volumeOverlap(v, {{4.5, 0, 0}, 1}), Overlap::kHit);
  EXPECT_EQ(volumeOverlap(v, {{6, 0, 0}, 1}), Overlap::kMiss);
  // Moved by -t 10 0 0 to [5, 15]: the unit cube is outside, a cube at x=9
  // inside, one at x=4.5 across its side.
  const std::vector<std::string_view> moved{"-t", "10", "0", "0"};
  const auto t = instanceTransform(moved);
  ASSERT_TRUE(t);
  v.forward = t->forward;
  v.inverse = t->inverse;
  EXPECT_EQ(volumeOverlap(v, kUnit), Overlap::kMiss);
  EXPECT_EQ(volumeOverlap(v, {{9, 0, 0}, 1}), Overlap::kIn);
  EXPECT_EQ(volumeOverlap(v, {{4.5, 0, 0}, 1}), Overlap::kHit);
}

TEST(InstanceTransform, InverseUndoesForwardAndBadWordsAreRefused) {
  const std::vector<std::string_view> words{"-rz", "30", "-s", "2", "-t", "1", "2", "3", "-mx"};
  const auto t = instanceTransform(words);
  ASSERT_TRUE(t);
  const Vec3 p{.3, -1.2, 4};
  const Vec3 back = transformPoint(transformPoint(p, t->forward), t->inverse);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], p[i], 1e-12);
  const std::vector<std::string_view> bad{"-t", "1", "2"};
  EXPECT_FALSE(instanceTransform(bad));
  const std::vector<std::string_view> extra{"-s", "2", "junk"};
  EXPECT_FALSE(instanceTransform(extra));
}

}  // namespace
}  // namespace octree
