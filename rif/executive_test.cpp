// rad's executive on a fake host: which steps run for which file dates
// (octree rebuilt when a scene file is newer, pictures kept when newer than
// the octree, the ambient file removed when older), and the commands' form.
#include "rif/executive.h"

#include <gtest/gtest.h>

#include <map>

namespace rif {
namespace {

struct FakeHost {
  std::map<std::string, std::int64_t> dates;
  std::vector<std::string> shown;
  std::map<std::string, std::string> written;
  std::string output;
  int fail_at = -1;  // index of the step that fails
  Host host() {
    Host h;
    h.file_date = [this](const std::string& p) {
      const auto it = dates.find(p);
      return it == dates.end() ? std::int64_t{0} : it->second;
    };
    h.now = [] { return std::int64_t{1000}; };
    h.perform = [this](const Step& s) {
      if (s.kind == StepKind::kDiscard) {
        shown.push_back("(discard " + s.path + ")");
        return 0;
      }
      shown.push_back(s.text);
      return static_cast<int>(shown.size()) - 1 == fail_at ? 1 : 0;
    };
    h.scene_bounds = [](const std::vector<std::string>&) { return Bounds{0, 6, 0, 4, 0, 3}; };
    h.octree_cube = [](const std::string&) { return Cube{-1, -2, -3, 8}; };
    h.write_file = [this](const std::string& p, const std::string& t) { written[p] = t; };
    h.output = [this](const std::string& t) { output += t; };
    h.warn = [](const std::string&) {};
    h.temp_name = [] { return std::string("ilTEMP"); };
    return h;
  }
};

Variables settings(const std::string& text) {
  Variables v;
  loadRif(v, text, "t.rif");
  checkValues(v);
  return v;
}

constexpr const char* kRif = "scene= s.rad\nZONE= I 0 6 0 4 0 3\nview= a -vp 1 1 1\nview= b -vp 2 2 2\n";

TEST(Executive, BuildsTheOctreeAndRendersEveryView) {
  FakeHost f;
  f.dates = {{"s.rad", 100}};
  Variables v = settings(kRif);
  RunSettings rs;
  rs.rif_name = "t.rif";
  rs.dry_run = true;
  runRad(v, rs, f.host());
  // getbbox size 6 over the zone: (int)(16 * 6 * 3 / 13) = 22.
  const std::string opts =
      " -dp 128 -ar 22 -ds 0 -dt .1 -dc .5 -dr 0 -ss 0 -st .5 -aa .3 -ad 256 -as 0 -av 0.01 0.01 0.01 -lr 6 -lw .001"
      " -ps 8 -pt .16";
  const std::vector<std::string> want = {
      "oconv s.rad > t.oct",
      "capict -vp 1 1 1 -x 512 -y 512" + opts + " t.oct > t_a.unf",
      "pfilt t_a.unf > t_a.hdr",
      "rm -f t_a.unf",
      "capict -vp 2 2 2 -x 512 -y 512" + opts + " t.oct > t_b.unf",
      "pfilt t_b.unf > t_b.hdr",
      "rm -f t_b.unf",
  };
  EXPECT_EQ(f.shown, want);
}

TEST(Executive, UpToDateFilesAreKept) {
  FakeHost f;
  // The octree is newer than the scene; view a's picture newer than the octree.
  f.dates = {{"s.rad", 100}, {"t.oct", 200}, {"t_a.hdr", 300}, {"amb", 150}};
  Variables v = settings(std::string(kRif) + "AMB= amb\nQUAL=H\nIND=1\n");
  RunSettings rs;
  rs.rif_name = "t.rif";
  rs.dry_run = false;
  runRad(v, rs, f.host());
  ASSERT_EQ(f.shown.size(), 5U);
  EXPECT_EQ(f.shown[0], "rm -f amb");  // older than the octree
  // The octree's cube (size 8) gives -ar now: (int)(64 * 8 / (13 / 3)) = 118.
  EXPECT_NE(f.shown[1].find(" -ar 118 "), std::string::npos) << f.shown[1];
  EXPECT_EQ(f.shown[1].substr(0, 24), "capict -vp 2 2 2 -dp 204");
  EXPECT_NE(f.shown[1].find(" -x 64 -y 64 -ps 1 t.oct > /dev/null"), std::string::npos);  // the overture
  EXPECT_EQ(f.shown[2].substr(0, 31), "capict -vp 2 2 2 -x 1536 -y 153");
  EXPECT_EQ(f.shown[3], "pfilt -m .25 -x /3 -y /3 t_b.unf > t_b.hdr");
}

TEST(Executive, NewerSceneRebuildsAndAnInterruptedRenderContinues) {
  FakeHost f;
  f.dates = {{"s.rad", 500}, {"t.oct", 200}, {"t_a.unf", 2000}};
  Variables v = settings(std::string(kRif) + "view= a -vp 1 1 1\n");
  RunSettings rs;
  rs.rif_name = "t.rif";
  rs.view = "a";
  runRad(v, rs, f.host());
  ASSERT_EQ(f.shown.size(), 4U);
  EXPECT_EQ(f.shown[0], "oconv s.rad > t.oct");
  EXPECT_EQ(f.shown[1].substr(0, 12), "capict -dp 1");
  EXPECT_NE(f.shown[1].find(" -ro t_a.unf t.oct"), std::string::npos);
}

TEST(Executive, IllumFilesGoThroughMkillum) {
  FakeHost f;
  f.dates = {{"s.rad", 100}, {"w.rad", 100}};
  Variables v = settings("scene= s.rad\nillum= w.rad\nZONE= I 0 1 0 1 0 1\nview= -vf v.vf\nmkillum= -ab 1\n");
  RunSettings rs;
  rs.rif_name = "dir/t.rif";
  rs.dry_run = true;
  runRad(v, rs, f.host());
  ASSERT_GE(f.shown.size(), 6U);
  EXPECT_EQ(f.shown[0], "oconv s.rad > dir/t.oct");
  EXPECT_EQ(f.shown[1], "oconv -i dir/t.oct w.rad > dir/t0.oct");
  EXPECT_EQ(f.shown[2], "mkillum -ab 1 dir/t0.oct \"<\" w.rad > ilTEMP");
  EXPECT_EQ(f.shown[3], "rm -f dir/t0.oct");
  EXPECT_EQ(f.shown[4], "oconv -f -i dir/t.oct ilTEMP > dir/t1.oct");
  EXPECT_EQ(f.shown[5], "rm -f ilTEMP");
  EXPECT_NE(f.shown[6].find(" dir/t1.oct > dir/t_1.unf"), std::string::npos) << f.shown[6];
}

TEST(Executive, OptionsFileRawFileAndThreads) {
  FakeHost f;
  f.dates = {{"s.rad", 100}};
  Variables v = settings(std::string(kRif) + "OPTFILE= o.opt\nRAWFILE= raw\nrender= @more.opt\n");
  RunSettings rs;
  rs.rif_name = "t.rif";
  rs.dry_run = true;
  rs.processes = 3;
  rs.view = "1";
  runRad(v, rs, f.host());
  EXPECT_EQ(f.written["o.opt"],
            "-dp 128\n-ar 22\n-ds 0\n-dt .1\n-dc .5\n-dr 0\n-ss 0\n-st .5\n-aa .3\n-ad 256\n-as 0\n"
            "-av 0.01 0.01 0.01\n-lr 6\n-lw .001\n@more.opt\n");
  ASSERT_EQ(f.shown.size(), 4U);
  EXPECT_EQ(f.shown[1], "capict -n 3 -vp 1 1 1 -x 512 -y 512 @o.opt -ps 8 -pt .16 t.oct > raw_a.unf");
  EXPECT_EQ(f.shown[3], "mv raw_a.unf raw_a.hdr");
  // Radiance's rpict takes no -n.
  FakeHost g;
  g.dates = f.dates;
  Variables w = settings(kRif);
  rs.renderer = "rpict";
  rs.renderer_given = true;
  runRad(w, rs, g.host());
  EXPECT_EQ(g.shown[1].substr(0, 16), "rpict -vp 1 1 1 ");
}

TEST(Executive, TouchOnly) {
  FakeHost f;
  f.dates = {{"s.rad", 500}, {"t.oct", 200}, {"t_a.hdr", 300}};
  Variables v = settings(kRif);
  RunSettings rs;
  rs.rif_name = "t.rif";
  rs.touch_only = true;
  runRad(v, rs, f.host());
  EXPECT_EQ(f.shown, (std::vector<std::string>{"touch t.oct", "touch t_a.hdr"}));
}

TEST(Executive, FailuresStopWithRadsMessage) {
  FakeHost f;
  f.dates = {{"s.rad", 100}};
  f.fail_at = 0;
  Variables v = settings(kRif);
  RunSettings rs;
  rs.rif_name = "t.rif";
  try {
    runRad(v, rs, f.host());
    FAIL();
  } catch (const rad::FormatError& e) {
    EXPECT_STREQ(e.what(), "error generating octree (t.oct removed)");
  }
  EXPECT_EQ(f.shown.back(), "(discard t.oct)");
  FakeHost g;
  g.dates = {{"s.rad", 100}};
  g.fail_at = 1;
  Variables w = settings(kRif);
  EXPECT_THROW(runRad(w, rs, g.host()), rad::FormatError);
  EXPECT_EQ(g.shown.size(), 2U);
}

TEST(Executive, BadValuesBeforeAnyStep) {
  // With ZONE given (without it, its default needs the octree, built first).
  for (const char* extra : {"RES= big\nZONE= I 0 1 0 1 0 1\n", "REPORT= often\nZONE= I 0 1 0 1 0 1\n",
                            "UP= W\nZONE= I 0 1 0 1 0 1\n", "ZONE= I 0 1\n", "ZONE= Q 0 1 0 1 0 1\n"}) {
    FakeHost f;
    f.dates = {{"s.rad", 100}};
    Variables v = settings(std::string("scene= s.rad\nview= X\n") + extra);
    RunSettings rs;
    rs.rif_name = "t.rif";
    rs.show_variables = true;
    try {
      runRad(v, rs, f.host());
      ADD_FAILURE() << extra;
    } catch (const rad::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("t.rif:3: bad value for variable"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(f.shown.empty()) << extra;
    EXPECT_TRUE(f.output.empty()) << extra;
  }
}

TEST(Executive, MissingFilesAndViews) {
  FakeHost f;
  Variables v = settings(kRif);
  RunSettings rs;
  rs.rif_name = "t.rif";
  try {
    runRad(v, rs, f.host());
    FAIL();
  } catch (const rad::FormatError& e) {
    EXPECT_STREQ(e.what(), "t.rif:1: cannot find file 's.rad'");
  }
  f.dates = {{"s.rad", 100}};
  Variables w = settings(kRif);
  rs.view = "nosuch";
  EXPECT_THROW(runRad(w, rs, f.host()), rad::FormatError);
  Variables none = settings("QUAL=L\n");
  rs.view.reset();
  try {
    runRad(none, rs, f.host());
    FAIL();
  } catch (const rad::FormatError& e) {
    EXPECT_STREQ(e.what(), "need 'OCTREE' or 'scene' or 'illum'");
  }
}

TEST(Executive, DefaultZoneFromTheScene) {
  FakeHost f;
  f.dates = {{"s.rad", 100}};
  Variables v = settings("scene= s.rad\n");
  RunSettings rs;
  rs.rif_name = "t.rif";
  rs.dry_run = true;
  rs.show_variables = true;
  runRad(v, rs, f.host());
  EXPECT_NE(f.output.find("ZONE= E 0 6 -1 5 -1.5 4.5\n"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("EYESEP=0.180000\n"), std::string::npos);
  EXPECT_NE(f.output.find("view= X\n"), std::string::npos);
  EXPECT_EQ(rootName("a/b.c/d.rif"), "a/b.c/d");
  EXPECT_EQ(rootName("a.b/rif"), "a.b/rif");
  EXPECT_EQ(rootName(".rif"), ".rif");
}

}  // namespace
}  // namespace rif
