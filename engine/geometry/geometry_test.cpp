#include "engine/geometry/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <thread>

#include "parser/error.h"
#include "rad/test_support.h"

namespace engine {
namespace {

SceneGeometry buildText(const std::string& text) { return SceneGeometry::build(parser::parseText(text, "t.rad")); }

Ray ray(Vec3 o, Vec3 d, double tmax = std::numeric_limits<double>::infinity()) {
  Ray r;
  r.origin_world = o;
  r.dir_world = d.normalized();
  r.tmax = tmax;
  return r;
}

constexpr const char* kMaterials =
    "void plastic white 0 0 5 .5 .5 .5 0 0\n"
    "void plastic grey 0 0 5 .2 .2 .2 0 0\n"
    "void glass clear 0 0 3 .9 .9 .9\n";

std::string square(const std::string& mod, const std::string& name, double z, bool ccw = true, double s = 1) {
  std::ostringstream o;
  o.precision(17);
  o << mod << " polygon " << name << " 0 0 12 ";
  if (ccw) o << 0 << ' ' << 0 << ' ' << z << ' ' << s << ' ' << 0 << ' ' << z << ' ' << s << ' ' << s << ' ' << z
             << ' ' << 0 << ' ' << s << ' ' << z << '\n';
  else o << 0 << ' ' << 0 << ' ' << z << ' ' << 0 << ' ' << s << ' ' << z << ' ' << s << ' ' << s << ' ' << z << ' '
         << s << ' ' << 0 << ' ' << z << '\n';
  return o.str();
}

void expectVec(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

// ---- each surface type: distance, normal, front/back ----

TEST(Geometry, PolygonFrontAndBack) {
  const auto g = buildText(std::string(kMaterials) + square("white", "sq", 0));
  auto h = g.intersect(ray({.5, .5, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 1.0, 1e-15);
  expectVec(h->normal_world, {0, 0, 1});
  EXPECT_TRUE(h->flat);
  EXPECT_EQ(h->object, 3);
  EXPECT_GT(h->rod(ray({.5, .5, 1}, {0, 0, -1})), 0);
  const Ray up = ray({.25, .75, -2}, {0, 0, 1});
  h = g.intersect(up);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 2.0, 1e-15);
  EXPECT_LT(h->rod(up), 0);  // back side
  expectVec(h->point_world, {.25, .75, 0});
  EXPECT_FALSE(g.intersect(ray({1.5, .5, 1}, {0, 0, -1})));
  EXPECT_FALSE(g.intersect(ray({.5, .5, 1}, {0, 0, 1})));
  EXPECT_FALSE(g.intersect(ray({.5, .5, 1}, {0, 0, -1}, 0.5)));  // beyond tmax
}

TEST(Geometry, PolygonLastEqualsFirstDroppedAndNormalFromVertexOrder) {
  const auto g = buildText(std::string(kMaterials) + "white polygon p 0 0 15 0 0 0  0 1 0  1 1 0  1 0 0  0 0 0\n");
  const auto h = g.intersect(ray({.5, .5, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  expectVec(h->normal_world, {0, 0, -1});  // clockwise seen from +z
}

TEST(Geometry, ConcavePolygon) {
  // L shape in the x-z plane (normal -y): the notch 1..2 x 1..2 is empty.
  const auto g = buildText(std::string(kMaterials) + "white polygon L 0 0 18 0 0 0 2 0 0 2 0 1 1 0 1 1 0 2 0 0 2\n");
  EXPECT_TRUE(g.intersect(ray({.5, -1, 1.5}, {0, 1, 0})));
  EXPECT_TRUE(g.intersect(ray({1.5, -1, .5}, {0, 1, 0})));
  EXPECT_FALSE(g.intersect(ray({1.5, -1, 1.5}, {0, 1, 0})));
  const auto h = g.intersect(ray({.5, -1, .5}, {0, 1, 0}));
  ASSERT_TRUE(h);
  expectVec(h->normal_world, {0, -1, 0});
}

// Square 0..4 with the hole 1..3 joined by a seam along the diagonal.
std::string seamSquare(double scale, Vec3 at) {
  const double v[][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}, {1, 1}, {1, 3}, {3, 3}, {3, 1}, {1, 1}};
  std::ostringstream o;
  o.precision(17);
  o << "white polygon seam 0 0 30";
  for (const auto& p : v) o << ' ' << at.x() + scale * p[0] << ' ' << at.y() + scale * p[1] << ' ' << at.z();
  o << '\n';
  return o.str();
}

// A 40 x 40 grid of rays at cell centres, i == j lying exactly on the seam.
int seamGridHits(double scale, Vec3 at) {
  const auto g = buildText(std::string(kMaterials) + seamSquare(scale, at));
  int hits = 0;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      const Vec3 o(at.x() + scale * (i + .5) / 10, at.y() + scale * (j + .5) / 10, at.z() + scale);
      const auto h = g.intersect(ray(o, {0, 0, -1}));
      if (h) {
        ++hits;
        EXPECT_NEAR(h->t, scale, 1e-9 * (1 + at.norm()));
      }
    }
  return hits;
}

TEST(Geometry, SeamHoleGridCountsExactly) {
  EXPECT_EQ(seamGridHits(1, {0, 0, 0}), 1600 - 400);
  // Rays exactly through the hole's centre and along the seam.
  const auto g = buildText(std::string(kMaterials) + seamSquare(1, {0, 0, 0}));
  EXPECT_FALSE(g.intersect(ray({2, 2, 1}, {0, 0, -1})));
  EXPECT_TRUE(g.intersect(ray({.5, .5, 1}, {0, 0, -1})));
  EXPECT_TRUE(g.intersect(ray({.25, .25, 1}, {0, 0, -1})));
  EXPECT_TRUE(g.intersect(ray({3.5, 3.5, 1}, {0, 0, -1})));
}

TEST(Geometry, SeamHoleGridAtMillimetreAndKilometreScale) {
  EXPECT_EQ(seamGridHits(1e-3, {1e-3, 2e-3, 3e-3}), 1200);
  EXPECT_EQ(seamGridHits(1e3, {1e4, -1e4, 5e3}), 1200);
}

TEST(Geometry, SphereAndBubble) {
  const auto g = buildText(std::string(kMaterials) + "white sphere s 0 0 4 1 2 3 .5\n");
  auto h = g.intersect(ray({1, 2, -2}, {0, 0, 1}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 4.5, 1e-14);
  expectVec(h->normal_world, {0, 0, -1});
  EXPECT_FALSE(h->flat);
  const Ray inside = ray({1, 2, 3}, {1, 0, 0});
  h = g.intersect(inside);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, .5, 1e-14);
  expectVec(h->normal_world, {1, 0, 0});
  EXPECT_LT(h->rod(inside), 0);
  EXPECT_FALSE(g.intersect(ray({1, 2.6, -2}, {0, 0, 1})));

  const auto b = buildText(std::string(kMaterials) + "white bubble b 0 0 4 1 2 3 .5\n");
  h = b.intersect(ray({1, 2, -2}, {0, 0, 1}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 4.5, 1e-14);
  expectVec(h->normal_world, {0, 0, 1});  // inward
}

TEST(Geometry, NegativeSphereRadiusBecomesBubbleWithWarning) {
  const auto g = buildText(std::string(kMaterials) + "white sphere s 0 0 4 0 0 0 -1\n");
  ASSERT_EQ(g.warnings().size(), 1u);
  EXPECT_NE(g.warnings()[0].find("t.rad:4"), std::string::npos) << g.warnings()[0];
  EXPECT_NE(g.warnings()[0].find("negative radius"), std::string::npos);
  const auto h = g.intersect(ray({0, 0, -3}, {0, 0, 1}));
  ASSERT_TRUE(h);
  expectVec(h->normal_world, {0, 0, 1});
}

TEST(Geometry, ConeAndCup) {
  // Axis z from 0 (r 1) to 2 (r .5): radius .75 at z = 1.
  const std::string args = " 0 0 8 0 0 0 0 0 2 1 .5\n";
  const double k = -0.25;
  const Vec3 n_out = Vec3(1, 0, -k).normalized();
  auto g = buildText(std::string(kMaterials) + "white cone c" + args);
  auto h = g.intersect(ray({5, 0, 1}, {-1, 0, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 4.25, 1e-13);
  expectVec(h->normal_world, n_out);
  // Through the open ends: a ray along the axis misses.
  EXPECT_FALSE(g.intersect(ray({0, 0, -1}, {0, 0, 1})));
  // From inside: the far wall, back side.
  h = g.intersect(ray({0, 0, 1}, {-1, 0, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, .75, 1e-13);
  expectVec(h->normal_world, Vec3(-1, 0, -k).normalized());
  // Beyond the end caps: miss.
  EXPECT_FALSE(g.intersect(ray({5, 0, 2.1}, {-1, 0, 0})));
  EXPECT_FALSE(g.intersect(ray({5, 0, -.1}, {-1, 0, 0})));

  g = buildText(std::string(kMaterials) + "white cup c" + args);
  h = g.intersect(ray({5, 0, 1}, {-1, 0, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 4.25, 1e-13);
  expectVec(h->normal_world, -n_out);
}

TEST(Geometry, ConeWithApexAndNegativeRadii) {
  // Apex at the top: r0 = 1 at z 0, r1 = 0 at z 1; radius .5 at z .5.
  auto g = buildText(std::string(kMaterials) + "white cone c 0 0 8 0 0 0 0 0 1 1 0\n");
  auto h = g.intersect(ray({3, 0, .5}, {-1, 0, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 2.5, 1e-13);
  expectVec(h->normal_world, Vec3(1, 0, 1).normalized());
  // Negative radii: a cup with their absolute values.
  g = buildText(std::string(kMaterials) + "white cone c 0 0 8 0 0 0 0 0 1 -1 -0\n");
  ASSERT_EQ(g.warnings().size(), 1u);
  h = g.intersect(ray({3, 0, .5}, {-1, 0, 0}));
  ASSERT_TRUE(h);
  expectVec(h->normal_world, -Vec3(1, 0, 1).normalized());
  // Equal radii: a cylinder.
  g = buildText(std::string(kMaterials) + "white cone c 0 0 8 0 0 0 0 0 1 .5 .5\n");
  h = g.intersect(ray({3, 0, .5}, {-1, 0, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 2.5, 1e-13);
  expectVec(h->normal_world, {1, 0, 0});
}

TEST(Geometry, CylinderAndTube) {
  const std::string args = " 0 0 7 1 1 0 1 1 4 .5\n";  // axis along z at x = y = 1
  auto g = buildText(std::string(kMaterials) + "white cylinder c" + args);
  auto h = g.intersect(ray({5, 1, 2}, {-1, 0, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 3.5, 1e-13);
  expectVec(h->normal_world, {1, 0, 0});
  // Oblique ray: hit on the circle x^2 + y^2 = .25 around the axis.
  const Ray oblique = ray({5, 3, 1}, {-4, -2, 1});
  h = g.intersect(oblique);
  ASSERT_TRUE(h);
  const Vec3 p = h->point_world - Vec3(1, 1, 0);
  EXPECT_NEAR(p.x() * p.x() + p.y() * p.y(), .25, 1e-13);
  expectVec(h->normal_world, Vec3(p.x(), p.y(), 0) / .5);
  EXPECT_FALSE(g.intersect(ray({1, 1, -1}, {0, 0, 1})));  // along the axis, through the open ends
  EXPECT_FALSE(g.intersect(ray({5, 1, 4.5}, {-1, 0, 0})));

  g = buildText(std::string(kMaterials) + "white tube t" + args);
  h = g.intersect(ray({5, 1, 2}, {-1, 0, 0}));
  ASSERT_TRUE(h);
  expectVec(h->normal_world, {-1, 0, 0});
  h = g.intersect(ray({1, 1, 2}, {0, 1, 0}));  // from the axis: the inside, front of a tube
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, .5, 1e-13);
  expectVec(h->normal_world, {0, -1, 0});
}

TEST(Geometry, RingAndDisk) {
  auto g = buildText(std::string(kMaterials) + "white ring r 0 0 8 1 1 1 0 0 3 1 .5\n");  // radii swapped
  auto h = g.intersect(ray({1.75, 1, 2}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 1, 1e-14);
  expectVec(h->normal_world, {0, 0, 1});
  EXPECT_TRUE(h->flat);
  EXPECT_FALSE(g.intersect(ray({1.25, 1, 2}, {0, 0, -1})));  // in the inner hole
  EXPECT_FALSE(g.intersect(ray({2.1, 1, 2}, {0, 0, -1})));   // outside
  g = buildText(std::string(kMaterials) + "white ring d 0 0 8 0 0 0 1 1 0 0 1\n");
  const Ray r = ray({-1, -1, 0}, {1, 1, 0});
  h = g.intersect(r);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, std::sqrt(2.0), 1e-14);
  expectVec(h->normal_world, Vec3(1, 1, 0).normalized());
  EXPECT_GT(h->rod(r), -1.0 - 1e-12);
  EXPECT_LT(h->rod(r), 0.0);
}

// ---- self-intersection and scale ----

void expectNoSelfHit(double scale, Vec3 at) {
  std::ostringstream text;
  text.precision(17);
  text << kMaterials << "white sphere s 0 0 4 " << at.x() << ' ' << at.y() << ' ' << at.z() << ' ' << scale << '\n'
       << "white cylinder c 0 0 7 " << at.x() + 3 * scale << ' ' << at.y() << ' ' << at.z() << ' '
       << at.x() + 3 * scale << ' ' << at.y() << ' ' << at.z() + 2 * scale << ' ' << scale << '\n'
       << "white polygon p 0 0 9 " << at.x() - 9 * scale << ' ' << at.y() - 9 * scale << ' ' << at.z() - 3 * scale
       << ' ' << at.x() + 9 * scale << ' ' << at.y() - 9 * scale << ' ' << at.z() - 3 * scale << ' ' << at.x() << ' '
       << at.y() + 9 * scale << ' ' << at.z() - 3 * scale << '\n';
  const auto g = buildText(text.str());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  int far_hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 n = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    // Sphere: leaving outward sees nothing of the sphere; inward the far side.
    const Vec3 on_sphere = at + scale * n;
    Vec3 out = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    if (out.dot(n) < 0) out = -out;
    auto h = g.intersect(ray(on_sphere, out));
    if (h) {
      EXPECT_NE(h->object, 3) << "sphere self-hit, t = " << h->t;
    }
    h = g.intersect(ray(on_sphere, -out));
    ASSERT_TRUE(h);
    if (h->object == 3) {
      EXPECT_GT(h->t, 1e-3 * scale);
      ++far_hits;
    }
    // Cylinder at its mid height.
    const Vec3 radial = Vec3(n.x(), n.y(), 0).normalized();
    const Vec3 on_cyl = at + Vec3(3 * scale, 0, scale) + scale * radial;
    Vec3 cout = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    if (cout.dot(radial) < 0) cout = -cout;
    h = g.intersect(ray(on_cyl, cout));
    if (h) {
      EXPECT_NE(h->object, 4) << "cylinder self-hit, t = " << h->t;
    }
    // Polygon: a point on it, leaving in either direction.
    const Vec3 on_poly = at + Vec3(scale * .3 * n.x(), scale * .3 * n.y(), -3 * scale);
    h = g.intersect(ray(on_poly, Vec3(out.x(), out.y(), std::abs(out.z()) + .01)));
    if (h) {
      EXPECT_NE(h->object, 5) << "polygon self-hit, t = " << h->t;
    }
    h = g.intersect(ray(on_poly, Vec3(out.x(), out.y(), -std::abs(out.z()) - .01)));
    EXPECT_FALSE(h && h->object == 5) << "polygon self-hit from behind";
  }
  EXPECT_GT(far_hits, 400);
}

TEST(Geometry, NoSelfHitUnitScale) { expectNoSelfHit(1, {0, 0, 0}); }
TEST(Geometry, NoSelfHitMillimetreScale) { expectNoSelfHit(1e-3, {2e-3, -1e-3, 5e-3}); }
TEST(Geometry, NoSelfHitKilometreScale) { expectNoSelfHit(1e3, {1e4, 2e4, -5e3}); }

TEST(Geometry, KilometreSceneSmallObjectFarAway) {
  // A 10 km ground and a 1 m sphere 5 km away: exact distances.
  const auto g = buildText(std::string(kMaterials) + "white polygon ground 0 0 12 -5000 -5000 0 5000 -5000 0 5000 5000 0 -5000 5000 0\n"
                           "white sphere ball 0 0 4 4000 3000 10 1\n");
  const Vec3 o(0, 0, 10);
  const Vec3 c(4000, 3000, 10);
  auto h = g.intersect(ray(o, c - o));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 4);
  EXPECT_NEAR(h->t, 5000 - 1, 1e-9);
  h = g.intersect(ray({4000, 3000, 100}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 89, 1e-9);
  EXPECT_NEAR(g.size(), 10000, 1e-9);
}

// ---- coincident hits ----

TEST(Geometry, CoincidentLaterModifierWins) {
  auto g = buildText(std::string(kMaterials) + square("white", "a", 0) + square("grey", "b", 0));
  auto h = g.intersect(ray({.3, .6, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 4);  // grey is defined after white
  g = buildText(std::string(kMaterials) + square("grey", "b", 0) + square("white", "a", 0));
  h = g.intersect(ray({.3, .6, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 3);  // the grey one, although defined first
  // Same modifier: the later object.
  g = buildText(std::string(kMaterials) + square("white", "a", 0) + square("white", "b", 0));
  h = g.intersect(ray({.3, .6, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 4);
}

TEST(Geometry, CoincidentFrontBeatsBackAndOpaqueBeatsTransparent) {
  // The later (grey) square faces away from the ray: the front one wins.
  auto g = buildText(std::string(kMaterials) + square("white", "front", 0) + square("grey", "back", 0, false));
  auto h = g.intersect(ray({.3, .6, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 3);
  // Within kTiny counts as coincident.
  g = buildText(std::string(kMaterials) + square("white", "front", 0) + square("grey", "back", 5e-7, false));
  h = g.intersect(ray({.3, .6, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 3);
  // Opaque white beats later transparent glass.
  g = buildText(std::string(kMaterials) + square("white", "wall", 0) + square("clear", "pane", 0));
  h = g.intersect(ray({.3, .6, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 3);
  // Clearly nearer always wins.
  g = buildText(std::string(kMaterials) + square("white", "near", 1e-5) + square("grey", "far", 0));
  h = g.intersect(ray({.3, .6, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 3);
}

// ---- sources, unsupported and degenerate input ----

TEST(Geometry, SourcesAreNotSurfaces) {
  const auto g = buildText(std::string(kMaterials) + "void light sun_m 0 0 3 1 1 1\n"
                           "sun_m source sun 0 0 4 0 0 1 .5\n" + square("white", "sq", 0));
  ASSERT_EQ(g.distantSources().size(), 1u);
  EXPECT_EQ(g.distantSources()[0], 4);
  EXPECT_FALSE(g.intersect(ray({5, 5, 1}, {0, 0, 1})));
  EXPECT_TRUE(g.intersect(ray({.5, .5, 1}, {0, 0, -1})));
}

std::string errorOf(const std::string& text) {
  try {
    (void)buildText(text);
  } catch (const parser::SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Geometry, UnsupportedTypes) {
  EXPECT_EQ(errorOf(std::string(kMaterials) + "white instance i 1 thing.oct 0 0\n"),
            "type 'instance' not supported yet: first used at t.rad:4");
}

TEST(Geometry, DegenerateInput) {
  EXPECT_EQ(errorOf(std::string(kMaterials) + "white ring r 0 0 8 0 0 0 0 0 1 .5 .5\n").rfind("t.rad:4: ring 'r': illegal radii", 0), 0u);
  EXPECT_EQ(errorOf(std::string(kMaterials) + "white ring r 0 0 8 0 0 0 0 0 1 -1 2\n").rfind("t.rad:4: ring 'r': illegal radii", 0), 0u);
  EXPECT_EQ(errorOf(std::string(kMaterials) + "white cone c 0 0 8 0 0 0 0 0 1 0 0\n"), "t.rad:4: cone 'c': illegal radii");
  EXPECT_EQ(errorOf(std::string(kMaterials) + "white sphere s 0 0 4 0 0 0 0\n"), "t.rad:4: sphere 's': zero radius");
  EXPECT_EQ(errorOf(std::string(kMaterials) + "white cylinder c 0 0 7 0 0 0 0 0 1 0\n"), "t.rad:4: cylinder 'c': illegal radii");
  // Zero-area polygon: a warning, never hit; the rest of the scene builds.
  const auto g = buildText(std::string(kMaterials) + "white polygon z 0 0 9 0 0 0 1 1 1 2 2 2\n" + square("white", "sq", 0));
  ASSERT_EQ(g.warnings().size(), 1u);
  EXPECT_EQ(g.warnings()[0], "t.rad:4: polygon 'z': zero area");
  EXPECT_TRUE(g.intersect(ray({.5, .5, 1}, {0, 0, -1})));
  // Non-planar quadrilateral: a warning, still built.
  const auto np = buildText(std::string(kMaterials) + "white polygon q 0 0 12 0 0 0 1 0 0 1 1 .1 0 1 0\n");
  ASSERT_EQ(np.warnings().size(), 1u);
  EXPECT_NE(np.warnings()[0].find("non-planar vertex"), std::string::npos);
}

TEST(Geometry, BoundsAndSize) {
  const auto g = buildText(std::string(kMaterials) + square("white", "sq", 0) +
                           "white sphere s 0 0 4 3 0 0 1\nwhite ring r 0 0 8 0 0 5 0 0 1 0 2\n");
  expectVec(g.boundsMin(), {-2, -2, -1});
  expectVec(g.boundsMax(), {4, 2, 5});
  EXPECT_DOUBLE_EQ(g.size(), 6);
  const auto empty = buildText(kMaterials);
  EXPECT_EQ(empty.size(), 0);
  EXPECT_FALSE(empty.intersect(ray({0, 0, 0}, {0, 0, 1})));
}

TEST(Geometry, OccludedAndMove) {
  auto g = buildText(std::string(kMaterials) + square("white", "sq", 0));
  EXPECT_TRUE(g.occluded(ray({.5, .5, 1}, {0, 0, -1})));
  EXPECT_FALSE(g.occluded(ray({.5, .5, 1}, {0, 0, -1}, .9)));
  EXPECT_FALSE(g.occluded(ray({.5, .5, 1}, {0, 0, 1})));
  SceneGeometry moved = std::move(g);
  EXPECT_TRUE(moved.intersect(ray({.5, .5, 1}, {0, 0, -1})));
}

// ---- the shared scenes ----

std::filesystem::path sharedScene(const std::string& name) {
  return std::filesystem::path(CAPICT_SHARED_DIR) / "scenes" / name / (name + ".rad");
}

SceneGeometry buildShared(const std::string& name) {
  const auto path = sharedScene(name);
  parser::ParseOptions options;
  options.commands.cwd = path.parent_path().string();
  return SceneGeometry::build(parser::parseFiles({path.string()}, options));
}

#define SKIP_WITHOUT_SHARED(name)                                                              \
  if (!std::filesystem::exists(sharedScene(name)))                                            \
    CAPICT_SHARED_ABSENT("shared scene " << sharedScene(name) << " absent (../shared beside the checkout)")

TEST(GeometryShared, Cornell) {
  SKIP_WITHOUT_SHARED("cornell");
  const auto path = sharedScene("cornell");
  parser::ParseOptions options;
  options.commands.cwd = path.parent_path().string();
  const auto scene = parser::parseFiles({path.string()}, options);
  const auto g = SceneGeometry::build(scene);
  auto name = [&](const SurfaceHit& h) { return std::string(scene.objects()[static_cast<std::size_t>(h.object)].name); };
  // From the camera along +y at x = .278 the tall box (genbox .165 .165 .33,
  // turned 17 degrees about z, moved to .3 .33) stands in front of the back
  // wall: its -x face runs from (.3, .33) to (.3 - .165 sin 17, .33 + .165 cos 17).
  const double s17 = std::sin(17 * M_PI / 180), c17 = std::cos(17 * M_PI / 180);
  const double y_box = .33 + (.3 - .278) / (.165 * s17) * (.165 * c17);
  auto h = g.intersect(ray({.278, -.8, .274}, {0, 1, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->point_world.y(), y_box, 1e-9);
  EXPECT_EQ(name(*h).rfind("tall_box", 0), 0u) << name(*h);
  EXPECT_GT(h->rod(ray({.278, -.8, .274}, {0, 1, 0})), 0);  // genbox faces point outward
  // Past the boxes' left the back wall, at y = .559.
  h = g.intersect(ray({.1, -.8, .274}, {0, 1, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->point_world.y(), .559, 1e-12);
  EXPECT_EQ(name(*h), "back_wall");
  // Straight down on the mirror ball's top, and the floor beside it.
  h = g.intersect(ray({.233, .145, .5}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(name(*h), "mirror_ball");
  EXPECT_NEAR(h->t, .5 - .285, 1e-12);
  h = g.intersect(ray({.05, .05, .5}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(name(*h), "floor");
  EXPECT_NEAR(g.size(), .559, 1e-9);
}

TEST(GeometryShared, CorridorAndLibraryBuildAndAreClosed) {
  for (const char* name : {"corridor", "library"}) {
    SKIP_WITHOUT_SHARED(name);
    const auto g = buildShared(name);
    // Rays from the middle of the room hit something in almost all directions.
    const Vec3 centre = .5 * (g.boundsMin() + g.boundsMax());
    std::mt19937_64 rng(3);
    std::normal_distribution<double> gauss;
    int hits = 0;
    for (int i = 0; i < 1000; ++i) hits += g.intersect(ray(centre, Vec3(gauss(rng), gauss(rng), gauss(rng)))).has_value();
    EXPECT_GT(hits, 900) << name;
  }
}

TEST(GeometryShared, LibraryFloorAndCeiling) {
  SKIP_WITHOUT_SHARED("library");
  const auto g = buildShared("library");
  EXPECT_EQ(g.distantSources().size(), 3u);
  auto h = g.intersect(ray({6.05, 4.55, 2}, {0, 0, 1}));  // straight up: the ceiling at 4 m (or a lamp)
  ASSERT_TRUE(h);
  EXPECT_LE(h->point_world.z(), 4 + 1e-9);
  EXPECT_NEAR(g.boundsMax().z(), 4, 1e-3);
}

TEST(GeometryShared, ConcurrentQueriesAgree) {
  SKIP_WITHOUT_SHARED("cornell");
  const auto g = buildShared("cornell");
  std::vector<Ray> rays;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 4000; ++i) rays.push_back(ray({.278, .27, .274}, Vec3(gauss(rng), gauss(rng), gauss(rng))));
  std::vector<std::int32_t> serial(rays.size()), parallel(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto h = g.intersect(rays[i]);
    serial[i] = h ? h->object : -1;
  }
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = static_cast<std::size_t>(t); i < rays.size(); i += 4) {
        const auto h = g.intersect(rays[i]);
        parallel[i] = h ? h->object : -1;
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace engine
