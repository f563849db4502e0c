#include "rad/font.h"

#include "rad/byte_io.h"
#include "rad/value_words.h"

namespace rad {

Font readFont(std::string_view text, const std::string& file_name) {
  ValueWords words(text, file_name);
  Font font;
  unsigned width_sum = 0, height_sum = 0, sized = 0;
  while (const auto code = words.nextIntOrEnd("a character code")) {
    const std::string which = "character " + std::to_string(*code);
    if (*code < 1 || *code > 255) words.fail("illegal " + which + " (codes run from 1 to 255)");
    if (font.glyphs[*code]) words.fail("duplicate " + which);
    const int n = words.nextInt("the number of vertices of " + which);
    if (n < 0 || n > kMaxGlyphVertices)
      words.fail("bad number of vertices " + std::to_string(n) + " for " + which + " (0 to " +
                 std::to_string(kMaxGlyphVertices) + ")");
    Glyph g;
    g.coords.resize(2 * static_cast<size_t>(n));
    for (size_t k = 0; k < g.coords.size(); ++k) {
      const bool is_x = k % 2 == 0;
      const int v = words.nextInt(std::string(is_x ? "x" : "y") + " of vertex " + std::to_string(k / 2 + 1) +
                                  " of " + which);
      if (v < 0 || v > 255)
        words.fail("bad vertex coordinate " + std::to_string(v) + " for " + which + " (0 to 255)");
      g.coords[k] = static_cast<uint8_t>(v);
      if (is_x) {
        if (v < g.left) g.left = v;
        if (v > g.right) g.right = v;
      } else {
        if (v < g.bottom) g.bottom = v;
        if (v > g.top) g.top = v;
      }
    }
    if (g.right != g.left && g.top != g.bottom) {
      ++sized;
      width_sum += static_cast<unsigned>(g.right - g.left);
      height_sum += static_cast<unsigned>(g.top - g.bottom);
    }
    font.glyphs[*code] = std::move(g);
  }
  if (sized > 0) {
    font.mean_width = static_cast<int>(width_sum / sized);
    font.mean_height = static_cast<int>(height_sum / sized);
  }
  return font;
}

Font readFontPath(const std::string& path) {
  ByteInput in = ByteInput::open(path);
  const std::vector<uint8_t> bytes = in.readRest();
  return readFont(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

}  // namespace rad
