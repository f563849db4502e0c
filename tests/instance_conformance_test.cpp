// tpict on a scene of instances (tests/data/instances: frozen octrees made
// by real oconv -f, nested, transformed, scaled, one instance with a
// modifier of its own, a light inside an instance) against real rpict's
// picture, made by make_references.sh there (README.md gives the commands),
// direct only and deterministic: the mean luminance within 1% and no fewer
// pixels within 5% than rpict against itself under other random numbers,
// minus one point (hdrcmp.py's figures, as pcompare prints them). Then the
// same scene flattened with xform must give the same picture, and bad
// instances (a cycle, a missing octree) a clear error.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/conformance_support.h"

namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "instances";
constexpr const char* kView = "-vp 1 -5.5 3.5 -vd .1 1 -.55 -vh 62 -vv 52 -x 200 -y 200";
constexpr const char* kRender = "-ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0";

fs::path temp(const std::string& what) {
  return fs::temp_directory_path() / ("tpict_instance_" + what + "_" + std::to_string(::getpid()) + ".hdr");
}

// Runs tpict in the data folder (RAYPATH unset: that folder, then the
// toolchain's library) on `scene` into `out`; returns its exit status.
int tpict(const std::string& scene, const fs::path& out, const fs::path& err = "/dev/null") {
  const std::string cmd = "cd '" + kData.string() + "' && env -u RAYPATH '" + TPICT_PATH + "' " + kView + " " +
                          kRender + " " + scene + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string compare(const fs::path& a, const fs::path& b) {
  return conformance::commandOutput(std::string("'") + PCOMPARE_PATH + "' '" + a.string() + "' '" + b.string() + "'");
}

std::string readAll(const fs::path& p) {
  std::string text;
  if (FILE* f = std::fopen(p.c_str(), "rb")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
    std::fclose(f);
  }
  return text;
}

TEST(InstanceConformance, MatchesRpict) {
  const fs::path out = temp("scene");
  ASSERT_EQ(tpict("instances.rad", out), 0);
  const std::string text = compare(out, kData / "instances_rpict.hdr");
  fs::remove(out);
  const double mean_ratio = conformance::field(text, "mean_ratio");
  const double within5 = conformance::field(text, "within0.05");
  constexpr double kRpictWithin5 = 0.9966;  // rpict -u+ against the reference (make_references.sh, lowest of three)
  std::printf("instances: mean_ratio=%.4f within5=%.4f (pass >= %.4f)\n", mean_ratio, within5, kRpictWithin5 - 0.01);
  RecordProperty("mean_ratio", std::to_string(mean_ratio));
  RecordProperty("within5", std::to_string(within5));
  EXPECT_NEAR(mean_ratio, 1.0, 0.01) << text;
  EXPECT_GE(within5, kRpictWithin5 - 0.01) << text;
}

TEST(InstanceConformance, SameAsTheSceneFlattened) {
  const fs::path inst = temp("inst"), flat = temp("flat");
  ASSERT_EQ(tpict("instances.rad", inst), 0);
  ASSERT_EQ(tpict("instances_flat.rad", flat), 0);
  const std::string text = compare(inst, flat);
  // The pixels (the header has the time of the run).
  const auto pixels = [](const std::string& picture) {
    const auto end = picture.find("\n\n");
    return end == std::string::npos ? picture : picture.substr(end);
  };
  const bool identical = pixels(readAll(inst)) == pixels(readAll(flat));
  fs::remove(inst);
  fs::remove(flat);
  std::printf("instanced against flattened: %s%s", identical ? "identical; " : "", text.c_str());
  // The same bytes, although frozen octrees hold their reals to 31 bits
  // (Radiance's portable reals) and the flattened scene the text's.
  EXPECT_TRUE(identical) << text;
}

TEST(InstanceConformance, RecordedSceneFilesAreReadAgain) {
  const fs::path plain = temp("plain"), frozen = temp("frozen");
  ASSERT_EQ(tpict("recorded.rad", plain), 0);
  ASSERT_EQ(tpict("recorded_frozen.rad", frozen), 0);
  const std::string text = compare(plain, frozen);
  fs::remove(plain);
  fs::remove(frozen);
  EXPECT_NEAR(conformance::field(text, "mean_ratio"), 1.0, 1e-6) << text;
  EXPECT_GE(conformance::field(text, "within0.05"), 0.9999) << text;
  EXPECT_GT(conformance::field(text, "mean_b"), 0.01) << text;  // the chairs are seen (nothing else is)
}

TEST(InstanceConformance, CycleIsRefused) {
  const fs::path out = temp("cycle"), err = temp("cycle_err");
  EXPECT_EQ(tpict("cycle.rad", out, err), 1);
  const std::string message = readAll(err);
  EXPECT_TRUE(readAll(out).empty());  // no partial picture
  fs::remove(out);
  fs::remove(err);
  EXPECT_NE(message.find("instance cycle: cycle_a.oct -> cycle_b.oct -> cycle_a.oct"), std::string::npos) << message;
  EXPECT_NE(message.find("instance 'to_a'"), std::string::npos) << message;
}

TEST(InstanceConformance, SceneTextForAnOctreeIsRefused) {
  const fs::path out = temp("notoct"), err = temp("notoct_err");
  EXPECT_EQ(tpict("not_octree.rad", out, err), 1);
  const std::string message = readAll(err);
  EXPECT_TRUE(readAll(out).empty());
  fs::remove(out);
  fs::remove(err);
  EXPECT_NE(message.find("not_octree.rad:2: instance 'text': chair.rad: not an octree"), std::string::npos) << message;
}

TEST(InstanceConformance, MissingOctreeIsRefused) {
  const fs::path out = temp("missing"), err = temp("missing_err");
  EXPECT_EQ(tpict("missing.rad", out, err), 2);  // a system error, as rpict's (and a missing scene file's)
  const std::string message = readAll(err);
  EXPECT_TRUE(readAll(out).empty());
  fs::remove(out);
  fs::remove(err);
  EXPECT_NE(message.find("missing.rad:4: instance 'lost': cannot find octree file \"no_such.oct\""), std::string::npos)
      << message;
}

}  // namespace
