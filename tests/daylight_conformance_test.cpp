// Daylight through a window (issue 14): tpict on a room of our own lit by a
// gensky sky and sun, and by a gendaylit sky, both run in-process from the
// scene's inline commands, with our own skybright.cal and perezlum.cal,
// against real rpict's converged pictures (tests/data/daylight; README.md
// there gives the commands). As the ambient conformance does: the paper's
// settings (-ab 1 with the irradiance cache, three rays a pixel each way,
// pfilt /3); mean luminance within 3%; reduced to 32x32 cells, no fewer
// cells within 10% than rpict's own picture at these settings minus 5
// points, and a relative RMSE at most 1.5x rpict's.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/conformance_support.h"

namespace {

namespace fs = std::filesystem;

struct Sky {
  const char* name;
  double rpict_within;  // rpict -ab 1 against the converged picture: cells within 10%
  double rpict_rmse;    // and relative RMSE
};

void PrintTo(const Sky& s, std::ostream* os) { *os << s.name; }


class DaylightConformance : public ::testing::TestWithParam<Sky> {};

TEST_P(DaylightConformance, MatchesConverged) {
  const Sky s = GetParam();
  const fs::path data = fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "daylight";
  const fs::path out =
      fs::temp_directory_path() / ("tpict_daylight_" + std::string(s.name) + "_" + std::to_string(::getpid()) + ".hdr");
  // RAYPATH unset: the sky's function files come from the toolchain's library.
  const std::string render = "cd '" + data.string() + "' && env -u RAYPATH '" + TPICT_PATH +
                             "' -vp 2 3.5 1.4 -vd 0 -1 -.1 -vh 80 -vv 65 -x 384 -y 384 -ps 1 -ab 1 room.rad " +
                             s.name + ".rad | '" + PFILT_PATH + "' -x /3 -y /3 -r .6 > '" + out.string() + "'";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  const std::string compare = std::string("'") + PCOMPARE_PATH + "' -reduce 32 -tol 0.1 '" + out.string() + "' '" +
                              (data / (std::string(s.name) + "_converged.hdr")).string() + "'";
  const std::string text = conformance::commandOutput(compare);
  fs::remove(out);
  const double mean_ratio = conformance::field(text, "mean_ratio");
  const double within = conformance::field(text, "within0.1");
  const double rmse = conformance::field(text, "rel_rmse");
  ASSERT_GT(mean_ratio, 0) << compare << "\n" << text;
  std::printf("%s: mean_ratio=%.4f within10=%.4f (pass >= %.3f) rel_rmse=%.4f (pass <= %.4f)\n", s.name, mean_ratio,
              within, s.rpict_within - 0.05, rmse, 1.5 * s.rpict_rmse);
  RecordProperty("mean_ratio", std::to_string(mean_ratio));
  RecordProperty("within10", std::to_string(within));
  RecordProperty("rel_rmse", std::to_string(rmse));
  EXPECT_NEAR(mean_ratio, 1.0, 0.03);
  EXPECT_GE(within, s.rpict_within - 0.05);
  EXPECT_LE(rmse, 1.5 * s.rpict_rmse);
}

INSTANTIATE_TEST_SUITE_P(Skies, DaylightConformance,
                         ::testing::Values(Sky{"sky", 0.9688, 0.0177}, Sky{"daylit", 0.9170, 0.0235}),
                         [](const ::testing::TestParamInfo<Sky>& i) { return i.param.name; });

}  // namespace
