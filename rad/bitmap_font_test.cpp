#include "rad/bitmap_font.h"

#include <gtest/gtest.h>

#include <string>

namespace rad {
namespace {

int inkCount(const Rgb8Image& image) {
  int n = 0;
  for (size_t i = 0; i < image.rgb.size(); i += 3) n += image.rgb[i] == 255;
  return n;
}

TEST(BitmapFont, HasWhatLabelsUse) {
  for (char c : std::string("abcdefghijklmnopqrstuvwxyz0123456789 ._-+=%:,()/")) EXPECT_TRUE(hasBitmapGlyph(c)) << c;
  EXPECT_TRUE(hasBitmapGlyph('Q'));  // folded to lower case
  EXPECT_FALSE(hasBitmapGlyph('#'));
  // Every glyph but the blank has ink, and no two letters look the same.
  for (char a = 'a'; a <= 'z'; ++a)
    for (char b = static_cast<char>(a + 1); b <= 'z'; ++b) {
      bool differ = false;
      for (int y = 0; y < kGlyphHeight; ++y)
        for (int x = 0; x < kGlyphWidth; ++x) differ |= bitmapGlyphPixel(a, x, y) != bitmapGlyphPixel(b, x, y);
      EXPECT_TRUE(differ) << a << " " << b;
    }
}

TEST(BitmapFont, DrawsAtScaleAndClips) {
  EXPECT_EQ(bitmapTextWidth("", 2), 0);
  EXPECT_EQ(bitmapTextWidth("ab", 1), 11);
  EXPECT_EQ(bitmapTextWidth("ab", 3), 33);
  const uint8_t white[3] = {255, 255, 255};
  Rgb8Image image{20, 20, std::vector<uint8_t>(20 * 20 * 3, 0)};
  drawBitmapText(image, 2, 3, "_", 2, white);
  // '_' is the glyph's bottom row: 5 pixels, each 2x2, at rows 3 + 12, 13.
  EXPECT_EQ(inkCount(image), 5 * 4);
  for (int x = 2; x < 12; ++x) {
    EXPECT_EQ(image.rgb[(15 * 20 + x) * 3], 255) << x;
    EXPECT_EQ(image.rgb[(16 * 20 + x) * 3], 255) << x;
    EXPECT_EQ(image.rgb[(14 * 20 + x) * 3], 0) << x;
  }
  // A character the font lacks is a hollow box, not nothing.
  Rgb8Image box{8, 8, std::vector<uint8_t>(8 * 8 * 3, 0)};
  drawBitmapText(box, 0, 0, "#", 1, white);
  EXPECT_EQ(inkCount(box), 2 * 5 + 2 * 5);
  // Off the canvas: clipped, no crash.
  drawBitmapText(box, -3, 6, "mw", 2, white);
  drawBitmapText(box, 100, 100, "x", 1, white);
}

}  // namespace
}  // namespace rad
