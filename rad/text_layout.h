#pragma once
// Where the glyphs of a text primitive (brighttext, colortext, mixtext) lie,
// as Radiance's text.c lays them out: whether a point is in the foreground.
//
// The primitive's real arguments start with the anchor A (the upper left
// corner of the text), the right vector R (one character cell to the right)
// and the down vector D (one line down); the optional spacing argument (after
// the colours, or right after D for mixtext) picks the layout:
//   absent or 0: fixed cells, each character with a glyph 1 cell wide (a
//                character the font lacks takes no room); an explicit 0 still
//                changes the cell's scale (see below);
//   > 0:         proportional spacing, that fraction of a cell between glyphs,
//                blanks as wide as the font's mean glyph, runs of text after 3
//                or more blanks aligned to the fixed grid;
//   < 0:         squeezed spacing: glyphs as narrow as they are, |spacing| of
//                a cell between them.
// With a spacing argument, R is the width of the font's mean glyph plus
// |spacing| cells rather than one cell. Lines are the text's lines, the first
// at the top.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rad/font.h"
#include "rad/maths.h"

namespace rad {

struct TextPlacement {
  Vec3 anchor = Vec3::Zero();
  Vec3 right = Vec3::UnitX();
  Vec3 down = -Vec3::UnitY();
  std::optional<double> spacing;  // the spacing argument when given
};

// The text of a primitive whose string arguments carry it inline: the words
// joined by single blanks, one line.
std::vector<std::string> textLinesFromWords(std::span<const std::string> words);
// The lines of a text file as Radiance reads them: each without its newline,
// a line longer than 511 bytes cut into pieces of 511 (Radiance's line
// buffer), a NUL byte ending a line's text.
std::vector<std::string> textLinesFromFile(std::string_view content);

class TextLayout {
 public:
  // Throws FormatError ("illegal motion vector") when R and D are parallel
  // or null, as Radiance refuses them.
  TextLayout(std::shared_ptr<const Font> font, std::vector<std::string> lines, const TextPlacement& placement);

  // Radiance's intext(): is `p` (in the primitive's coordinates, i.e. after
  // its transform) within a glyph?
  bool inText(const Vec3& p) const;

  // Per line, the advance before each character in glyph units (255 a cell),
  // one more entry than characters; and the line's total width.
  struct Line {
    std::string text;
    std::vector<int16_t> spacing;
    int width = 0;
  };
  const std::vector<Line>& lines() const { return lines_; }

 private:
  std::shared_ptr<const Font> font_;
  std::vector<Line> lines_;
  Vec3 anchor_, right_, down_;  // right_ and down_: the dual basis of R and D
  double x_scale_ = 255.;
};

// Radiance's inglyph(): is (x, y), in glyph units [0, 255), inside `glyph`?
// The even-odd rule over its one polygon (so seams join holes and parts);
// vertices are compared with the centre of the point's unit cell, so that no
// comparison is an equality, and an edge passing that cell is decided by the
// point itself. False outside the glyph's extent and for nullptr.
bool inGlyph(double x, double y, const Glyph* glyph);

}  // namespace rad
