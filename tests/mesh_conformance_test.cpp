// tpict against real rpict on scenes of our own with `mesh` objects (issue
// 15): meshes real obj2mesh made from OBJ files we wrote, with vertex normals
// and without, with (u,v) coordinates shown by a colorfunc of Lu and Lv,
// per-triangle materials (a void mesh modifier; patterns then in the mesh's
// coordinates) and the mesh object's own modifier overriding them, under
// transforms. tests/data/meshes/NAME_rpict.hdr was rendered by
// make_references.sh there (README.md gives the commands), direct only and
// deterministic; ours, run the same way, must have the mean luminance within
// 1% and no fewer pixels within 5% than rpict against itself under other
// random numbers, minus one point. The figures are hdrcmp.py's, as pcompare
// prints them.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/rpict_conformance.h"

namespace {

using conformance::RpictScene;

class MeshConformance : public ::testing::TestWithParam<RpictScene> {};

TEST_P(MeshConformance, MatchesRpict) {
  conformance::expectMatchesRpict(std::filesystem::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "meshes", GetParam(),
                                  "-vp 2 -.6 1.9 -vd 0 1 -.4 -vh 70 -vv 60 -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0",
                                  TPICT_PATH, PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(Scenes, MeshConformance, ::testing::Values(RpictScene{"meshes", 1.0}, RpictScene{"joined", 1.0}),
                         [](const ::testing::TestParamInfo<RpictScene>& i) { return i.param.name; });

}  // namespace
