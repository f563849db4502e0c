// tpict against real rpict on our own scene with tensor-tree BSDF windows
// (issue 16): a TensorTree3 frosted pane, a TensorTree4 lenticular panel and
// a Lambertian TensorTree3 panel. tests/data/tensor/trees_rpict.hdr was
// rendered by make_references.sh there (README.md gives the commands),
// direct only and deterministic; ours, run the same way, must have the mean
// luminance within 1% and no fewer pixels within 5% than rpict against
// itself under other random numbers, minus one point.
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
