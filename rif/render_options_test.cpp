// The options rad derives from QUALITY, DETAIL, VARIABILITY, PENUMBRAS,
// INDIRECT, EXPOSURE and ZONE; the expected strings are real rad's (rad -n
// -e on the same settings, cube size 4.3 from getbbox).
#include "rif/render_options.h"

#include <gtest/gtest.h>

namespace rif {
namespace {

Variables settings(const std::string& text) {
  Variables v;
  loadRif(v, text, "t.rif");
  checkValues(v);
  return v;
}

TEST(RenderOptions, HighQualityAsRealRad) {
  const Variables v = settings(
      "ZONE= I 0 10 0 8 0 3\nQUAL=H\nDET=M\nVAR=L\nPEN=T\nIND=2\nEXP=+1\nAMB= t.amb\n"
      "render= -dj .5\nrender= -u+\n");
  std::string renderer = "capict";
  const RenderOptions r = renderOptions(v, 4.3, renderer, false);
  EXPECT_EQ(r.render,
            " -dp 2048 -ar 39 -ms 0.087 -ds .1 -dj .9 -dt .04 -dc .9 -dr 3 -ss 16 -st .01 -ab 3 -af t.amb"
            " -aa .125 -ad 512 -as 64 -av 0.09 0.09 0.09 -lr 12 -lw 5e-6 -dj .5 -u+");
  EXPECT_EQ(r.picture, " -ps 1 -pt .04");
  EXPECT_EQ(r.overture, 3);
  EXPECT_EQ(renderer, "capict");
}

TEST(RenderOptions, LowQualityHasNoOverture) {
  const Variables v = settings("ZONE= E 0 10 0 10 0 10\nQUAL=L\nDET=L\nVAR=H\nIND=3\nAMB= a\n");
  std::string renderer = "capict";
  const RenderOptions r = renderOptions(v, 20, renderer, false);
  EXPECT_EQ(r.render,
            " -dp 64 -ar 16 -ds 0 -dt .1 -dc .5 -dr 0 -ss 0 -st .5 -af a -aa .2 -ad 1024 -as 0"
            " -av 10 10 10 -lr 6 -lw .001");
  EXPECT_EQ(r.picture, " -ps 16 -pt .16");
  EXPECT_EQ(r.overture, 0);
}

TEST(RenderOptions, MediumQualityBouncesOnlyWithIndirect) {
  const Variables v = settings("ZONE= I 0 1 0 1 0 1\nQUAL=M\nDET=H\nVAR=M\nPEN=F\nEXP=2\n");
  std::string renderer = "capict";
  const RenderOptions r = renderOptions(v, 1, renderer, false);
  EXPECT_EQ(r.render,
            " -dp 1024 -ar 64 -ms 0.013 -ds .3 -dt .07 -dc .7 -dr 1 -ss 1 -st .1 -aa .15 -ad 800 -as 128"
            " -av 0.09 0.09 0.09 -lr 8 -lw 1e-4");
  EXPECT_EQ(r.picture, " -ps 4 -pt .08");
  EXPECT_EQ(r.overture, 0);  // no AMBFILE
}

TEST(RenderOptions, RpictVariableNamesTheRenderer) {
  Variables v = settings("ZONE= I 0 1 0 1 0 1\nQUAL=L\nDET=M\nrpict= tpict -pj .9\n");
  std::string renderer = "capict";
  const RenderOptions r = renderOptions(v, 1, renderer, false);
  EXPECT_EQ(renderer, "tpict");
  EXPECT_EQ(r.picture, " -ps 8 -pt .16 -pj .9");
  std::string given = "apict";
  renderOptions(v, 1, given, true);
  EXPECT_EQ(given, "apict");
  // Only options: the renderer stays.
  v = settings("ZONE= I 0 1 0 1 0 1\nrpict= -pj .9\n");
  v.set(Var::kQuality, "L");
  renderOptions(v, 1, renderer = "capict", false);
  EXPECT_EQ(renderer, "capict");
}

TEST(RenderOptions, ZeroAaStopsTheOverture) {
  const Variables v = settings("ZONE= I 0 1 0 1 0 1\nQUAL=H\nAMB=a\nrender= -aa 0\n");
  std::string renderer = "capict";
  EXPECT_EQ(renderOptions(v, 1, renderer, false).overture, 0);
}

TEST(RenderOptions, BadZones) {
  for (const char* zone : {"ZONE= I 0 1 0 1\n", "ZONE= I 0 1 0 0 0 1\n", "ZONE= I 0 1 x 1 0 1\n"}) {
    Variables v = settings(std::string(zone) + "QUAL=L\n");
    std::string renderer;
    try {
      renderOptions(v, 1, renderer, false);
      ADD_FAILURE() << zone;
    } catch (const rad::FormatError& e) {
      EXPECT_STREQ(e.what(), "t.rif:1: bad value for variable 'ZONE'");
    }
  }
  // Neither interior nor exterior: only EXPOSURE gives -av then.
  Variables v = settings("ZONE= Q 0 1 0 1 0 1\nQUAL=L\n");
  std::string renderer;
  EXPECT_THROW(renderOptions(v, 1, renderer, false), rad::FormatError);
  v = settings("ZONE= Q 0 1 0 1 0 1\nQUAL=L\nEXP=-1\n");
  EXPECT_DOUBLE_EQ(ambientValue(v), .36);
}

TEST(Pfilt, ExposureAndQuality) {
  std::string pfilt = "pfilt";
  EXPECT_EQ(pfiltOptions(settings("QUAL=H\nEXP=+1\n"), pfilt), " -1 -e +1 -m .25");
  EXPECT_EQ(pfiltOptions(settings("QUAL=M\n"), pfilt), " -r .6");
  EXPECT_EQ(pfiltOptions(settings("QUAL=L\npfilt= -h 2\n"), pfilt), " -h 2");
  EXPECT_EQ(pfiltOptions(settings("QUAL=L\npfilt= mypfilt -h 2\n"), pfilt), " -h 2");
  EXPECT_EQ(pfilt, "mypfilt");
}

TEST(Resolution, MultipliedByQuality) {
  Resolution r = resolution(settings("QUAL=H\nRES= 256\n"));
  EXPECT_EQ(r.options, "-x 768 -y 768");
  EXPECT_EQ(r.multiplier, 3);
  r = resolution(settings("QUAL=M\nRES= 100 50\n"));
  EXPECT_EQ(r.options, "-x 200 -y 100");
  r = resolution(settings("QUAL=L\nRES= 100 50 1.5\n"));
  EXPECT_EQ(r.options, "-x 100 -y 50 -pa 1.500");
  try {
    resolution(settings("QUAL=L\nRES= big\n"));
    FAIL();
  } catch (const rad::FormatError& e) {
    EXPECT_STREQ(e.what(), "t.rif:2: bad value for variable 'RESOLUTION'");
  }
}

TEST(Report, MinutesAndFile) {
  EXPECT_EQ(reportOptions(settings("REPORT= 1.5 err.txt\n")), " -t 90 -e err.txt");
  EXPECT_EQ(reportOptions(settings("REPORT= 2\n")), " -t 120");
  EXPECT_EQ(reportOptions(settings("QUAL=L\n")), "");
  EXPECT_THROW(reportOptions(settings("REPORT= often\n")), rad::FormatError);
}

}  // namespace
}  // namespace rif
