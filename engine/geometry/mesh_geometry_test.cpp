// Mesh objects in the engine's geometry, on meshes real obj2mesh made
// (tests/data/meshes): no ray slips through shared edges or vertices, the
// transform places the triangles, (u,v) and normals are interpolated, and the
// triangles' own materials shade only under a void mesh modifier.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/geometry/geometry.h"
#include "engine/shading/pattern.h"
#include "parser/scene.h"

namespace engine {
namespace {

parser::Scene sceneOf(const std::string& text) {
  parser::ParseOptions o;
  o.commands.cwd = std::string(CAPICT_SOURCE_DIR) + "/tests/data/meshes";
  return parser::parseText(text, "t.rad", o);
}

Ray down(double x, double y) {
  Ray r;
  r.origin_world = Vec3(x, y, 5);
  r.dir_world = Vec3(0, 0, -1);
  return r;
}

TEST(MeshGeometry, GridHitsEverywhereWithItsUv) {
  // tex.obj: the unit square in 4 x 4 quads, u = 2x, v = y; moved up by 1.
  const parser::Scene s = sceneOf("void mesh grid 5 tex.rtm -t 0 0 1\n0\n0\n");
  const SceneGeometry g = SceneGeometry::build(s);
  const std::int32_t uvmat = s.mesh(0)->first_material + [&] {
    const auto& mats = s.mesh(0)->file->materials;
    for (std::size_t k = 0; k < mats.size(); ++k)
      if (mats[k].name == "uvmat") return static_cast<std::int32_t>(k);
    return -1;
  }();
  int hits = 0;
  // Every eighth of the grid: vertices, shared edges and diagonals included.
  for (int i = 1; i < 32; ++i) {
    for (int j = 1; j < 32; ++j) {
      const double x = i / 32.0, y = j / 32.0;
      const auto h = g.intersect(down(x, y));
      ASSERT_TRUE(h) << x << " " << y;
      ++hits;
      EXPECT_NEAR(h->t, 4.0, 1e-6);
      EXPECT_EQ(h->object, 0);
      EXPECT_NEAR(std::abs(h->normal_world.z()), 1.0, 1e-12);
      EXPECT_NEAR(h->uv.x(), 2 * x, 1e-6);
      EXPECT_NEAR(h->uv.y(), y, 1e-6);
      EXPECT_EQ(h->modifier, uvmat);
      ASSERT_NE(h->placement, nullptr);
      EXPECT_TRUE(h->flat);
      EXPECT_EQ(h->perturbation, Vec3::Zero());  // no normals in tex.obj
    }
  }
  EXPECT_EQ(hits, 31 * 31);
  EXPECT_FALSE(g.intersect(down(1.01, .5)));
  EXPECT_NEAR(g.boundsMin().z(), 1.0, 1e-6);
}

TEST(MeshGeometry, OwnModifierOverridesTheTriangles) {
  const parser::Scene s = sceneOf("void plastic p 0 0 5 .5 .5 .5 0 0\np mesh grid 3 tex.rtm -s 2\n0\n0\n");
  const auto h = SceneGeometry::build(s).intersect(down(1.1, 1.3));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 1);
  EXPECT_EQ(h->modifier, -1);  // the object's own
  EXPECT_EQ(h->placement, nullptr);
  EXPECT_FALSE(h->flat);
  EXPECT_NEAR(h->uv.x(), 1.1, 1e-6);  // (u,v) still there: 2 * (1.1 / 2)
}

TEST(MeshGeometry, SmoothBallNormals) {
  // smooth.obj: a unit ball with vertex normals, scaled by 2.
  const SceneGeometry g = SceneGeometry::build(sceneOf("void mesh ball 3 smooth.rtm -s 2\n0\n0\n"));
  for (double x : {0.0, .3, .71, -1.2}) {
    const auto h = g.intersect(down(x, .2));
    ASSERT_TRUE(h);
    // The interpolated normal is close to the true sphere's, the facet's
    // geometric normal less so.
    const Vec3 sphere = h->point_world.normalized();
    const Vec3 shading = (h->normal_world + h->perturbation).normalized();
    EXPECT_NEAR((h->normal_world + h->perturbation).norm(), 1.0, 1e-12);
    EXPECT_GT(shading.dot(sphere), h->normal_world.dot(sphere) - 1e-12);
    EXPECT_GT(shading.dot(sphere), 0.99);
    EXPECT_GT(h->normal_world.z(), 0);  // outward: obj2mesh keeps the normals' side
  }
}

TEST(MeshGeometry, BadTransform) {
  try {
    (void)SceneGeometry::build(sceneOf("void mesh grid 3 tex.rtm -t 1\n0\n0\n"));
    FAIL();
  } catch (const parser::SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "t.rad:1: mesh 'grid': bad transform");
  }
}

}  // namespace
}  // namespace engine
