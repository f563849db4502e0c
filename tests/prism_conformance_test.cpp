// tpict against real rpict on scenes of our own that use prism1 and prism2
// (issue 16): a lamp above a panel that redirects its light by a function
// file (prism.cal), as virtual sources (-dr) and for the view rays that see
// through it. tests/data/prism/NAME_rpict.hdr was rendered by
// make_references.sh there (README.md gives the commands), direct only and
// deterministic; ours, run the same way, must have the mean luminance within
// 1% and no fewer pixels within 5% than rpict against itself under other
// random numbers, minus one point (hdrcmp.py's figures, as pcompare prints
// them).
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/rpict_conformance.h"

namespace {

using conformance::RpictScene;

class PrismConformance : public ::testing::TestWithParam<RpictScene> {};

TEST_P(PrismConformance, MatchesRpict) {
  conformance::expectMatchesRpict(std::filesystem::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "prism", GetParam(),
                                  "-vp 0 -3.8 2 -vd 0 1 -.25 -vh 80 -vv 70 -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 "
                                  "-pj 0 -dj 0",
                                  TPICT_PATH, PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PrismConformance,
                         ::testing::Values(RpictScene{"prism1", 1.0}, RpictScene{"prism2", 1.0}),
                         [](const ::testing::TestParamInfo<RpictScene>& i) { return i.param.name; });

}  // namespace
