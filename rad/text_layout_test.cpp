#include "rad/text_layout.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "rad/error.h"
#include "rad/reference_test_support.h"

namespace rad {
namespace {

using rad::testing::readReferenceRows;
using rad::testing::readReferenceText;

std::shared_ptr<const Font> tinyFont() {
  return std::make_shared<const Font>(readFont(readReferenceText("tiny.fnt"), "tiny.fnt"));
}

TextPlacement placement(Vec3 anchor, Vec3 right, Vec3 down, std::optional<double> spacing = {}) {
  TextPlacement p;
  p.anchor = anchor, p.right = right, p.down = down, p.spacing = spacing;
  return p;
}

TEST(TextLines, InlineWordsMakeOneLine) {
  const std::vector<std::string> words = {"AIL", "-O.", "LxIA"};
  EXPECT_EQ(textLinesFromWords(words), (std::vector<std::string>{"AIL -O. LxIA"}));
}

TEST(TextLines, FileLinesAsRadianceReadsThem) {
  EXPECT_EQ(textLinesFromFile("ab\n\ncd\r\nlast"), (std::vector<std::string>{"ab", "", "cd\r", "last"}));
  EXPECT_EQ(textLinesFromFile("ab\n"), (std::vector<std::string>{"ab"}));
  EXPECT_TRUE(textLinesFromFile("").empty());
  // A NUL ends the line's text; the rest up to the newline is dropped.
  EXPECT_EQ(textLinesFromFile(std::string("ab\0cd\nef", 8)), (std::vector<std::string>{"ab", "ef"}));
  // Radiance's 512-byte buffer: 511 bytes a piece.
  const std::string long_line(600, 'A');
  const auto lines = textLinesFromFile(long_line + "\nB");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].size(), 511u);
  EXPECT_EQ(lines[1].size(), 89u);
  EXPECT_EQ(lines[2], "B");
  // Exactly 511 and a newline: the newline comes as an empty line of its own.
  EXPECT_EQ(textLinesFromFile(std::string(511, 'A') + "\n").size(), 2u);
}

TEST(TextLayout, ParallelVectorsAreRefused) {
  EXPECT_THROW(TextLayout(tinyFont(), {"A"}, placement(Vec3::Zero(), Vec3(1, 0, 0), Vec3(2, 0, 0))),
               FormatError);
  EXPECT_THROW(TextLayout(tinyFont(), {"A"}, placement(Vec3::Zero(), Vec3::Zero(), Vec3(0, -1, 0))),
               FormatError);
}

TEST(TextLayout, SpacingTables) {
  const auto font = tinyFont();
  // Fixed cells: a cell after each character the font has; 'x' it lacks.
  TextLayout fixed(font, {"AxI"}, placement(Vec3::Zero(), Vec3::UnitX(), -Vec3::UnitY()));
  EXPECT_EQ(fixed.lines()[0].spacing, (std::vector<int16_t>{0, 255, 0, 255}));
  EXPECT_EQ(fixed.lines()[0].width, 510);
  // Squeezed by 0.15 of a cell: 38 units between glyphs, half of it at each
  // end: A spans 20..235, I 110..145.
  TextLayout squeezed(font, {"AI"}, placement(Vec3::Zero(), Vec3::UnitX(), -Vec3::UnitY(), -0.15));
  EXPECT_EQ(squeezed.lines()[0].spacing, (std::vector<int16_t>{19 + 19 - 20, 235 + 19 + 19 - 110, 145 + 19 + 19}));
  EXPECT_EQ(squeezed.lines()[0].width, 18 + 163 + 183);
}

TEST(TextLayout, GlyphsWithHoles) {
  const auto font = tinyFont();
  const Glyph* a = font->glyph('A');
  EXPECT_TRUE(inGlyph(40.5, 30.5, a));    // body, near the base
  EXPECT_FALSE(inGlyph(128.2, 90.3, a));  // in the hole
  EXPECT_TRUE(inGlyph(128.2, 180.7, a));  // above the hole
  EXPECT_FALSE(inGlyph(5.5, 5.5, a));     // outside the extent
  const Glyph* o = font->glyph('O');
  EXPECT_TRUE(inGlyph(50.5, 128.5, o));
  EXPECT_FALSE(inGlyph(128.5, 128.5, o));
  const Glyph* l = font->glyph('L');
  EXPECT_TRUE(inGlyph(60.5, 200.5, l));
  EXPECT_FALSE(inGlyph(150.5, 150.5, l));  // the concave corner's outside
  EXPECT_FALSE(inGlyph(100.5, 100.5, font->glyph(' ')));
  EXPECT_FALSE(inGlyph(100.5, 100.5, nullptr));
}

TEST(TextLayout, PointsBeforeAndAboveTheTextAreBackground) {
  TextLayout t(tinyFont(), {"I"}, placement(Vec3(0, 1, 0), Vec3::UnitX(), -Vec3::UnitY()));
  EXPECT_TRUE(t.inText(Vec3(0.5, 0.5, 0)));
  EXPECT_FALSE(t.inText(Vec3(-0.5, 0.5, 0)));
  EXPECT_FALSE(t.inText(Vec3(0.5, 1.5, 0)));
  EXPECT_FALSE(t.inText(Vec3(0.5, -0.5, 0)));  // below the only line
  EXPECT_FALSE(t.inText(Vec3(1.5, 0.5, 0)));   // past its end
  EXPECT_FALSE(t.inText(Vec3(1e12, 0.5, 0)));
}

// brighttext through real rtrace (testdata/radiance): every point of the
// grid must be foreground exactly where it was for Radiance.
void expectRadianceText(const std::string& reference, const std::vector<std::string>& lines,
                        const TextPlacement& where) {
  const TextLayout layout(tinyFont(), lines, where);
  const auto rows = readReferenceRows(reference);
  ASSERT_GT(rows.size(), 10000u);
  int foreground = 0, mismatches = 0;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 3u);
    const bool radiance = row[2] == 1.0;
    foreground += radiance;
    if (layout.inText(Vec3(row[0], row[1], 0)) != radiance) {
      ++mismatches;
      ADD_FAILURE() << reference << ": (" << row[0] << ", " << row[1] << ") is " << (radiance ? "" : "not ")
                    << "in Radiance's text";
      if (mismatches > 10) return;
    }
  }
  EXPECT_GT(foreground, 500);
}

std::vector<std::string> fileLines() { return textLinesFromFile(readReferenceText("lines.txt")); }

TEST(TextLayout, EqualsRadianceInlineText) {
  const std::vector<std::string> words = {"AIL", "-O.", "LxIA"};
  expectRadianceText("text_inline.out", textLinesFromWords(words),
                     placement(Vec3(0, 3, 0), Vec3(1, 0, 0), Vec3(0, -1, 0)));
}
TEST(TextLayout, EqualsRadianceFixedCells) {
  expectRadianceText("text_fixed.out", fileLines(), placement(Vec3(0, 3, 0), Vec3(0.6, 0, 0), Vec3(0, -1, 0)));
}
TEST(TextLayout, EqualsRadianceExplicitZeroSpacing) {
  expectRadianceText("text_zero.out", fileLines(), placement(Vec3(0, 3, 0), Vec3(0.6, 0, 0), Vec3(0, -1, 0), 0.0));
}
TEST(TextLayout, EqualsRadianceProportional) {
  expectRadianceText("text_proportional.out", fileLines(),
                     placement(Vec3(0, 3, 0), Vec3(0.6, 0, 0), Vec3(0, -1, 0), 0.2));
}
TEST(TextLayout, EqualsRadianceSqueezedAndSkewed) {
  expectRadianceText("text_squeezed.out", fileLines(),
                     placement(Vec3(0.2, 3.1, 0), Vec3(0.45, 0.12, 0), Vec3(0.15, -0.9, 0), -0.15));
}

}  // namespace
}  // namespace rad
