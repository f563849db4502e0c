#include "rad/font.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "rad/error.h"
#include "rad/reference_test_support.h"

namespace rad {
namespace {

using rad::testing::readReferenceText;

std::string errorOf(const std::string& text) {
  return rad::testing::formatErrorOf([](std::string_view t, const std::string& n) { return readFont(t, n); }, text, "f.fnt");
}

TEST(Font, ReadsOurTestFont) {
  const Font f = readFont(readReferenceText("tiny.fnt"), "tiny.fnt");
  int glyphs = 0;
  for (int c = 0; c < 256; ++c) glyphs += f.glyph(static_cast<unsigned char>(c)) != nullptr;
  EXPECT_EQ(glyphs, 7);
  const Glyph* a = f.glyph('A');
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->vertexCount(), 8);
  EXPECT_EQ(a->left, 20);
  EXPECT_EQ(a->right, 235);
  EXPECT_EQ(a->bottom, 20);
  EXPECT_EQ(a->top, 235);
  EXPECT_EQ(a->coords[4], 128);  // third vertex x
  const Glyph* blank = f.glyph(' ');
  ASSERT_NE(blank, nullptr);
  EXPECT_EQ(blank->vertexCount(), 0);
  EXPECT_EQ(blank->left, 128);
  EXPECT_EQ(f.glyph('x'), nullptr);
  // An extent always reaches the cell's centre, 128: '.' (y 20..55) is
  // 108 high.
  EXPECT_EQ(f.glyph('.')->top, 128);
  EXPECT_EQ(f.glyph('.')->bottom, 20);
  // Means over the six glyphs with an area: widths 175 35 215 35 180 195,
  // heights 35 108 215 235 220 195, divided as integers.
  EXPECT_EQ(f.mean_width, 139);
  EXPECT_EQ(f.mean_height, 168);
}

TEST(Font, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(errorOf("65 0\n0 0\n"), "f.fnt:2: illegal character 0 (codes run from 1 to 255)");
  EXPECT_EQ(errorOf("256 0\n"), "f.fnt:1: illegal character 256 (codes run from 1 to 255)");
  EXPECT_EQ(errorOf("65 0\n\n65 1 0 0\n"), "f.fnt:3: duplicate character 65");
  EXPECT_EQ(errorOf("65 -1\n"), "f.fnt:1: bad number of vertices -1 for character 65 (0 to 32000)");
  EXPECT_EQ(errorOf("65 32001\n"), "f.fnt:1: bad number of vertices 32001 for character 65 (0 to 32000)");
  EXPECT_EQ(errorOf("65 2\n 1 2\n 3 256\n"), "f.fnt:3: bad vertex coordinate 256 for character 65 (0 to 255)");
  EXPECT_EQ(errorOf("65 2\n 1 2\n 3\n"), "f.fnt:4: unexpected end of file: expected y of vertex 2 of character 65");
  EXPECT_EQ(errorOf("A 0\n"), "f.fnt:1: expected a character code (an integer), found 'A'");
  EXPECT_EQ(errorOf("65 1 1.5 2\n"), "f.fnt:1: expected x of vertex 1 of character 65 (an integer), found '1.5'");
}

TEST(Font, CommentsAndAnEmptyFont) {
  const Font f = readFont("# nothing but a comment\n  # and another\n", "f.fnt");
  for (int c = 0; c < 256; ++c) EXPECT_EQ(f.glyph(static_cast<unsigned char>(c)), nullptr);
  EXPECT_EQ(f.mean_width, 0);
  const Font g = readFont("# a\n66 3 0 0 10 0#x\n 5 8 # c\n", "f.fnt");
  ASSERT_NE(g.glyph('B'), nullptr);
  EXPECT_EQ(g.glyph('B')->vertexCount(), 3);
  EXPECT_EQ(g.glyph('B')->right, 128);  // 0..10, widened to the centre
  EXPECT_EQ(g.mean_width, 128);
  EXPECT_EQ(g.mean_height, 128);
}

// Radiance's own helvet.fnt, where an installation has it (never committed).
TEST(Font, ReadsRadiancesHelvetica) {
  const std::filesystem::path path = "/work/radiance/lib/helvet.fnt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent (Radiance not installed here)";
  const Font f = readFontPath(path.string());
  int glyphs = 0;
  for (int c = 0; c < 256; ++c) glyphs += f.glyph(static_cast<unsigned char>(c)) != nullptr;
  EXPECT_GE(glyphs, 95);
  ASSERT_NE(f.glyph(' '), nullptr);
  EXPECT_EQ(f.glyph(' ')->vertexCount(), 0);
  ASSERT_NE(f.glyph('A'), nullptr);
  EXPECT_GT(f.glyph('A')->vertexCount(), 3);
  EXPECT_GT(f.mean_width, 50);
  EXPECT_LT(f.mean_width, 255);
}

}  // namespace
}  // namespace rad
