// Meshes in the whole ray calculation: the patterns on a mesh's own
// materials work in the mesh's coordinates (Radiance's rox, o_mesh()),
// text too: sign.rtm (tests/data/instance_meshes, its triangles' own
// colortext and brighttext materials) under a transform shades as the same
// panel made of two polygons, the materials and polygons flattened with
// xform by that transform.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "engine/geometry/instance_test_support.h"
#include "engine/tracer.h"
#include "parser/scene.h"
#include "rad/raypath.h"

namespace engine {
namespace {

TEST(TracerMesh, TextOnTheMeshsOwnMaterialsIsInItsCoordinates) {
  const std::string dir = CAPICT_SOURCE_DIR "/tests/data/instance_meshes";
  parser::ParseOptions in_dir;
  in_dir.commands.cwd = dir;
  std::ifstream f(dir + "/signmats.rad");
  const std::string mats{std::istreambuf_iterator<char>(f), {}};
  // sign.obj's panel: x 0..2, y 0..1, its left half signa, its right signb.
  const std::string panel = mats +
                            "signa polygon left 0 0 12  0 0 0  1 0 0  1 1 0  0 1 0\n"
                            "signb polygon right 0 0 12  1 0 0  2 0 0  2 1 0  1 1 0\n";
  const std::string lights = "void light sky 0 0 3 4 4 4\nsky polygon top 0 0 12 -2 -2 4  -2 6 4  6 6 4  6 -2 4\n";
  const std::vector<std::string> xf{"-rx", "90", "-s", "1.3", "-rz", "15", "-t", ".3", "2", ".2"};
  std::string mesh = "void mesh board 11 sign.rtm";
  for (const std::string& w : xf) mesh += " " + w;
  const parser::Scene ms = parser::parseText(lights + mesh + "\n0\n0\n", "mesh.rad", in_dir);
  const parser::Scene ps = parser::parseText(lights + instance_test::xformed(xf, panel), "flat.rad", in_dir);
  RenderOptions options;
  options.source_jitter = 0;
  options.ambient_bounces = 0;
  options.function_path = rad::withToolchainLibrary(dir, rad::toolchainLibrary({}));  // tiny.fnt, rayinit.cal
  const Tracer a(ms, options), b(ps, options);
  constexpr int kN = 64;
  int seen = 0, differ = 0;
  double worst = 0, lo = 1e30, hi = 0;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      Ray r;
      r.origin_world = Vec3(1.6123, -2.0456, 1.0789);
      r.dir_world = Vec3(-.5 + (i + .5) / kN, 1.0, -.4 + .8 * (j + .5) / kN).normalized();
      Sampler sa(1, static_cast<std::uint64_t>(j * kN + i)), sb = sa;
      const TraceResult ta = a.trace(r, {}, sa), tb = b.trace(r, {}, sb);
      if (tb.distance >= kHuge) continue;  // a miss
      ++seen;
      lo = std::min(lo, static_cast<double>(tb.radiance[1]));
      hi = std::max(hi, static_cast<double>(tb.radiance[1]));
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(ta.radiance[c] - tb.radiance[c]) / (1e-3 + std::abs(tb.radiance[c])));
      if (ta.radiance[0] != tb.radiance[0] || ta.radiance[1] != tb.radiance[1] || ta.radiance[2] != tb.radiance[2])
        ++differ;
    }
  EXPECT_GT(seen, kN * kN / 4);  // the panel fills much of the view
  EXPECT_GT(hi, 2 * lo);         // and the glyphs show on it
  RecordProperty("pixels_not_identical", differ);
  // Two triangles against one polygon: a ray along a diagonal may fall
  // either way, nothing else differs.
  EXPECT_LE(differ, kN * kN / 200);
  EXPECT_LT(worst, 1e-4) << differ;
}

}  // namespace
}  // namespace engine
