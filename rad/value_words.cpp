#include "rad/value_words.h"

#include <charconv>
#include <cstdlib>

namespace rad {

namespace {

// The C locale's isspace(), independent of any locale.
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Radiance's iskip(): an optional sign and at least one digit; returns the
// position after the digits, or npos.
size_t skipInteger(std::string_view s, size_t i) {
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  if (i >= s.size() || !isDigit(s[i])) return std::string_view::npos;
  while (i < s.size() && isDigit(s[i])) ++i;
  return i;
}

// Radiance's fskip(): sign, digits, optional '.' and digits (some digit or
// the point must have moved us: a lone "." is no number), optional exponent
// whose digits must follow at once.
size_t skipReal(std::string_view s) {
  size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  size_t start = i;
  size_t cp = i;
  while (cp < s.size() && isDigit(s[cp])) ++cp;
  if (cp < s.size() && s[cp] == '.') {
    ++cp;
    ++start;
    while (cp < s.size() && isDigit(s[cp])) ++cp;
  }
  if (cp == start) return std::string_view::npos;
  if (cp < s.size() && (s[cp] == 'e' || s[cp] == 'E')) return skipInteger(s, cp + 1);
  return cp;
}

std::string quoted(std::string_view word) { return "'" + std::string(word) + "'"; }

}  // namespace

bool isIntegerWord(std::string_view word) { return skipInteger(word, 0) == word.size(); }

bool isRealWord(std::string_view word) { return skipReal(word) == word.size(); }

double realOfWord(std::string_view word) {
  if (!word.empty() && word[0] == '+') word.remove_prefix(1);  // from_chars takes no '+'
  double v = 0;
  const auto r = std::from_chars(word.data(), word.data() + word.size(), v);
  if (r.ec == std::errc::result_out_of_range) {
    // atof gives +-HUGE_VAL or 0 here; keep that behaviour.
    return std::strtod(std::string(word).c_str(), nullptr);
  }
  return v;
}

std::optional<std::string_view> ValueWords::next() {
  for (;;) {
    while (pos_ < text_.size() && isSpace(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ < text_.size() && text_[pos_] == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      continue;
    }
    break;
  }
  word_line_ = line_;
  if (pos_ >= text_.size()) return std::nullopt;
  const size_t start = pos_;
  while (pos_ < text_.size() && !isSpace(text_[pos_]) && text_[pos_] != '#') ++pos_;
  std::string_view word = text_.substr(start, pos_ - start);
  if (word.size() > kMaxValueWordLength)
    fail("word longer than " + std::to_string(kMaxValueWordLength) + " characters");
  if (const size_t nul = word.find('\0'); nul != std::string_view::npos) word = word.substr(0, nul);
  return word;
}

void ValueWords::fail(const std::string& reason) const { throw FormatError(location(), reason); }

std::optional<int> ValueWords::nextIntOrEnd(const std::string& what) {
  const auto word = next();
  if (!word) return std::nullopt;
  if (!isIntegerWord(*word)) fail("expected " + what + " (an integer), found " + quoted(*word));
  std::string_view digits = *word;
  if (digits[0] == '+') digits.remove_prefix(1);
  int v = 0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (r.ec != std::errc()) fail(what + " " + quoted(*word) + " is out of range");
  return v;
}

int ValueWords::nextInt(const std::string& what) {
  const auto v = nextIntOrEnd(what);
  if (!v) fail("unexpected end of file: expected " + what);
  return *v;
}

double ValueWords::nextReal(const std::string& what) {
  const auto word = next();
  if (!word) fail("unexpected end of file: expected " + what);
  if (!isRealWord(*word)) fail("expected " + what + " (a number), found " + quoted(*word));
  return realOfWord(*word);
}

}  // namespace rad
