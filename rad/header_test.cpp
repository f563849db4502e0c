#include "rad/header.h"

#include <gtest/gtest.h>

#include "rad/error.h"

namespace rad {
namespace {

Header parse(const std::string& text) {
  ByteInput in(std::vector<uint8_t>(text.begin(), text.end()), "h.hdr");
  return readHeader(in);
}

TEST(Header, KeepsLinesInOrderAndParsesVariables) {
  const Header h = parse(
      "#?RADIANCE\nrpict -vf v.vf -x 10\nEXPOSURE=2\nCOLORCORR= 1 0.5 2\nEXPOSURE=1.5e+00\n"
      "PIXASPECT=0.5\nPIXASPECT=3\nFORMAT=32-bit_rle_xyze  \n"
      "PRIMARIES= 0.7000 0.3000 0.2000 0.7000 0.1000 0.0500 0.3333 0.3333\n\n");
  ASSERT_EQ(h.lines.size(), 9u);
  EXPECT_EQ(h.lines[0], "#?RADIANCE");
  EXPECT_EQ(h.lines[1], "rpict -vf v.vf -x 10");
  EXPECT_EQ(h.format(), "32-bit_rle_xyze");
  EXPECT_TRUE(h.isXyze());
  EXPECT_DOUBLE_EQ(h.exposure(), 3.0);
  EXPECT_DOUBLE_EQ(h.pixelAspect(), 1.5);
  EXPECT_FLOAT_EQ(h.colorCorrection()[1], 0.5f);
  ASSERT_TRUE(h.primaries());
  EXPECT_FLOAT_EQ((*h.primaries())[0], 0.7f);
}

TEST(Header, DefaultsWhenAbsent) {
  const Header h = parse("#?RADIANCE\n\n");
  EXPECT_EQ(h.format(), "");
  EXPECT_DOUBLE_EQ(h.exposure(), 1.0);
  EXPECT_DOUBLE_EQ(h.pixelAspect(), 1.0);
  EXPECT_FALSE(h.primaries());
}

TEST(Header, ViewStringsIncludeRenderingCommandLines) {
  const Header h = parse(
      "#?RADIANCE\n/usr/bin/rpict -vp 1 2 3 -x 5\noconv a.rad\nVIEW= -vtv -vh 40\n"
      "mytool -vh 10\n\n");
  const auto v = h.viewStrings();
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], " -vp 1 2 3 -x 5");
  EXPECT_EQ(v[1], " -vtv -vh 40");
  EXPECT_EQ(h.viewStrings("mytool").size(), 3u);
}

TEST(Header, RejectsBadMagicAndTruncation) {
  EXPECT_THROW(parse("hello\n\n"), FormatError);
  EXPECT_THROW(parse(""), FormatError);
  EXPECT_THROW(parse("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n"), FormatError);
  EXPECT_THROW(parse(std::string("\x01\x02\x03", 3)), FormatError);
  try {
    parse("P6\n10 10\n");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("h.hdr: bad magic"), std::string::npos) << e.what();
  }
}

TEST(Header, CommandLineIsFormattedLikePrintargs) {
  EXPECT_EQ(formatCommandLine({"/usr/local/bin/pfilt", "-x", "/3", "-e", "+2"}), "pfilt -x /3 -e +2");
  EXPECT_EQ(formatCommandLine({"p", "a b", ""}), "p \"a b\" \"\"");
  EXPECT_EQ(formatCommandLine({"p", "say \"hi\""}), "p 'say \"hi\"'");
}

TEST(Header, VariableLinesUseRadianceFormats) {
  EXPECT_EQ(exposureLine(1.1435), "EXPOSURE=1.1435e+00");
  EXPECT_EQ(pixelAspectLine(0.630415), "PIXASPECT=0.630415");
  EXPECT_EQ(colorCorrLine({1.f, 0.5f, 2.f}), "COLORCORR= 1.000000 0.500000 2.000000");
  EXPECT_EQ(formatHeader(Header{{"#?RADIANCE", "x"}}), "#?RADIANCE\nx\n\n");
}

}  // namespace
}  // namespace rad
