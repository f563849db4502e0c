// tpict against real rpict on scenes of our own that use function files,
// patterns, textures, mixtures, function materials and (as they arrive) data,
// pictures and text (issue 14). tests/data/patterns/NAME_rpict.hdr was
// rendered by make_references.sh there (README.md gives the commands), direct
// only and deterministic; ours, run the same way, must have the mean
// luminance within 1% and no fewer pixels within 5% than rpict against
// itself under other random numbers, minus one point. The figures are
// hdrcmp.py's, as pcompare prints them.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/rpict_conformance.h"

namespace {

using conformance::RpictScene;

class PatternConformance : public ::testing::TestWithParam<RpictScene> {};

TEST_P(PatternConformance, MatchesRpict) {
  conformance::expectMatchesRpict(std::filesystem::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "patterns", GetParam(),
                                  "-vp 2 .2 1.8 -vd 0 1 -.35 -vh 75 -vv 65 -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0",
                                  TPICT_PATH, PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PatternConformance,
                         ::testing::Values(RpictScene{"functions", 0.9781}, RpictScene{"data", 0.9750}, RpictScene{"luminaire", 1.0},
                                           RpictScene{"materials", 1.0}, RpictScene{"materialdata", 1.0},
                                           RpictScene{"spectral", 1.0}),
                         [](const ::testing::TestParamInfo<RpictScene>& i) { return i.param.name; });

}  // namespace
