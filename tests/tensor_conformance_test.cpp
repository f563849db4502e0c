// tpict against real rpict on our own scene with tensor-tree BSDF windows
// (issue 16): a TensorTree3 frosted pane, a TensorTree4 lenticular panel and
// a Lambertian TensorTree3 panel. tests/data/tensor/trees_rpict.hdr was
// rendered by make_references.sh there (README.md gives the commands),
// direct only and deterministic; ours, run the same way, must have the mean
// luminance within 1% and no fewer pixels within 5% than rpict against
// itself under other random numbers, minus one point.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/rpict_conformance.h"

namespace {

namespace fs = std::filesystem;
using conformance::RpictScene;

fs::path folder() { return fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "tensor"; }

TEST(TensorConformance, TreesMatchRpict) {
  // rpict -u+ against its reference: 0.9221, 0.9235, 0.9245 (the lowest counts).
  conformance::expectMatchesRpict(folder(), RpictScene{"trees", 0.9221},
                                  "-vf window.vf -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0", TPICT_PATH,
                                  PCOMPARE_PATH);
}

}  // namespace
