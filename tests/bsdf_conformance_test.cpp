// tpict against real rpict on our own scenes with BSDF and aBSDF windows
// (issue 16). tests/data/bsdf/NAME_rpict.hdr was rendered by
// make_references.sh there (README.md gives the commands), direct only and
// deterministic; ours, run the same way, must have the mean luminance within
// 1% and no fewer pixels within 5% than rpict against itself under other
// random numbers, minus one point.
//
// With ambient light (-ab 1 at rpict's defaults, 200x200 reduced 2x2): against
// window_converged.hdr (rpict -ab 1 -aa 0 -ad 16384, the same reduction), as
// tests/ambient_conformance_test.cpp judges: mean luminance within 3%; in
// 10x10 cells, no fewer cells within 10% than rpict's own -ab 1 at its
// defaults minus 5 points, and a relative RMSE at most 1.5x rpict's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/conformance_support.h"
#include "tests/rpict_conformance.h"

namespace {

namespace fs = std::filesystem;
using conformance::RpictScene;

fs::path folder() { return fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "bsdf"; }

class BsdfConformance : public ::testing::TestWithParam<RpictScene> {};

TEST_P(BsdfConformance, MatchesRpict) {
  conformance::expectMatchesRpict(folder(), GetParam(),
                                  "-vf window.vf -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0", TPICT_PATH,
                                  PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BsdfConformance,
                         ::testing::Values(RpictScene{"window", 0.9452}, RpictScene{"proxy", 0.9978}),
                         [](const ::testing::TestParamInfo<RpictScene>& i) { return i.param.name; });

TEST(BsdfAmbientConformance, WindowMatchesConverged) {
  const fs::path out = fs::temp_directory_path() / ("tpict_bsdf_ab_" + std::to_string(::getpid()) + ".hdr");
  const std::string render = "cd '" + folder().string() + "' && env -u RAYPATH '" + TPICT_PATH +
                             "' -vf window.vf -x 200 -y 200 -ps 1 -ab 1 -av 0 0 0 window.rad | '" + PFILT_PATH +
                             "' -x /2 -y /2 -r .6 > '" + out.string() + "'";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  const std::string text = conformance::commandOutput(std::string("'") + PCOMPARE_PATH + "' -reduce 10 -tol 0.1 '" +
                                                      out.string() + "' '" +
                                                      (folder() / "window_converged.hdr").string() + "'");
  fs::remove(out);
  // rpict -ab 1 at its defaults against the converged picture (make_references.sh).
  constexpr double kRpictWithin = 0.62, kRpictRmse = 0.0740;
  const double mean_ratio = conformance::field(text, "mean_ratio");
  const double within = conformance::field(text, "within0.1");
  const double rmse = conformance::field(text, "rel_rmse");
  std::printf("window -ab 1: mean_ratio=%.4f within10=%.4f (pass >= %.3f) rel_rmse=%.4f (pass <= %.4f)\n", mean_ratio,
              within, kRpictWithin - 0.05, rmse, 1.5 * kRpictRmse);
  EXPECT_NEAR(mean_ratio, 1.0, 0.03) << text;
  EXPECT_GE(within, kRpictWithin - 0.05) << text;
  EXPECT_LE(rmse, 1.5 * kRpictRmse) << text;
}

}  // namespace
