// tpict's indirect light against real rpict (issue 5).
//
// At the paper's own settings, `-x 1536 -y 1536 -ps 1 -ab AB | pfilt -x /3
// -y /3 -r .6`, unreduced: these renders fit CI's budget, and reduced ones
// (fewer rays a pixel) fail the RMSE limits although their ambient light is
// as good, because the light sources' edges fall differently into the 64x64
// cells.
//
// Against NAME_converged512.hdr, ours must have (issue 5): mean luminance
// within 3%; reduced to 64x64 cells, no fewer cells within 10% than rpict's
// own ref512 minus 5 points, and a relative RMSE at most 1.5x rpict's. The
// figures are hdrcmp.py's (--reduce 64 --tol 0.1), as pcompare prints them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "rad/test_support.h"
#include "tests/conformance_support.h"

namespace {

namespace fs = std::filesystem;

struct Scene {
  const char* name;
  int bounces;          // the paper's -ab
  double rpict_within;  // rpict's ref512 against converged: cells within 10%
  double rpict_rmse;    // and relative RMSE
};

void PrintTo(const Scene& s, std::ostream* os) { *os << s.name; }


class AmbientConformance : public ::testing::TestWithParam<Scene> {};

TEST_P(AmbientConformance, MatchesConverged) {
  const Scene s = GetParam();
  const fs::path shared = CAPICT_SHARED_DIR;
  const fs::path ref = shared / "reference" / (std::string(s.name) + "_converged512.hdr");
  const fs::path scene_dir = shared / "scenes" / s.name;
  if (!fs::exists(ref) || !fs::exists(scene_dir))
    CAPICT_SHARED_ABSENT("shared folder not found (" << shared << "): ambient conformance skipped");

  const fs::path out = fs::temp_directory_path() /
                       ("tpict_ab_" + std::string(s.name) + "_" + std::to_string(::getpid()) + ".hdr");
  const std::string render = "cd '" + scene_dir.string() + "' && '" + TPICT_PATH + "' -vf " + s.name +
                             ".vf -x 1536 -y 1536 -ps 1 -ab " + std::to_string(s.bounces) + " " + s.name +
                             ".rad | '" + PFILT_PATH + "' -x /3 -y /3 -r .6 > '" + out.string() + "'";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;

  const std::string compare =
      std::string("'") + PCOMPARE_PATH + "' -reduce 64 -tol 0.1 '" + out.string() + "' '" + ref.string() + "'";
  const std::string text = conformance::commandOutput(compare);
  fs::remove(out);
  const double mean_ratio = conformance::field(text, "mean_ratio");
  const double within = conformance::field(text, "within0.1");
  const double rmse = conformance::field(text, "rel_rmse");
  ASSERT_GT(mean_ratio, 0) << compare << "\n" << text;
  std::printf("%s: mean_ratio=%.4f within10=%.4f (pass >= %.3f) rel_rmse=%.4f (pass <= %.4f)\n", s.name,
              mean_ratio, within, s.rpict_within - 0.05, rmse, 1.5 * s.rpict_rmse);
  RecordProperty("mean_ratio", std::to_string(mean_ratio));
  RecordProperty("within10", std::to_string(within));
  RecordProperty("rel_rmse", std::to_string(rmse));
  EXPECT_NEAR(mean_ratio, 1.0, 0.03);
  EXPECT_GE(within, s.rpict_within - 0.05);
  EXPECT_LE(rmse, 1.5 * s.rpict_rmse);
}

INSTANTIATE_TEST_SUITE_P(Scenes, AmbientConformance,
                         ::testing::Values(Scene{"cornell", 2, 0.992, 0.034}, Scene{"corridor", 1, 0.994, 0.030},
                                           Scene{"library", 1, 0.712, 0.022}),
                         [](const ::testing::TestParamInfo<Scene>& i) { return i.param.name; });

}  // namespace
