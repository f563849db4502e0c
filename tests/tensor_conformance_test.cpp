// tpict against real rpict on our own scene with tensor-tree BSDF windows
// (issue 16): a TensorTree3 frosted pane, a TensorTree4 lenticular panel and
// a Lambertian TensorTree3 panel. tests/data/tensor/trees_rpict.hdr was
// rendered by make_references.sh there (README.md gives the commands),
// direct only and deterministic; ours, run the same way, must have the mean
// luminance within 1% and no fewer pixels within 5% than rpict against
// itself under other random numbers, minus one point.
//
// With ambient light (-ab 1 at rpict's defaults, 200x200 reduced 2x2): against
// trees_converged.hdr (rpict -ab 1 -aa 0 -ad 16384, the same reduction), as
// tests/ambient_conformance_test.cpp judges: mean luminance within 3%; in
// 10x10 cells, no fewer cells within 10% than rpict's own -ab 1 at its
// defaults minus 5 points, and a relative RMSE at most 1.5x rpict's.
//
// A tree that cannot be read stops tpict at scene load.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/conformance_support.h"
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

TEST(TensorAmbientConformance, TreesMatchConverged) {
  const fs::path out = fs::temp_directory_path() / ("tpict_tensor_ab_" + std::to_string(::getpid()) + ".hdr");
  const std::string render = "cd '" + folder().string() + "' && env -u RAYPATH '" + TPICT_PATH +
                             "' -vf window.vf -x 200 -y 200 -ps 1 -ab 1 -av 0 0 0 trees.rad | '" + PFILT_PATH +
                             "' -x /2 -y /2 -r .6 > '" + out.string() + "'";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  const std::string text = conformance::commandOutput(std::string("'") + PCOMPARE_PATH + "' -reduce 10 -tol 0.1 '" +
                                                      out.string() + "' '" +
                                                      (folder() / "trees_converged.hdr").string() + "'");
  fs::remove(out);
  // rpict -ab 1 at its defaults against the converged picture (make_references.sh).
  constexpr double kRpictWithin = 0.64, kRpictRmse = 0.0631;
  const double mean_ratio = conformance::field(text, "mean_ratio");
  const double within = conformance::field(text, "within0.1");
  const double rmse = conformance::field(text, "rel_rmse");
  std::printf("trees -ab 1: mean_ratio=%.4f within10=%.4f (pass >= %.3f) rel_rmse=%.4f (pass <= %.4f)\n", mean_ratio,
              within, kRpictWithin - 0.05, rmse, 1.5 * kRpictRmse);
  EXPECT_NEAR(mean_ratio, 1.0, 0.03) << text;
  EXPECT_GE(within, kRpictWithin - 0.05) << text;
  EXPECT_LE(rmse, 1.5 * kRpictRmse) << text;
}

// A tensor-tree file that cannot be used stops tpict at scene load: exit
// 1, the material named with its file and line, no picture.
TEST(TensorBadInput, RefusedAtSceneLoad) {
  const fs::path dir = fs::temp_directory_path() / ("capict_tensor_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    FILE* f = std::fopen((dir / name).c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  };
  const std::string head =
      "<WindowElement><Optical><Layer><DataDefinition><IncidentDataStructure>TensorTree3</IncidentDataStructure>"
      "</DataDefinition><WavelengthData><Wavelength>Visible</Wavelength><WavelengthDataBlock>"
      "<WavelengthDataDirection>Reflection Back</WavelengthDataDirection>";
  const std::string tail = "</WavelengthDataBlock></WavelengthData></Layer></Optical></WindowElement>\n";
  write("count.xml", head + "<AngleBasis>LBNL/Shirley-Chiu</AngleBasis><ScatteringData>\n{ 1 2 3 }</ScatteringData>" + tail);
  write("basis.xml", head + "<AngleBasis>LBNL/Klems Full</AngleBasis><ScatteringData>{ 1 }</ScatteringData>" + tail);
  const std::string room = "void light l 0 0 3 10 10 10\nl sphere s 0 0 4 0 0 2 .1\n";
  for (const char* name : {"count", "basis"})
    write(std::string(name) + ".rad", room + "void BSDF pane 6 0 " + name +
                                          ".xml 0 0 1 . 0 0\npane polygon p 0 0 12 0 0 0 1 0 0 1 1 0 0 1 0\n");
  const auto run = [&](const std::string& scene, std::string& err) {
    const std::string cmd = "cd '" + dir.string() + "' && env -u RAYPATH '" + TPICT_PATH +
                            "' -vp .5 .5 1 -vd 0 0 -1 -vu 0 1 0 -x 8 -y 8 " + scene + " > out.hdr 2> err.txt";
    const int status = std::system(cmd.c_str());
    err = conformance::commandOutput("cat '" + (dir / "err.txt").string() + "'");
    EXPECT_EQ(fs::file_size(dir / "out.hdr"), 0u) << scene << ": no partial picture";
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  std::string err;
  EXPECT_EQ(run("count.rad", err), 1);
  EXPECT_NE(err.find("count.rad:3: BSDF 'pane': count.xml:1: tensor tree leaf with 3 values"), std::string::npos)
      << err;
  EXPECT_EQ(run("basis.rad", err), 1);
  EXPECT_NE(err.find("basis.rad:3: BSDF 'pane': basis.xml:1: unsupported angle basis 'LBNL/Klems Full'"),
            std::string::npos)
      << err;
  fs::remove_all(dir);
}

}  // namespace
