// tpict against real rpict on scenes of our own with dielectric and
// interface materials (issue 16): a glass of water with a straw (a
// dielectric glass, water as dielectric against the air and interface
// against the glass) on a table under a lamp, and dielectric solids (a
// crystal ball with Hartmann's constant, a slab lighting the floor through
// refracted shadow rays, a prism reflecting totally, a rippled and tinted
// ball, an interface of equal indices). tests/data/dielectric/NAME_rpict.hdr
// was rendered by make_references.sh there (README.md gives the commands),
// direct only and deterministic; ours, run the same way, must have the mean
// luminance within 1% and no fewer pixels within 5% than rpict against
// itself under other random numbers, minus one point (hdrcmp.py's figures,
// as pcompare prints them).
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/rpict_conformance.h"

namespace {

using conformance::RpictScene;

class DielectricConformance : public ::testing::TestWithParam<RpictScene> {};

TEST_P(DielectricConformance, MatchesRpict) {
  conformance::expectMatchesRpict(std::filesystem::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "dielectric", GetParam(),
                                  "-vp 2 .2 1.8 -vd 0 1 -.35 -vh 75 -vv 65 -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0",
                                  TPICT_PATH, PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(Scenes, DielectricConformance,
                         ::testing::Values(RpictScene{"water", 1.0}, RpictScene{"solids", 1.0}),
                         [](const ::testing::TestParamInfo<RpictScene>& i) { return i.param.name; });

}  // namespace
