// tpict against real rpict on our own scenes with BSDF and aBSDF windows
// (issue 16). tests/data/bsdf/NAME_rpict.hdr was rendered by
// make_references.sh there (README.md gives the commands), direct only and
// deterministic; ours, run the same way, must have the mean luminance within
// 1% and no fewer pixels within 5% than rpict against itself under other
// random numbers, minus one point.
//
// With ambient light (-ab 1 at rpict's defaults, 200x200 reduced 2x2): against
// window_converged.hdr (rpict -ab 1 -aa 0 -ad 16384, the same reduction), as
// tests/ambient_conformance_test.cpp judges: mean luminance within 3%; in
// 10x10 cells, no fewer cells within 10% than rpict's own -ab 1 at its
// defaults minus 5 points, and a relative RMSE at most 1.5x rpict's.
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

fs::path folder() { return fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "bsdf"; }

class BsdfConformance : public ::testing::TestWithParam<RpictScene> {};

TEST_P(BsdfConformance, MatchesRpict) {
  conformance::expectMatchesRpict(folder(), GetParam(),
                                  "-vf window.vf -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0", TPICT_PATH,
                                  PCOMPARE_PATH);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BsdfConformance,
                         ::testing::Values(RpictScene{"window", 0.9452}, RpictScene{"proxy", 0.9978}),
                         [](const ::testing::TestParamInfo<RpictScene>& i) { return i.param.name; });

TEST(BsdfAmbientConformance, WindowMatchesConverged) {
  const fs::path out = fs::temp_directory_path() / ("tpict_bsdf_ab_" + std::to_string(::getpid()) + ".hdr");
  const std::string render = "cd '" + folder().string() + "' && env -u RAYPATH '" + TPICT_PATH +
                             "' -vf window.vf -x 200 -y 200 -ps 1 -ab 1 -av 0 0 0 window.rad | '" + PFILT_PATH +
                             "' -x /2 -y /2 -r .6 > '" + out.string() + "'";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  const std::string text = conformance::commandOutput(std::string("'") + PCOMPARE_PATH + "' -reduce 10 -tol 0.1 '" +
                                                      out.string() + "' '" +
                                                      (folder() / "window_converged.hdr").string() + "'");
  fs::remove(out);
  // rpict -ab 1 at its defaults against the converged picture (make_references.sh).
  constexpr double kRpictWithin = 0.62, kRpictRmse = 0.0740;
  const double mean_ratio = conformance::field(text, "mean_ratio");
  const double within = conformance::field(text, "within0.1");
  const double rmse = conformance::field(text, "rel_rmse");
  std::printf("window -ab 1: mean_ratio=%.4f within10=%.4f (pass >= %.3f) rel_rmse=%.4f (pass <= %.4f)\n", mean_ratio,
              within, kRpictWithin - 0.05, rmse, 1.5 * kRpictRmse);
  EXPECT_NEAR(mean_ratio, 1.0, 0.03) << text;
  EXPECT_GE(within, kRpictWithin - 0.05) << text;
  EXPECT_LE(rmse, 1.5 * kRpictRmse) << text;
}

// A BSDF file that cannot be used stops tpict at scene load: exit 1, the
// material named with its file and line, no picture.
TEST(BsdfBadInput, RefusedAtSceneLoad) {
  const fs::path dir = fs::temp_directory_path() / ("capict_bsdf_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    FILE* f = std::fopen((dir / name).c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  };
  std::string xml;
  {
    FILE* f = std::fopen((folder() / "clear_glazing.xml").c_str(), "r");
    ASSERT_NE(f, nullptr);
    char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) xml.append(buf, n);
    std::fclose(f);
  }
  // The full basis's data under the half basis's name: 145 x 145 values where 77 x 77 are wanted.
  std::string half = xml;
  for (std::size_t at; (at = half.find("LBNL/Klems Full")) != std::string::npos;) half.replace(at, 15, "LBNL/Klems Half");
  write("half.xml", half);
  write("notxml.xml", "void plastic p 0 0 5 1 1 1 0 0\n");
  const std::string room = "void light l 0 0 3 10 10 10\nl sphere s 0 0 4 0 0 2 .1\n";
  write("notxml.rad", room + "void BSDF pane 6 0 notxml.xml 0 0 1 . 0 0\npane polygon p 0 0 12 0 0 0 1 0 0 1 1 0 0 1 0\n");
  write("half.rad", room + "\nvoid BSDF pane 6 0 half.xml 0 0 1 . 0 0\npane polygon p 0 0 12 0 0 0 1 0 0 1 1 0 0 1 0\n");
  write("missing.rad", room + "void aBSDF pane 5 gone.xml 0 0 1 . 0 0\npane polygon p 0 0 12 0 0 0 1 0 0 1 1 0 0 1 0\n");
  const auto run = [&](const std::string& scene, std::string& err) {
    const std::string cmd = "cd '" + dir.string() + "' && env -u RAYPATH '" + TPICT_PATH + "' -vp .5 .5 1 -vd 0 0 -1 -vu 0 1 0 -x 8 -y 8 " +
                            scene + " > out.hdr 2> err.txt";
    const int status = std::system(cmd.c_str());
    err = conformance::commandOutput("cat '" + (dir / "err.txt").string() + "'");
    EXPECT_EQ(fs::file_size(dir / "out.hdr"), 0u) << scene << ": no partial picture";
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  std::string err;
  EXPECT_NE(run("notxml.rad", err), 0);
  EXPECT_NE(err.find("notxml.rad:3: BSDF 'pane'"), std::string::npos) << err;
  EXPECT_NE(err.find("not a BSDF XML file"), std::string::npos) << err;
  EXPECT_NE(run("half.rad", err), 0);
  EXPECT_NE(err.find("half.rad:4: BSDF 'pane'"), std::string::npos) << err;
  EXPECT_NE(err.find("more than the 5929 values its bases (77 x 77) need"), std::string::npos) << err;
  EXPECT_NE(run("missing.rad", err), 0);
  EXPECT_NE(err.find("missing.rad:3: aBSDF 'pane': cannot find BSDF file \"gone.xml\""), std::string::npos) << err;
  fs::remove_all(dir);
}

}  // namespace
