// tpict against real rpict on scenes of our own with the anisotropic
// materials (issue 16): plastic2, metal2, trans2, ashik2 and WGMDfunc,
// oriented by constant vectors and by a function file's, with transforms
// and a texture. tests/data/aniso/NAME_rpict.hdr was rendered by
// make_references.sh there (README.md gives the commands), direct only and
// deterministic; ours, run the same way, must have the mean luminance within
// 1% and no fewer pixels within 5% than rpict against itself under other
// random numbers, minus one point (the rough specular rays are random: the
// lowest of three runs). The figures are hdrcmp.py's, as pcompare prints them.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/rpict_conformance.h"

namespace {

using conformance::RpictScene;

class AnisoConformance : public ::testing::TestWithParam<RpictScene> {};

TEST_P(AnisoConformance, MatchesRpict) {
  conformance::expectMatchesRpict(std::filesystem::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "aniso", GetParam(),
                                  "-vp 2 .2 1.8 -vd 0 1 -.35 -vh 75 -vv 65 -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0",
                                  TPICT_PATH, PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(Scenes, AnisoConformance,
                         ::testing::Values(RpictScene{"metal2", 0.7884}, RpictScene{"plastic2", 1.0},
                                           RpictScene{"trans2", 0.8861}, RpictScene{"ashik2", 0.7760},
                                           RpictScene{"wgmd", 0.9464}),
                         [](const ::testing::TestParamInfo<RpictScene>& i) { return i.param.name; });

}  // namespace
