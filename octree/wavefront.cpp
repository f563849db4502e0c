#include "octree/wavefront.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <unordered_map>

#include "octree/vector_ops.h"
#include "rad/error.h"

namespace octree {
namespace {

// Radiance's fskip()-based number check: optional sign, digits with an
// optional point, an optional exponent; the word must end there.
bool isNumber(const std::string& w) {
  std::size_t i = 0;
  if (i < w.size() && (w[i] == '-' || w[i] == '+')) ++i;
  if (i >= w.size() || (!std::isdigit(static_cast<unsigned char>(w[i])) && w[i] != '.')) return false;
  while (i < w.size() && std::isdigit(static_cast<unsigned char>(w[i]))) ++i;
  if (i < w.size() && w[i] == '.') ++i;
  while (i < w.size() && std::isdigit(static_cast<unsigned char>(w[i]))) ++i;
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
    ++i;
    if (i < w.size() && (w[i] == '-' || w[i] == '+')) ++i;
    if (i >= w.size() || !std::isdigit(static_cast<unsigned char>(w[i]))) return false;
    while (i < w.size() && std::isdigit(static_cast<unsigned char>(w[i]))) ++i;
  }
  return i == w.size();
}

bool numbers(const std::vector<std::string>& words, std::size_t n) {
  if (words.size() < n + 1) return false;
  for (std::size_t k = 1; k <= n; ++k)
    if (!isNumber(words[k])) return false;
  return true;  // more words are ignored, as Radiance's badarg() does
}

double real(const std::string& w) { return std::strtod(w.c_str(), nullptr); }

// atoi(): leading blanks, a sign, digits; anything else ends it (0 if none).
long leadingInteger(std::string_view s, std::size_t& pos) {
  while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
  bool negative = false;
  if (pos < s.size() && (s[pos] == '-' || s[pos] == '+')) negative = s[pos++] == '-';
  long v = 0;
  while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) {
    if (v < 1000000000000L) v = v * 10 + (s[pos] - '0');
    ++pos;
  }
  return negative ? -v : v;
}

// One index of a corner: positive from the start (1 = first), negative back
// from the current count (-1 = last), 0 none (not allowed for positions).
bool resolve(long i, std::size_t count, std::int32_t& out, bool required) {
  const auto n = static_cast<long>(count);
  if (i > 0) {
    if (i > n) return false;
    out = static_cast<std::int32_t>(i - 1);
  } else if (i < 0) {
    if (i + n < 0) return false;
    out = static_cast<std::int32_t>(i + n);
  } else {
    if (required) return false;
    out = -1;
  }
  return true;
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  Wavefront run() {
    std::vector<std::string> words;
    while (statement(words)) {
      ++out_.statements;
      handle(words);
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw rad::FormatError(rad::FileLoc{name_, line_}, what); }

  // The next statement's words (blank lines skipped); false at the end. A
  // backslash before a newline joins the lines; backslashes, like white
  // space, separate words (Radiance's fgetline() and getstmt()).
  bool statement(std::vector<std::string>& words) {
    words.clear();
    while (words.empty()) {
      if (pos_ >= text_.size()) return false;
      std::string logical;
      bool ended = false;
      while (pos_ < text_.size()) {
        char c = text_[pos_++];
        if (c == '\r') {
          if (pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
          c = '\n';
        }
        if (c == '\n') {
          ++line_;
          if (logical.empty() || logical.back() != '\\') {
            ended = true;
            break;
          }
        }
        logical.push_back(c);
      }
      if (!ended) ++line_;  // a last line without its newline
      std::string word;
      for (const char c : logical) {
        if (std::isspace(static_cast<unsigned char>(c)) || c == '\\') {
          if (!word.empty()) words.push_back(std::move(word));
          word.clear();
        } else {
          word.push_back(c);
        }
      }
      if (!word.empty()) words.push_back(std::move(word));
    }
    return true;
  }

  void handle(const std::vector<std::string>& w) {
    const std::string& k = w[0];
    if (k == "v") {
      if (!numbers(w, 3)) fail("bad vertex");
      out_.positions.push_back({real(w[1]), real(w[2]), real(w[3])});
    } else if (k == "vn") {
      if (!numbers(w, 3)) fail("bad normal");
      std::array<double, 3> n{real(w[1]), real(w[2]), real(w[3])};
      if (normalize(n) == 0.0) fail("zero normal");
      out_.normals.push_back(n);
    } else if (k == "vt") {
      if (!numbers(w, 2)) {
        ++out_.unrecognized;
        return;
      }
      out_.uvs.push_back({real(w[1]), real(w[2])});
    } else if (k == "f") {
      face(w);
    } else if (k == "usemtl") {
      material_ = w.size() > 1 ? w[1] : "";
    } else if (k == "g") {
      group_ = w.size() > 1 ? w[1] : "";
    } else if (k == "usemap" || k == "o" || k[0] == '#') {
      // understood, nothing to do
    } else {
      ++out_.unrecognized;
    }
  }

  void face(const std::vector<std::string>& w) {
    if (w.size() < 4) fail("too few vertices");
    WavefrontFace f;
    f.first = static_cast<std::uint32_t>(out_.corners.size());
    f.count = static_cast<std::uint32_t>(w.size() - 1);
    f.line = line_;
    f.material = currentMaterial();
    for (std::size_t i = 1; i < w.size(); ++i) {
      WavefrontCorner c;
      std::size_t pos = 0;
      const std::string_view s = w[i];
      const auto next_field = [&] {  // past the next '/', or to the end
        while (pos < s.size())
          if (s[pos++] == '/') return;
      };
      bool ok = resolve(leadingInteger(s, pos), out_.positions.size(), c.v, true);
      next_field();
      ok = ok && resolve(leadingInteger(s, pos), out_.uvs.size(), c.vt, false);
      next_field();
      ok = ok && resolve(leadingInteger(s, pos), out_.normals.size(), c.vn, false);
      if (!ok) fail("bad vertex reference '" + w[i] + "'");
      out_.corners.push_back(c);
    }
    out_.faces.push_back(f);
  }

  std::int32_t currentMaterial() {
    const std::string& name = !material_.empty() ? material_ : group_;
    if (name.empty()) return kNoMaterial;
    if (material_ == "void") return kVoidMaterial;  // Radiance tests the usemtl name only
    auto [it, inserted] = material_index_.try_emplace(name, static_cast<std::int32_t>(out_.materials.size()));
    if (inserted) out_.materials.push_back(name);
    return it->second;
  }

  std::string_view text_;
  std::string name_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::string material_, group_;
  std::unordered_map<std::string, std::int32_t> material_index_;
  Wavefront out_;
};

}  // namespace

Wavefront readWavefront(std::string_view text, const std::string& name) { return Reader(text, name).run(); }

}  // namespace octree
