#include "rad/text_layout.h"

#include <climits>
#include <cmath>

#include "rad/error.h"

namespace rad {

namespace {

// Radiance keeps the advances in shorts; these wrap as its stores do.
using Advance = int16_t;
Advance toAdvance(long v) { return static_cast<Advance>(v); }

const Glyph* glyphOf(const Font& font, std::string_view text, size_t k) {
  return k < text.size() ? font.glyph(static_cast<unsigned char>(text[k])) : nullptr;
}

// Fixed cells: 255 after each character the font has (uniftext()).
int uniformSpacing(std::vector<Advance>& sp, std::string_view text, const Font& font) {
  sp.assign(text.size() + 1, 0);
  long width = 0;
  for (size_t k = 0; k < text.size(); ++k)
    if (glyphOf(font, text, k) != nullptr) {
      sp[k + 1] = 255;
      width += 255;
    }
  return static_cast<int>(width);  // wraps as Radiance's int would
}

// Glyphs at their own widths, `gap` units apart (squeeztext()). Each entry is
// the advance before its character; the last one the margin after the text.
int squeezedSpacing(std::vector<Advance>& sp, std::string_view text, const Font& font, int gap) {
  sp.assign(text.size() + 1, 0);
  size_t t = 0, s = 0;
  const Glyph* g = nullptr;
  while (t < text.size() && (g = glyphOf(font, text, t++)) == nullptr) sp[s++] = 0;
  const int half = gap / 2;
  sp[s] = toAdvance(half);
  long width = 0;
  while (g != nullptr) {
    if (g->vertexCount() != 0) {
      sp[s] = toAdvance(sp[s] + half - g->left);
      width += sp[s++];
      sp[s] = toAdvance(g->right + half);
    } else {  // a blank
      width += sp[s++];
      sp[s] = toAdvance(font.mean_width);
    }
    g = nullptr;
    while (t < text.size() && (g = glyphOf(font, text, t++)) == nullptr) {
      width += sp[s++];
      sp[s] = 0;
    }
  }
  sp[s] = toAdvance(sp[s] + half);
  width += sp[s];
  return static_cast<int>(width);
}

// Squeezed, then each run of text (up to `indent_blanks` or more blanks in
// a row) stretched to as many mean glyph widths plus gaps as it has
// characters (proptext()).
int proportionalSpacing(std::vector<Advance>& sp, std::string_view text, const Font& font, int gap,
                        int indent_blanks) {
  squeezedSpacing(sp, text, font, gap);
  const auto blank_at = [&](size_t k) {
    const Glyph* g = glyphOf(font, text, k);
    return g != nullptr && g->vertexCount() == 0;
  };
  size_t s = 0;
  long width = sp[s++];
  size_t t = 0;
  while (t < text.size()) {
    long length = 0, actual = 0;
    size_t ns = s, tab = t;
    for (size_t end = t; end < text.size(); end = tab) {
      tab = end + 1;
      actual += sp[ns++];
      if (glyphOf(font, text, end) != nullptr) {
        while (blank_at(tab)) {  // blanks that follow belong to the run
          actual += sp[ns++];
          ++tab;
        }
        length += static_cast<long>(tab - end);
      }
      if (indent_blanks != 0 && tab - end > static_cast<size_t>(indent_blanks)) break;
    }
    length *= static_cast<long>(font.mean_width) + gap;
    width += length;
    length -= actual;
    while (s < ns) {
      const long share = length / static_cast<long>(ns - s);
      sp[s] = toAdvance(sp[s] + share);
      ++s;
      length -= share;
    }
    t = tab;
  }
  return static_cast<int>(width);
}

Vec3 cross(const Vec3& a, const Vec3& b) {  // Radiance's fcross, term for term
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }


}  // namespace

std::vector<std::string> textLinesFromWords(std::span<const std::string> words) {
  std::string line;
  for (size_t k = 0; k < words.size(); ++k) {
    if (k > 0) line += ' ';
    line += words[k];
  }
  return {line.substr(0, line.find('\0'))};
}

std::vector<std::string> textLinesFromFile(std::string_view content) {
  constexpr size_t kLineBuffer = 511;  // fgets() into 512 bytes
  std::vector<std::string> lines;
  size_t pos = 0;
  while (pos < content.size()) {
    size_t n = 0;
    while (n < kLineBuffer && pos + n < content.size()) {
      if (content[pos + n++] == '\n') break;
    }
    std::string_view piece = content.substr(pos, n);
    pos += n;
    piece = piece.substr(0, piece.find('\0'));
    if (!piece.empty() && piece.back() == '\n') piece.remove_suffix(1);
    lines.emplace_back(piece);
  }
  return lines;
}

TextLayout::TextLayout(std::shared_ptr<const Font> font, std::vector<std::string> lines,
                       const TextPlacement& placement)
    : font_(std::move(font)), anchor_(placement.anchor) {
  const Vec3& r = placement.right;
  const Vec3& d = placement.down;
  // The dual basis in the plane of R and D: right_.R = 1, right_.D = 0 and
  // down_.D = 1, down_.R = 0.
  const Vec3 dxr = cross(d, r);
  right_ = cross(dxr, d);
  double s = dot(right_, right_);
  if (s <= kTiny * kTiny * kTiny * kTiny) throw FormatError("illegal motion vector");
  s = dot(d, d) / s;
  right_ *= s;
  down_ = cross(r, dxr);
  s = dot(r, r) / dot(down_, down_);
  down_ *= s;

  const double spacing = placement.spacing.value_or(0.0);
  if (placement.spacing) x_scale_ = font_->mean_width + 255. * std::fabs(spacing);
  const int units = truncateLikeX86(spacing * 255.0);
  lines_.reserve(lines.size());
  for (std::string& text : lines) {
    Line line;
    line.text = std::move(text);
    if (units < 0)  // Radiance negates INT_MIN into itself
      line.width = squeezedSpacing(line.spacing, line.text, *font_, units == INT_MIN ? units : -units);
    else if (units > 0)
      line.width = proportionalSpacing(line.spacing, line.text, *font_, units, 3);
    else
      line.width = uniformSpacing(line.spacing, line.text, *font_);
    lines_.push_back(std::move(line));
  }
}

bool TextLayout::inText(const Vec3& p) const {
  const Vec3 v(p[0] - anchor_[0], p[1] - anchor_[1], p[2] - anchor_[2]);
  double x = dot(v, right_) * x_scale_;
  long h = truncateLikeX86(x);  // long: no overflow as it steps back along the line
  double y = dot(v, down_);
  int row = truncateLikeX86(y);
  if (x < 0.0 || y < 0.0) return false;
  x -= static_cast<double>(h);
  y = ((row + 1) - y) * 255.;  // glyph units up from the line's bottom
  if (row < 0 || static_cast<size_t>(row) >= lines_.size()) return false;
  const Line& line = lines_[static_cast<size_t>(row)];
  if (h >= line.width) return false;
  for (size_t k = 0; k < line.spacing.size() && (h -= line.spacing[k]) >= 0; ++k)
    if (h < 255 && inGlyph(static_cast<double>(h) + x, y, glyphOf(*font_, line.text, k))) return true;
  return false;
}

bool inGlyph(double x, double y, const Glyph* glyph) {
  if (glyph == nullptr) return false;
  int xlb = truncateLikeX86(x);
  int ylb = truncateLikeX86(y);
  if (glyph->left > xlb || glyph->right <= xlb || glyph->bottom > ylb || glyph->top <= ylb) return false;
  // Vertices are compared with the centre of the point's unit cell (doubled
  // so that no comparison is an equality); an edge that passes the cell is
  // decided by the point itself.
  xlb = xlb << 1 | 1;
  ylb = ylb << 1 | 1;
  const int n = glyph->vertexCount();
  const uint8_t* c = glyph->coords.data();
  int crossings = 0;
  for (int k = 0; k < n; ++k) {
    const uint8_t* p0 = c + 2 * ((k + n - 1) % n);
    const uint8_t* p1 = c + 2 * k;
    if (((p0[1] << 1) > ylb) != ((p1[1] << 1) > ylb)) {
      const int tv = static_cast<int>((p0[0] << 1) > xlb) | (static_cast<int>((p1[0] << 1) > xlb) << 1);
      if (tv == 3)
        ++crossings;
      else if (tv != 0)
        crossings += static_cast<int>(p1[1] > p0[1]) ^
                     static_cast<int>((p0[1] - y) * (p1[0] - x) > (p0[0] - x) * (p1[1] - y));
    }
  }
  return (crossings & 1) != 0;
}

}  // namespace rad
