// tpict on meshes inside instanced octrees (tests/data/instance_meshes:
// frozen octrees (oconv -f) holding meshes (obj2mesh),
// instanced twice, once nested and mirrored) and on text patterns inside
// instances and on meshes' own materials, against real rpict's picture
// (make_references.sh there; README.md gives the commands), direct only and
// deterministic: the mean luminance within 1% and no fewer pixels within 5%
// than rpict against itself under other random numbers, minus one point.
// Then the scene flattened with xform must give the same pixels.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/rpict_conformance.h"

namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "instance_meshes";
constexpr const char* kOptions =
    "-vp 2 -.6 1.9 -vd 0 1 -.4 -vh 70 -vv 60 -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0";

TEST(InstanceMeshConformance, MatchesRpict) {
  // rpict -u+ against the reference: make_references.sh, the lowest of three
  // runs (the scene uses no random numbers).
  constexpr double kRpictWithin5 = 1.0;
  conformance::expectMatchesRpict(kData, conformance::RpictScene{"instmesh", kRpictWithin5}, kOptions, TPICT_PATH,
                                  PCOMPARE_PATH);
}

std::string pixels(const fs::path& p) {
  std::string text;
  if (FILE* f = std::fopen(p.c_str(), "rb")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
    std::fclose(f);
  }
  const auto end = text.find("\n\n");  // the header has the time of the run
  return end == std::string::npos ? text : text.substr(end);
}

TEST(InstanceMeshConformance, SameAsTheSceneFlattened) {
  const auto run = [](const std::string& scene, const fs::path& out) {
    const std::string cmd = "cd '" + kData.string() + "' && env -u RAYPATH '" + TPICT_PATH + "' " + kOptions + " " +
                            scene + " > '" + out.string() + "'";
    return std::system(cmd.c_str());
  };
  const std::string id = std::to_string(::getpid());
  const fs::path inst = fs::temp_directory_path() / ("tpict_instmesh_" + id + ".hdr");
  const fs::path flat = fs::temp_directory_path() / ("tpict_instmesh_flat_" + id + ".hdr");
  ASSERT_EQ(run("instmesh.rad", inst), 0);
  ASSERT_EQ(run("instmesh_flat.rad", flat), 0);
  const std::string text = conformance::commandOutput(std::string("'") + PCOMPARE_PATH + "' '" + inst.string() +
                                                      "' '" + flat.string() + "'");
  const bool identical = pixels(inst) == pixels(flat);
  fs::remove(inst);
  fs::remove(flat);
  std::printf("instanced against flattened: %s%s", identical ? "identical; " : "", text.c_str());
  EXPECT_TRUE(identical) << text;
}

}  // namespace
