// tpict against real rpict on scenes of our own that use antimatter (issue
// 16): a wall with holes cut through it (seen through, with reveals shown as
// the wall, two overlapping cuts), balls cut open with their cut faces, a
// cut of a cut, and the eye inside an antimatter sphere seen again in a
// mirror. tests/data/antimatter/NAME_rpict.hdr was rendered by
// make_references.sh there (README.md gives the commands), direct only and
// deterministic; ours, run the same way, must have the mean luminance within
// 1% and no fewer pixels within 5% than rpict against itself under other
// random numbers, minus one point (hdrcmp.py's figures, as pcompare prints
// them).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/rpict_conformance.h"

namespace {

struct Scene {
  conformance::RpictScene scene;
  const char* view;  // as scenes.txt gives it
};

void PrintTo(const Scene& s, std::ostream* os) { *os << s.scene.name; }

class AntimatterConformance : public ::testing::TestWithParam<Scene> {};

TEST_P(AntimatterConformance, MatchesRpict) {
  conformance::expectMatchesRpict(std::filesystem::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "antimatter",
                                  GetParam().scene,
                                  std::string(GetParam().view) +
                                      " -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0",
                                  TPICT_PATH, PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, AntimatterConformance,
    ::testing::Values(Scene{{"portal", 1.0}, "-vp 0 -4 1.5 -vd 0 1 0 -vh 70 -vv 60"},
                      Scene{{"sphere", 0.9950}, "-vp 0 -2.2 2.4 -vd 0 1 -.35 -vh 65 -vv 55"},
                      Scene{{"inside", 1.0}, "-vp 0 -3.5 1.4 -vd 0 1 -.2 -vh 70 -vv 60"}),
    [](const ::testing::TestParamInfo<Scene>& i) { return i.param.scene.name; });

}  // namespace
