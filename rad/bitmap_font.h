#pragma once
// A tiny built-in 5x7 bitmap font for labels on pictures the toolchain makes
// itself (capict_sheet's contact sheet): no font file to find at run time,
// and the same pixels everywhere. It has the lowercase letters, the digits
// and the punctuation labels use; upper case is drawn as lower case and any
// other character as a hollow box, so a label never silently loses a letter.
#include <cstdint>
#include <string_view>
#include <vector>

#include "rad/png.h"

namespace rad {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
// A glyph cell is one column wider than the glyph: the gap between letters.
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;

// Whether the font has its own glyph for `c` (after folding upper case).
bool hasBitmapGlyph(char c);
// Whether glyph pixel (x, y) of `c` is ink; x in [0, 5), y in [0, 7), row 0 at the top.
bool bitmapGlyphPixel(char c, int x, int y);

// The width in pixels of `text` drawn at `scale` (each font pixel a
// scale x scale square): its advance, without the gap after the last glyph.
int bitmapTextWidth(std::string_view text, int scale);
inline int bitmapTextHeight(int scale) { return kGlyphHeight * scale; }

// Draws `text` with its top left corner at (x, y), clipped to the canvas.
void drawBitmapText(Rgb8Image& canvas, int x, int y, std::string_view text, int scale,
                    const uint8_t (&colour)[3]);

}  // namespace rad
