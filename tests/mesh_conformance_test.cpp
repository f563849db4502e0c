// tpict against real rpict on scenes of our own with `mesh` objects (issue
// 15): meshes real obj2mesh made from OBJ files we wrote, with vertex normals
// and without, with (u,v) coordinates shown by a colorfunc of Lu and Lv,
// per-triangle materials (a void mesh modifier; patterns then in the mesh's
// coordinates) and the mesh object's own modifier overriding them, under
// transforms. tests/data/meshes/NAME_rpict.hdr was rendered by
// make_references.sh there (README.md gives the commands), direct only and
// deterministic; ours, run the same way, must have the mean luminance within
// 1% and no fewer pixels within 5% than rpict against itself under other
// random numbers, minus one point. The figures are hdrcmp.py's, as pcompare
// prints them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/conformance_support.h"

namespace {

namespace fs = std::filesystem;

struct Scene {
  const char* name;
  double rpict_within5;  // rpict -u+ against the reference (make_references.sh; the lowest of three runs)
};

void PrintTo(const Scene& s, std::ostream* os) { *os << s.name; }



class MeshConformance : public ::testing::TestWithParam<Scene> {};

TEST_P(MeshConformance, MatchesRpict) {
  const Scene s = GetParam();
  const fs::path data = fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "meshes";
  const fs::path out = fs::temp_directory_path() /
                       ("tpict_mesh_" + std::string(s.name) + "_" + std::to_string(::getpid()) + ".hdr");
  // RAYPATH unset: the scene's folder, then the toolchain's own library.
  const std::string render = "cd '" + data.string() + "' && env -u RAYPATH '" + TPICT_PATH +
                             "' -vp 2 -.6 1.9 -vd 0 1 -.4 -vh 70 -vv 60 -x 200 -y 200 -ab 0 -av .02 .02 .02"
                             " -ps 1 -pj 0 -dj 0 " + s.name + ".rad > '" + out.string() + "'";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  const std::string text = conformance::commandOutput(std::string("'") + PCOMPARE_PATH + "' '" + out.string() + "' '" +
                               (data / (std::string(s.name) + "_rpict.hdr")).string() + "'");
  fs::remove(out);
  const double mean_ratio = conformance::field(text, "mean_ratio");
  const double within5 = conformance::field(text, "within0.05");
  std::printf("%s: mean_ratio=%.4f within5=%.4f (pass >= %.4f)\n", s.name, mean_ratio, within5,
              s.rpict_within5 - 0.01);
  RecordProperty("mean_ratio", std::to_string(mean_ratio));
  RecordProperty("within5", std::to_string(within5));
  EXPECT_NEAR(mean_ratio, 1.0, 0.01) << text;
  EXPECT_GE(within5, s.rpict_within5 - 0.01) << text;
}

INSTANTIATE_TEST_SUITE_P(Scenes, MeshConformance, ::testing::Values(Scene{"meshes", 1.0}, Scene{"joined", 1.0}),
                         [](const ::testing::TestParamInfo<Scene>& i) { return i.param.name; });

}  // namespace
