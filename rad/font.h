#pragma once
// Radiance's polygonal font files (.fnt), used by brighttext, colortext and
// mixtext (Radiance's font.c).
//
// The file is a list of glyphs, each: its character code (1 to 255), its
// number of vertices n (0 to 32000; 0 is a glyph that only takes space, as
// the blank usually is), then n vertices "x y" in units of 0 to 255 over the
// character cell (y up). One polygon per glyph: holes and separate parts are
// joined into it by seams and told apart by the even-odd rule. '#' starts a
// comment to the end of a line.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rad {

inline constexpr int kMaxGlyphVertices = 32000;

struct Glyph {
  std::vector<uint8_t> coords;  // x0 y0 x1 y1 ... (2 per vertex)
  // The extent of the vertices and of the cell's centre (128, 128), as
  // Radiance computes it (all 128 for a glyph without vertices). It bounds
  // the inside test and gives squeezed spacing its widths.
  int left = 128, right = 128, top = 128, bottom = 128;

  int vertexCount() const { return static_cast<int>(coords.size() / 2); }
};

struct Font {
  std::array<std::optional<Glyph>, 256> glyphs;  // by character code; 0 is never set
  // The mean width and height of the glyphs that have both (integer division,
  // as Radiance's): proportional and squeezed spacing use the width for blanks.
  int mean_width = 0, mean_height = 0;

  const Glyph* glyph(unsigned char code) const { return glyphs[code] ? &*glyphs[code] : nullptr; }
};

// Parses a font file's text; FormatError "file:line: what is wrong" for a
// code outside 1..255, a repeated code, a bad vertex count or vertex.
Font readFont(std::string_view text, const std::string& file_name);

// Reads and parses a file; IoError when it cannot be read.
Font readFontPath(const std::string& path);

}  // namespace rad
