// tpict -i against real rpict -i (issue 18): a room of plastic, metal, a
// glass pane, a mirror and a lamp (tests/data/irradiance), in which every
// opaque material seen becomes a white Lambertian, the pane is seen
// through and the lamp keeps its radiance. The reference picture was made
// by make_references.sh there (README.md gives the commands), direct only
// and deterministic; ours, run the same way, must have the mean luminance
// within 1% and no fewer pixels within 5% than rpict against itself under
// other random numbers, minus one point.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/rpict_conformance.h"

namespace {

using conformance::RpictScene;

class IrradianceConformance : public ::testing::TestWithParam<RpictScene> {};

TEST_P(IrradianceConformance, MatchesRpict) {
  conformance::expectMatchesRpict(std::filesystem::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "irradiance",
                                  GetParam(),
                                  "-vp 0 -3.8 2 -vd 0 1 -.25 -vh 80 -vv 70 -i -x 200 -y 200 -ab 0 -av .02 .02 .02 "
                                  "-ps 1 -pj 0 -dj 0",
                                  TPICT_PATH, PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(Scenes, IrradianceConformance, ::testing::Values(RpictScene{"irradiance", 1.0}),
                         [](const ::testing::TestParamInfo<RpictScene>& i) { return i.param.name; });

}  // namespace
