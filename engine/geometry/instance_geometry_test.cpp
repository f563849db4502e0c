#include "engine/geometry/instance_geometry.h"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <string>

#include "engine/geometry/geometry.h"
#include "engine/geometry/instance_test_support.h"
#include "parser/error.h"
#include "rad/error.h"

namespace engine {
namespace {

using instance_test::Files;
using instance_test::loaderOf;
using instance_test::xformed;

// A small model with every kind of surface, off the origin and asymmetric so
// that a wrong transform shows.
constexpr const char* kChair =
    "void plastic red 0 0 5 .6 .1 .1 0 0\n"
    "void plastic blue 0 0 5 .1 .1 .6 0 0\n"
    "red polygon seat 0 0 12 0 0 .5  1 0 .5  1 .8 .5  0 .8 .5\n"
    "blue polygon back 0 0 12 0 .8 .5  1 .8 .5  1 .8 1.4  0 .8 1.4\n"
    "red sphere knob 0 0 4 .5 .4 1 .15\n"
    "blue cylinder leg 0 0 7 .1 .1 0 .1 .1 .5 .05\n"
    "blue cone foot 0 0 8 .9 .1 0 .9 .1 .5 .08 .03\n"
    "red ring plate 0 0 8 .5 .4 .2 0 0 1 .05 .3\n";


Ray ray(const Vec3& o, const Vec3& d) {
  Ray r;
  r.origin_world = o;
  r.dir_world = d.normalized();
  return r;
}

// Rays from around the scene towards points in it.
std::vector<Ray> probes(const Vec3& lo, const Vec3& hi, int n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Ray> out;
  const Vec3 mid = 0.5 * (lo + hi);
  const double r = (hi - lo).norm();
  for (int i = 0; i < n; ++i) {
    // One draw a statement: the order in which a call's arguments are
    // evaluated is unspecified, and the rays must not depend on the compiler.
    const std::array<double, 6> v{u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)};
    const Vec3 target(lo.x() + v[0] * (hi.x() - lo.x()), lo.y() + v[1] * (hi.y() - lo.y()),
                      lo.z() + v[2] * (hi.z() - lo.z()));
    const Vec3 dir = Vec3(v[3] - .5, v[4] - .5, v[5] - .5).normalized();
    const Vec3 origin = mid + 1.5 * r * dir;
    out.push_back(ray(origin, target - origin));
  }
  return out;
}

// Hits through instances against hits on the same scene flattened with
// xform: same distance, normal and surface (told apart by name, as the two
// object tables differ).
void expectSameHits(const std::string& world, const Files& files, const std::string& flat_text) {
  const parser::Scene scene = parser::parseText(world, "world.rad");
  const auto instanced = InstancedScene::assemble(scene, loaderOf(files));
  const SceneGeometry inst = SceneGeometry::build(*instanced);
  const parser::Scene flat_scene = parser::parseText(flat_text, "flat.rad");
  const SceneGeometry flat = SceneGeometry::build(flat_scene);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(inst.boundsMin()[k], flat.boundsMin()[k], 1e-9);
    EXPECT_NEAR(inst.boundsMax()[k], flat.boundsMax()[k], 1e-9);
  }
  int hits = 0;
  for (const Ray& r : probes(flat.boundsMin(), flat.boundsMax(), 4000)) {
    const auto a = inst.intersect(r);
    const auto b = flat.intersect(r);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (!a) continue;
    ++hits;
    EXPECT_NEAR(a->t, b->t, 1e-9 * (1 + b->t));
    EXPECT_NEAR((a->normal_world - b->normal_world).norm(), 0.0, 1e-9);
    EXPECT_NEAR((a->point_world - b->point_world).norm(), 0.0, 1e-9 * (1 + b->t));
    EXPECT_EQ(a->flat, b->flat);
    const parser::Object& oa = instanced->objects().objects()[static_cast<std::size_t>(a->object)];
    const parser::Object& ob = flat_scene.objects()[static_cast<std::size_t>(b->object)];
    EXPECT_EQ(oa.name, ob.name);
    EXPECT_EQ(inst.occluded(r), flat.occluded(r));
  }
  EXPECT_GT(hits, 1000);  // the probes do reach the surfaces
}

TEST(Instance, TransformedInstanceHitsAsFlattened) {
  const std::vector<std::string> a{"-rz", "30", "-s", "2.5", "-t", "3", "-1", ".5"};
  const std::vector<std::string> b{"-rx", "90", "-ry", "-20", "-s", ".4", "-t", "-2", "0", "1"};
  std::string world = "void instance one 9 chair.oct";
  for (const auto& w : a) world += " " + w;
  world += "\n0\n0\nvoid instance two 11 chair.oct";
  for (const auto& w : b) world += " " + w;
  world += "\n0\n0\n";
  expectSameHits(world, {{"chair.oct", kChair}}, xformed(a, kChair) + xformed(b, kChair));
}

TEST(Instance, MirroredInstanceHitsAsFlattened) {
  const std::vector<std::string> a{"-mx", "-rz", "10", "-t", "1", "0", "0"};
  std::string world = "void instance m 8 chair.oct";
  for (const auto& w : a) world += " " + w;
  world += "\n0\n0\n";
  expectSameHits(world, {{"chair.oct", kChair}}, xformed(a, kChair));
}

TEST(Instance, NestedInstancesHitAsFlattened) {
  // room.oct holds the chair's surfaces twice by instance, and a floor.
  const std::string room =
      "void plastic grey 0 0 5 .5 .5 .5 0 0\n"
      "grey polygon floor 0 0 12 -3 -3 0  3 -3 0  3 3 0  -3 3 0\n"
      "void instance c1 3 chair.oct -rz 90\n0\n0\n"
      "void instance c2 7 chair.oct -s 1.5 -t 1 1 0\n0\n0\n";
  const std::string world =
      "void instance r1 5 room.oct -t 10 0 0\n0\n0\n"
      "void instance r2 9 room.oct -rz 45 -s 2 -t 0 8 1\n0\n0\n";
  const std::string flat_room = xformed({"-rz", "90"}, kChair) + xformed({"-s", "1.5", "-t", "1", "1", "0"}, kChair);
  // Flattened as Radiance's xform would: the room's own floor, and its chairs.
  const std::string room_flat = std::string("void plastic grey 0 0 5 .5 .5 .5 0 0\n") +
                                "grey polygon floor 0 0 12 -3 -3 0  3 -3 0  3 3 0  -3 3 0\n" + flat_room;
  const std::string flat =
      xformed({"-t", "10", "0", "0"}, room_flat) + xformed({"-rz", "45", "-s", "2", "-t", "0", "8", "1"}, room_flat);
  expectSameHits(world, {{"chair.oct", kChair}, {"room.oct", room}}, flat);
}

TEST(Instance, InstancesShareTheOctreesGeometry) {
  std::string world;
  for (int i = 0; i < 1000; ++i)
    world += "void instance i" + std::to_string(i) + " 5 chair.oct -t " + std::to_string(i % 40) + " " +
             std::to_string(i / 40) + " 0\n0\n0\n";
  const parser::Scene scene = parser::parseText(world, "world.rad");
  const auto instanced = InstancedScene::assemble(scene, loaderOf({{"chair.oct", kChair}}));
  const SceneGeometry g = SceneGeometry::build(*instanced);
  const SceneGeometry one = SceneGeometry::build(parser::parseText(kChair, "chair.rad"));
  EXPECT_EQ(g.stats().placements, 1000u);
  EXPECT_EQ(g.stats().primitives, one.stats().primitives);  // stored once
  EXPECT_EQ(instanced->octrees().size(), 1u);                // loaded once
  // ... and still hit everywhere: the last chair's seat from above.
  const auto h = g.intersect(ray({39 % 40 + .5, 24 + .2, 5}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 4.5, 1e-12);
}

TEST(Instance, ModifierOfTheInstanceShadesWhatIsInIt) {
  const std::string world =
      "void plastic gold 0 0 5 .8 .6 .1 0 0\n"
      "gold instance dressed 5 chair.oct -t 5 0 0\n0\n0\n"
      "void instance bare 5 chair.oct -t 0 0 0\n0\n0\n";
  const parser::Scene scene = parser::parseText(world, "world.rad");
  const auto instanced = InstancedScene::assemble(scene, loaderOf({{"chair.oct", kChair}}));
  const SceneGeometry g = SceneGeometry::build(*instanced);
  const auto& objects = instanced->objects().objects();
  const auto dressed = g.intersect(ray({5.5, .4, 3}, {0, 0, -1}));
  ASSERT_TRUE(dressed);
  EXPECT_EQ(objects[static_cast<std::size_t>(dressed->object)].name, "dressed");
  EXPECT_EQ(dressed->placement, nullptr);  // o_instance(): its patterns see scene coordinates
  const auto bare = g.intersect(ray({.5, .4, 3}, {0, 0, -1}));
  ASSERT_TRUE(bare);
  const parser::Object& seat = objects[static_cast<std::size_t>(bare->object)];
  EXPECT_EQ(seat.name, "knob");  // the knob sits above the seat
  EXPECT_EQ(instanced->objects().modifierName(seat.modifier), "red");
  ASSERT_NE(bare->placement, nullptr);  // the octree's coordinates
  EXPECT_NEAR(bare->placement->forward.m[3][0], 0.0, 0.0);
  // The octree's objects are not the scene's own: no light source is looked
  // for among them, no name is found.
  EXPECT_EQ(instanced->objects().sceneObjectCount(), 3u);
  EXPECT_EQ(instanced->objects().findModifier("red"), parser::kVoid);
}

TEST(Instance, CycleIsAnErrorNamingTheFileAndObject) {
  const Files files{{"a.oct", "void instance back 1 b.oct\n0\n0\n"}, {"b.oct", "void instance loop 1 a.oct\n0\n0\n"}};
  const parser::Scene scene = parser::parseText("void instance top 1 a.oct\n0\n0\n", "world.rad");
  try {
    (void)InstancedScene::assemble(scene, loaderOf(files));
    FAIL() << "no error";
  } catch (const parser::SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("b.oct"), std::string::npos) << what;
    EXPECT_NE(what.find("instance 'loop'"), std::string::npos) << what;
    EXPECT_NE(what.find("instance cycle: a.oct -> b.oct -> a.oct"), std::string::npos) << what;
  }
  const parser::Scene self = parser::parseText("void instance top 1 s.oct\n0\n0\n", "world.rad");
  EXPECT_THROW((void)InstancedScene::assemble(self, loaderOf({{"s.oct", "void instance me 1 s.oct\n0\n0\n"}})),
               parser::SceneError);
}

TEST(Instance, MissingOctreeAndBadTransform) {
  const parser::Scene missing = parser::parseText("void instance top 1 gone.oct\n0\n0\n", "world.rad");
  try {
    (void)InstancedScene::assemble(missing, loaderOf({}));
    FAIL() << "no error";
  } catch (const rad::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("world.rad:1: instance 'top': cannot find octree file \"gone.oct\""),
              std::string::npos)
        << e.what();
  }
  const parser::Scene bad = parser::parseText("void instance top 3 chair.oct -t 1\n0\n0\n", "world.rad");
  try {
    (void)InstancedScene::assemble(bad, loaderOf({{"chair.oct", kChair}}));
    FAIL() << "no error";
  } catch (const parser::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("world.rad:1: instance 'top': bad transform"), std::string::npos) << e.what();
  }
}

TEST(Instance, MeshesOfTheSceneStayBesideInstances) {
  // The scene's mesh keeps its mesh file (and the modifiers stored in it)
  // when the octrees' objects are appended after it.
  const std::string mesh = "void plastic bandmat 0 0 5 .5 .5 .5 0 0\nvoid mesh m 1 " CAPICT_SOURCE_DIR
                           "/tests/data/meshes/flat.rtm\n0\n0\n";
  const parser::Scene alone = parser::parseText(mesh, "mesh.rad");
  const parser::Scene with = parser::parseText(mesh + "void instance far 5 chair.oct -t 10 0 0\n0\n0\n", "w.rad");
  const auto instanced = InstancedScene::assemble(with, loaderOf({{"chair.oct", kChair}}));
  const SceneGeometry a = SceneGeometry::build(alone), b = SceneGeometry::build(*instanced);
  int hits = 0;
  for (const Ray& r : probes(a.boundsMin(), a.boundsMax(), 500)) {
    const auto ha = a.intersect(r), hb = b.intersect(r);
    if (!ha) {
      // A ray that misses the mesh may go on to the instance, 10 units away.
      if (hb) EXPECT_GT(r.origin_world.x() + hb->t * r.dir_world.x(), a.boundsMax().x() + 5);
      continue;
    }
    ASSERT_TRUE(hb.has_value());
    ++hits;
    EXPECT_EQ(ha->t, hb->t);
    EXPECT_EQ(ha->object, hb->object);
    // The mesh's stored modifiers follow all the scene text's objects, the instance too.
    ASSERT_GE(ha->modifier, 0);
    ASSERT_GE(hb->modifier, 0);
    EXPECT_EQ(alone.objects()[static_cast<std::size_t>(ha->modifier)].name,
              instanced->objects().objects()[static_cast<std::size_t>(hb->modifier)].name);
  }
  EXPECT_GT(hits, 50);
}

// Meshes inside instanced octrees (o_mesh() under o_instance()) against
// the same meshes flattened with xform: the same hits, interpolated normals,
// (u,v), materials, and the coordinates the triangles' own materials see.
TEST(Instance, MeshesInsideInstancesHitAsFlattened) {
  const std::string dir = CAPICT_SOURCE_DIR "/tests/data/meshes/";
  // smooth.rtm: normals, its own materials; tex.rtm: (u,v), its own
  // material; flat.rtm under a modifier of the octree's.
  const std::string part = "void plastic grey 0 0 5 .5 .5 .5 0 0\n"
                           "void mesh ball 9 " + dir + "smooth.rtm -s .5 -rz 30 -t 1.2 .2 .6\n0\n0\n"
                           "void mesh grid 5 " + dir + "tex.rtm -rx 80 -s 1.2\n0\n0\n"
                           "grey mesh facets 2 " + dir + "flat.rtm -mx\n0\n0\n";
  const std::string holder = "void instance inner 9 part.oct -rz 40 -s 1.5 -t 0 3 0\n0\n0\n";
  const std::string world =
      "void instance a 7 part.oct -ry 20 -t 4 0 0\n0\n0\n"
      "void instance b 8 holder.oct -mx -s .7 -t -3 1 .5\n0\n0\n";
  const std::vector<std::string> xa{"-ry", "20", "-t", "4", "0", "0"};
  const std::vector<std::string> xb{"-mx", "-s", ".7", "-t", "-3", "1", ".5"};
  const std::vector<std::string> xi{"-rz", "40", "-s", "1.5", "-t", "0", "3", "0"};
  const std::string flat_text = xformed(xa, part) + xformed(xb, xformed(xi, part));
  const parser::Scene scene = parser::parseText(world, "world.rad");
  const auto instanced =
      InstancedScene::assemble(scene, loaderOf({{"part.oct", part}, {"holder.oct", holder}}));
  const SceneGeometry inst = SceneGeometry::build(*instanced);
  const parser::Scene flat_scene = parser::parseText(flat_text, "flat.rad");
  const SceneGeometry flat = SceneGeometry::build(flat_scene);
  const auto& io = instanced->objects();
  const auto name = [](const parser::Scene& s, std::int32_t i) {
    return i < 0 ? std::string("-") : std::string(s.objects()[static_cast<std::size_t>(i)].name);
  };
  int hits = 0, own = 0, smooth = 0, uv = 0;
  for (const Ray& r : probes(flat.boundsMin(), flat.boundsMax(), 6000)) {
    const auto a = inst.intersect(r);
    const auto b = flat.intersect(r);
    ASSERT_EQ(a.has_value(), b.has_value());
    EXPECT_EQ(inst.occluded(r), flat.occluded(r));
    if (!a) continue;
    ++hits;
    EXPECT_NEAR(a->t, b->t, 1e-9 * (1 + b->t));
    EXPECT_NEAR((a->normal_world - b->normal_world).norm(), 0.0, 1e-9);
    EXPECT_NEAR((a->perturbation - b->perturbation).norm(), 0.0, 1e-9);
    EXPECT_NEAR((a->uv - b->uv).norm(), 0.0, 1e-9);
    EXPECT_EQ(a->flat, b->flat);
    EXPECT_EQ(name(io, a->object), name(flat_scene, b->object));
    EXPECT_EQ(name(io, a->modifier), name(flat_scene, b->modifier));
    // Patterns on the octree's modifiers see the octree's coordinates (the
    // flattened scene's have xform's transform in their own arguments).
    ASSERT_NE(a->placement, nullptr);
    if (b->modifier >= 0) {
      ASSERT_NE(b->placement, nullptr);
      // The mesh's own coordinates, from either side.
      ++own;
      const auto pa = a->placement->inverse.point(a->point_world.data());
      const auto pb = b->placement->inverse.point(b->point_world.data());
      for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(pa[k], pb[k], 1e-9);
      EXPECT_NEAR(a->placement->inverse.scale, b->placement->inverse.scale, 1e-12);
      const Vec3 x = Vec3::UnitX();
      const auto fa = a->placement->forward.vector(x.data());
      const auto fb = b->placement->forward.vector(x.data());
      for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(fa[k], fb[k], 1e-9);
    }
    smooth += b->perturbation != Vec3::Zero();
    uv += b->uv != Vec2::Zero();
  }
  EXPECT_GT(hits, 500);
  EXPECT_GT(own, 100);
  EXPECT_GT(smooth, 100);
  EXPECT_GT(uv, 20);
}

TEST(Instance, MeshInsideAnInstanceWithAModifier) {
  // The instance's modifier shades, in the scene's coordinates; the mesh's
  // normals and (u,v) still come through (o_instance() copies them).
  const std::string dir = CAPICT_SOURCE_DIR "/tests/data/meshes/";
  const std::string part = "void mesh grid 3 " + dir + "tex.rtm -s 2\n0\n0\n";
  const parser::Scene scene = parser::parseText(
      "void plastic gold 0 0 5 .8 .6 .1 0 0\ngold instance g 5 part.oct -t 0 0 1\n0\n0\n", "w.rad");
  const auto instanced = InstancedScene::assemble(scene, loaderOf({{"part.oct", part}}));
  const auto h = SceneGeometry::build(*instanced).intersect(ray({1.1, 1.3, 5}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(instanced->objects().objects()[static_cast<std::size_t>(h->object)].name, "g");
  EXPECT_EQ(h->modifier, -1);
  EXPECT_EQ(h->placement, nullptr);
  EXPECT_NEAR(h->t, 4.0, 1e-9);
  EXPECT_NEAR(h->uv.x(), 1.1, 1e-6);  // 2 * (1.1 / 2)
  EXPECT_NEAR(h->uv.y(), .65, 1e-6);
}

TEST(Instance, WithoutALoaderInstancesAreRefused) {
  EXPECT_THROW((void)SceneGeometry::build(parser::parseText("void instance top 1 a.oct\n0\n0\n", "w.rad")),
               parser::SceneError);
}

}  // namespace
}  // namespace engine
