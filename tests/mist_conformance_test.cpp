// tpict against real rpict on scenes of our own with mist and the global
// participating medium (issue 16): spotlights in a room full of mist that
// names them (the eye inside it), the global medium of -me/-ma alone, and
// mist volumes seen from outside with their sources. tests/data/mist/
// NAME_rpict.hdr was rendered by make_references.sh there (README.md gives
// the commands), direct only and deterministic; ours, run the same way, must
// have the mean luminance within 1% and no fewer pixels within 5% than rpict
// against itself under other random numbers (the lowest of three runs),
// minus one point. With ambient light (-ab 1), against the converged
// picture of make_converged.sh, as tests/ambient_conformance_test.cpp does:
// mean within 3%, reduced to 25x27 cells (pcompare -reduce 25) no fewer
// within 10% than rpict's own minus 5 points, relative RMSE at most 1.5x rpict's.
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

const char* const kView = "-vp 2 .2 1.6 -vd 0 1 -.15 -vh 75 -vv 65 -x 200 -y 200";

struct MistScene {
  conformance::RpictScene scene;
  const char* options;  // the scene's own (scenes.txt)
};

void PrintTo(const MistScene& s, std::ostream* os) { *os << s.scene.name; }

fs::path folder() { return fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "mist"; }

class MistConformance : public ::testing::TestWithParam<MistScene> {};

TEST_P(MistConformance, MatchesRpict) {
  const MistScene& s = GetParam();
  conformance::expectMatchesRpict(folder(), s.scene,
                                  std::string(kView) + " -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0 " + s.options,
                                  TPICT_PATH, PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(Scenes, MistConformance,
                         ::testing::Values(MistScene{{"spots", 0.9033}, ""},
                                           MistScene{{"medium", 1.0}, "-me .08 .1 .12 -ma .6 .6 .6"},
                                           MistScene{{"volume", 0.9959}, "-ms .05"}),
                         [](const ::testing::TestParamInfo<MistScene>& i) { return i.param.scene.name; });

// rpict at the test's settings against the converged picture
// (make_converged.sh; the worst of three runs). The RMSE is mostly the
// light sources' edges, which -pj's jitter moves from run to run.
constexpr double kRpictWithin10 = 0.9970;
constexpr double kRpictRmse = 0.4365;

TEST(MistAmbientConformance, MatchesConverged) {
  const fs::path out = fs::temp_directory_path() / ("tpict_mist_ab1_" + std::to_string(::getpid()) + ".hdr");
  const std::string render = "cd '" + folder().string() + "' && env -u RAYPATH '" + TPICT_PATH + "' " + kView +
                             " -ab 1 -av .02 .02 .02 -ms .05 -ps 1 volume.rad > '" + out.string() + "'";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  const std::string compare = std::string("'") + PCOMPARE_PATH + "' -reduce 25 -tol 0.1 '" + out.string() + "' '" +
                              (folder() / "volume_ab1_converged.hdr").string() + "'";
  const std::string text = conformance::commandOutput(compare);
  fs::remove(out);
  const double mean_ratio = conformance::field(text, "mean_ratio");
  const double within = conformance::field(text, "within0.1");
  const double rmse = conformance::field(text, "rel_rmse");
  std::printf("volume -ab 1: mean_ratio=%.4f within10=%.4f (pass >= %.3f) rel_rmse=%.4f (pass <= %.4f)\n", mean_ratio,
              within, kRpictWithin10 - 0.05, rmse, 1.5 * kRpictRmse);
  RecordProperty("mean_ratio", std::to_string(mean_ratio));
  RecordProperty("within10", std::to_string(within));
  RecordProperty("rel_rmse", std::to_string(rmse));
  EXPECT_NEAR(mean_ratio, 1.0, 0.03) << text;
  EXPECT_GE(within, kRpictWithin10 - 0.05) << text;
  EXPECT_LE(rmse, 1.5 * kRpictRmse) << text;
}

// The same picture whatever the thread count: each view segment's
// in-scattering has its own stream, with the ordered irradiance cache too.
TEST(MistThreads, SamePictureWhateverTheThreadCount) {
  for (const std::string options : {"-ab 0 -ms .05", "-ab 1 -ms .05 -me .02 .02 .02 -ma .5 .5 .5"}) {
    fs::path outs[2];
    for (int threads = 1; threads <= 2; ++threads) {
      fs::path& out = outs[threads - 1];
      out = fs::temp_directory_path() /
            ("tpict_mist_n" + std::to_string(threads) + "_" + std::to_string(::getpid()) + ".hdr");
      const std::string render = "cd '" + folder().string() + "' && env -u RAYPATH '" + TPICT_PATH + "' " + kView +
                                 " -x 100 -y 100 -n " + std::to_string(threads) + " " + options + " volume.rad > '" +
                                 out.string() + "'";
      ASSERT_EQ(std::system(render.c_str()), 0) << render;
    }
    const std::string text =
        conformance::commandOutput("'" + std::string(PCOMPARE_PATH) + "' '" + outs[0].string() + "' '" + outs[1].string() + "'");
    fs::remove(outs[0]);
    fs::remove(outs[1]);
    EXPECT_NE(text.find(" max_diff=0 "), std::string::npos) << options << "\n" << text;
  }
}

}  // namespace
