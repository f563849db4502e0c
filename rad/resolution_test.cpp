#include "rad/resolution.h"

#include <gtest/gtest.h>

#include "rad/error.h"

namespace rad {
namespace {

TEST(Resolution, FormatsWithEightColumnNumbers) {
  EXPECT_EQ(formatResolution({kStandardOrientation, 48, 48}), "-Y       48 +X       48\n");
  EXPECT_EQ(formatResolution({0, 120, 80}), "+X      120 +Y       80\n");
}

TEST(Resolution, ParsesAllEightOrientations) {
  struct Case {
    const char* text;
    int orientation;
  } cases[] = {
      {"-Y 80 +X 120", kYMajor | kYDecr},         {"-Y 80 -X 120", kYMajor | kYDecr | kXDecr},
      {"+Y 80 -X 120", kYMajor | kXDecr},         {"+Y 80 +X 120", kYMajor},
      {"+X 120 +Y 80", 0},                        {"-X 120 +Y 80", kXDecr},
      {"-X 120 -Y 80", kXDecr | kYDecr},          {"+X 120 -Y 80", kYDecr},
  };
  for (const auto& c : cases) {
    const Resolution r = parseResolution(c.text, "t");
    EXPECT_EQ(r.orientation, c.orientation) << c.text;
    EXPECT_EQ(r.xres, 120) << c.text;
    EXPECT_EQ(r.yres, 80) << c.text;
    EXPECT_EQ(parseResolution(formatResolution(r), "t"), r) << c.text;
  }
}

TEST(Resolution, CanonicalIndexFollowsPix2loc) {
  // Standard order: first scanline is the top row.
  const Resolution std_res{kStandardOrientation, 3, 2};
  EXPECT_EQ(std_res.canonicalIndex(0, 0), 0);
  EXPECT_EQ(std_res.canonicalIndex(1, 2), 5);
  // +X 3 +Y 2: scanlines are columns from the left, each bottom to top.
  const Resolution cols{0, 3, 2};
  EXPECT_EQ(cols.canonicalIndex(0, 0), 3);  // x=0, bottom row
  EXPECT_EQ(cols.canonicalIndex(2, 1), 2);  // x=2, top row
}

TEST(Resolution, RejectsBadLines) {
  for (const char* bad : {"", "-Y 10", "Y 10 X 10", "-Y 0 +X 10", "-Y -5 +X 10", "-Y ab +X 10",
                          "-Y 10 +X 99999999999", "junk -Y 10 +X 10"})
    EXPECT_THROW(parseResolution(bad, "t"), FormatError) << bad;
}

}  // namespace
}  // namespace rad
