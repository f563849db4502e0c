// Instances in the whole ray calculation: a scene of instances (nested,
// transformed, scaled, with patterns inside, meshes and text patterns too)
// shades as the same scene flattened with xform; what emits inside an
// instance lights nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "engine/geometry/instance_test_support.h"
#include "engine/tracer.h"
#include "parser/scene.h"
#include "rad/raypath.h"

namespace engine {
namespace {

using instance_test::Files;
using instance_test::loaderOf;
using instance_test::xformed;

// Patterns in the octree's own coordinates (xform gives them the transform
// when flattening; an instance must give them the same coordinates).
constexpr const char* kChair =
    "void brightfunc stripes 2 .55+.45*sin(Px*9+Pz*4) .\n0\n0\n"
    "stripes plastic red 0 0 5 .6 .1 .1 .05 .02\n"
    "void colorfunc tint 4 .3+.7*Pz .4 .2+.3*Py .\n0\n0\n"
    "tint metal steel 0 0 5 .7 .7 .7 .6 .05\n"
    "red polygon seat 0 0 12 0 0 .5  1 0 .5  1 .8 .5  0 .8 .5\n"
    "steel polygon back 0 0 12 0 .8 .5  1 .8 .5  1 .8 1.4  0 .8 1.4\n"
    "red sphere knob 0 0 4 .5 .4 1 .15\n"
    "steel cylinder leg 0 0 7 .1 .1 0 .1 .1 .5 .05\n";

constexpr const char* kRoom =
    "void plastic grey 0 0 5 .5 .5 .5 0 0\n"
    "grey polygon floor 0 0 12 -3 -3 0  3 -3 0  3 3 0  -3 3 0\n"
    "void instance c1 3 chair.oct -rz 90\n0\n0\n"
    "void instance c2 7 chair.oct -s 1.5 -t 1 1 0\n0\n0\n";

constexpr const char* kLights =
    "void light bright 0 0 3 40 40 40\n"
    "bright sphere lamp 0 0 4 2 3 9 .5\n"
    "void light dim 0 0 3 5 5 5\n"
    "dim polygon panel 0 0 12 -4.13 -4.37 6.11  -4.13 12.29 6.11  12.07 12.29 6.11  12.07 -4.37 6.11\n";

// The flattened room, as xform writes it.
std::string flatRoom() {
  return std::string("void plastic grey 0 0 5 .5 .5 .5 0 0\n") +
         "grey polygon floor 0 0 12 -3 -3 0  3 -3 0  3 3 0  -3 3 0\n" + xformed({"-rz", "90"}, kChair) +
         xformed({"-s", "1.5", "-t", "1", "1", "0"}, kChair);
}

RenderOptions directOnly() {
  RenderOptions o;
  o.source_jitter = 0;
  o.ambient_bounces = 0;
  return o;
}

Ray eyeRay(int i, int j, int n) {
  Ray r;
  r.origin_world = Vec3(4.0123, -9.0456, 7.0789);  // no ray along an edge by construction
  const Vec3 dir(-.25 + .9 * (i + .5) / n - .45, 1.0, -.35 + .7 * (j + .5) / n - .35);
  r.dir_world = dir.normalized();
  return r;
}

TEST(TracerInstance, RendersAsTheFlattenedScene) {
  const std::string world = std::string(kLights) + "void instance r1 5 room.oct -t 2 0 0\n0\n0\n" +
                            "void instance r2 9 room.oct -rz 30 -s .8 -t 3 6 .2\n0\n0\n";
  const std::string flat = std::string(kLights) + xformed({"-t", "2", "0", "0"}, flatRoom()) +
                           xformed({"-rz", "30", "-s", ".8", "-t", "3", "6", ".2"}, flatRoom());
  const parser::Scene ws = parser::parseText(world, "world.rad");
  const parser::Scene fs = parser::parseText(flat, "flat.rad");
  const Tracer inst(ws, directOnly(), loaderOf({{"chair.oct", kChair}, {"room.oct", kRoom}}));
  const Tracer ref(fs, directOnly());
  EXPECT_NEAR(inst.sceneSize(), ref.sceneSize(), 1e-9);
  constexpr int kN = 48;
  int lit = 0, differ = 0;
  double worst = 0;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      Sampler sa(1, static_cast<std::uint64_t>(j * kN + i)), sb = sa;
      const TraceResult a = inst.trace(eyeRay(i, j, kN), {}, sa);
      const TraceResult b = ref.trace(eyeRay(i, j, kN), {}, sb);
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(a.radiance[c] - b.radiance[c]) / (1e-3 + std::abs(b.radiance[c]));
        worst = std::max(worst, d);
      }
      if (b.radiance[0] > 0.01) ++lit;
      if (a.radiance[0] != b.radiance[0] || a.radiance[1] != b.radiance[1] || a.radiance[2] != b.radiance[2]) ++differ;
      EXPECT_NEAR(a.distance, b.distance, 1e-9 * (1 + b.distance));
    }
  EXPECT_GT(lit, kN * kN / 6);  // the view does see lit surfaces
  RecordProperty("worst_relative_difference", std::to_string(worst));
  RecordProperty("pixels_not_identical", differ);
  // Identical in practice (every pixel, bit for bit, with this build); the
  // transforms are applied in another order than xform's, so a pixel whose
  // ray grazes an edge might fall either way.
  EXPECT_LT(worst, 1e-5);
  EXPECT_LE(differ, kN * kN / 200);
}

// tests/data/instance_meshes: an octree holding meshes (their own materials,
// text among them, and a modifier of the octree's with a text pattern) and a
// polygon with a colortext, instanced directly and through another octree
// (nested, mirrored), against the scene flattened with xform (which leaves
// the meshes' own materials in the meshes' coordinates and gives the
// octree's patterns its transform).
TEST(TracerInstance, MeshesAndTextInsideInstancesRenderAsFlattened) {
  const std::string dir = CAPICT_SOURCE_DIR "/tests/data/instance_meshes";
  parser::ParseOptions in_dir;
  in_dir.commands.cwd = dir;
  const auto read = [&](const std::string& file) {
    std::ifstream f(dir + "/" + file);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const std::string part = read("part.rad");
  const std::string holder = read("holder.rad");
  const OctreeLoader load = [&](const std::string& file, const parser::Place&) {
    return parser::parseText(file == "part.oct" ? part : holder, file, in_dir);
  };
  const std::string lights =
      "void light lamp 0 0 3 40 40 40\nlamp sphere bulb 0 0 4 2 1.2 2.8 .15\n"
      "void light sky 0 0 3 4 4 4\nsky polygon panel 0 0 12 -1 -1 4  -1 5 4  5 5 4  5 -1 4\n";
  const std::string board = "void mesh board 11 sign.rtm -rx 90 -s .8 -rz 10 -t 1.1 3.3 1.5\n0\n0\n";
  const std::string world = lights + board + "void instance a 7 part.oct -rz -20 -t .3 1.5 .01\n0\n0\n" +
                            "void instance b 8 holder.oct -mx -s .9 -t 3.7 1.9 .03\n0\n0\n";
  const std::string holder_flat = "void plastic stone 0 0 5 .4 .38 .35 0 0\n"
                                  "stone polygon plinth 0 0 12  -.2 -.2 -.01  1.6 -.2 -.01  1.6 1.6 -.01  -.2 1.6 -.01\n" +
                                  xformed({"-rz", "35", "-s", "1.1", "-t", ".6", "0", "0"}, part);
  const std::string flat = lights + board + xformed({"-rz", "-20", "-t", ".3", "1.5", ".01"}, part) +
                           xformed({"-mx", "-s", ".9", "-t", "3.7", "1.9", ".03"}, holder_flat);
  const parser::Scene ws = parser::parseText(world, "world.rad", in_dir);
  const parser::Scene fs = parser::parseText(flat, "flat.rad", in_dir);
  RenderOptions options = directOnly();
  options.function_path = rad::withToolchainLibrary(dir, rad::toolchainLibrary({}));  // tiny.fnt, rayinit.cal
  const Tracer inst(ws, options, load);
  const Tracer ref(fs, options);
  constexpr int kN = 64;
  int differ = 0, lit = 0;
  double worst = 0;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      Ray r;
      r.origin_world = Vec3(2.0123, -.6456, 1.9089);
      r.dir_world = Vec3(-.7 + 1.4 * (i + .5) / kN, 1.0, -.4 - .6 + 1.2 * (j + .5) / kN).normalized();
      Sampler sa(1, static_cast<std::uint64_t>(j * kN + i)), sb = sa;
      const TraceResult a = inst.trace(r, {}, sa);
      const TraceResult b = ref.trace(r, {}, sb);
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(a.radiance[c] - b.radiance[c]) / (1e-3 + std::abs(b.radiance[c])));
      if (b.radiance[0] > 0.01) ++lit;
      if (a.radiance[0] != b.radiance[0] || a.radiance[1] != b.radiance[1] || a.radiance[2] != b.radiance[2]) ++differ;
    }
  EXPECT_GT(lit, kN * kN / 4);
  RecordProperty("worst_relative_difference", std::to_string(worst));
  RecordProperty("pixels_not_identical", differ);
  EXPECT_LT(worst, 1e-5);
  EXPECT_LE(differ, kN * kN / 200);
}

TEST(TracerInstance, LightInsideAnInstanceGlowsButLightsNothing) {
  const std::string lamp_oct =
      "void light hot 0 0 3 100 100 100\n"
      "hot sphere bulb 0 0 4 0 0 0 .3\n";
  const std::string scene_text =
      "void plastic grey 0 0 5 .5 .5 .5 0 0\n"
      "grey polygon floor 0 0 12 -5 -5 0  5 -5 0  5 5 0  -5 5 0\n";
  const parser::Scene inst_scene =
      parser::parseText(scene_text + "void instance lamp 5 lamp.oct -t 0 0 2\n0\n0\n", "world.rad");
  const parser::Scene flat_scene = parser::parseText(scene_text + xformed({"-t", "0", "0", "2"}, lamp_oct), "flat.rad");
  const Tracer inst(inst_scene, directOnly(), loaderOf({{"lamp.oct", lamp_oct}}));
  const Tracer flat(flat_scene, directOnly());
  Ray down;
  down.origin_world = Vec3(1.5, 0, 5);
  down.dir_world = Vec3(0, 0, -1);
  Sampler s(1, 1);
  EXPECT_EQ(inst.trace(down, {}, s).radiance[0], 0.f);  // the floor: no source
  EXPECT_GT(flat.trace(down, {}, s).radiance[0], 0.1f);
  Ray at_bulb = down;
  at_bulb.origin_world = Vec3(0, 0, 5);
  EXPECT_NEAR(inst.trace(at_bulb, {}, s).radiance[0], 100.0, 1e-9);  // seen, it glows
}

}  // namespace
}  // namespace engine
