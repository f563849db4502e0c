#include "rcalc/format.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "rad/error.h"

namespace rcalc {

namespace {

bool isSpace(int c) { return c != -1 && std::isspace(static_cast<unsigned char>(c)) != 0; }

// A character that may belong to a number.
bool isNumberChar(int c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '+' || c == 'e' || c == 'E';
}

// The longest name or number rcalc collects in a field.
constexpr size_t kMaxWord = 127;

}  // namespace

std::vector<Field> parseFormat(std::string_view spec, bool ignore_eol) {
  std::vector<Field> fields;
  size_t at = 0;
  while (at < spec.size()) {
    Field f;
    const size_t start = at;
    if (spec[at] == '$' && at + 1 < spec.size() && (spec[at + 1] == '{' || spec[at + 1] == '(')) {
      f.kind = spec[at + 1] == '{' ? Field::Kind::number : Field::Kind::string;
      const char close = spec[at + 1] == '{' ? '}' : ')';
      at += 2;
      while (at < spec.size() && spec[at] != close) {
        if (!isSpace(static_cast<unsigned char>(spec[at]))) f.text += spec[at];
        ++at;
      }
      if (at < spec.size()) ++at;  // the closing brace
      f.width = static_cast<int>(at - start);
    } else {
      // A literal up to the next field; "$$" is one '$' (and one column).
      while (at < spec.size()) {
        if (spec[at] == '$') {
          if (at + 1 < spec.size() && (spec[at + 1] == '{' || spec[at + 1] == '(')) break;
          if (at + 1 >= spec.size() || spec[at + 1] != '$') throw rad::FormatError("format error");
          ++at;
        }
        f.text += spec[at];
        ++at;
      }
      f.width = static_cast<int>(f.text.size());
    }
    fields.push_back(std::move(f));
  }
  if (!ignore_eol && (spec.empty() || spec.back() != '\n')) fields.push_back({Field::Kind::literal, "\n", 1});
  return fields;
}

FormattedInput::FormattedInput(std::FILE* in, std::vector<Field> fields, const MatchOptions& options,
                               const std::map<std::string, std::string>& presets, std::FILE* echo)
    : in_(in), fields_(std::move(fields)), options_(options), presets_(presets), echo_(echo) {
  // Radiance's nbsynch(): leading blanks of a first literal are dropped
  // (blanks are skipped before each record anyway).
  if (options_.blanks_equal && !fields_.empty() && fields_[0].kind == Field::Kind::literal) {
    std::string& text = fields_[0].text;
    size_t n = 0;
    while (n < text.size() && isBlank(static_cast<unsigned char>(text[n]))) ++n;
    text.erase(0, n);
    if (text.empty()) fields_.erase(fields_.begin());
  }
  // The first character (Radiance's initinp()).
  pos_ = 0;
  const int c = std::getc(in_);
  if (c == EOF) {
    chr_ = kEnd;
    at_end_ = true;
  } else {
    buffer_.push_back(static_cast<char>(c));
    chr_ = static_cast<unsigned char>(c);
  }
}

bool FormattedInput::isBlank(int c) const {
  if (c == kEnd) return false;
  return options_.ignore_eol ? isSpace(c) : (c == ' ' || c == '\t');
}

void FormattedInput::scan() {
  if (chr_ == kEnd) return;
  ++pos_;
  if (pos_ < buffer_.size()) {
    chr_ = static_cast<unsigned char>(buffer_[pos_]);
    return;
  }
  const int c = at_end_ ? EOF : std::getc(in_);
  if (c == EOF) {
    at_end_ = true;
    chr_ = kEnd;
    return;
  }
  buffer_.push_back(static_cast<char>(c));
  chr_ = static_cast<unsigned char>(c);
}

void FormattedInput::skip() {
  if (home_ >= buffer_.size()) {
    chr_ = kEnd;
    return;
  }
  if (options_.passive != 0) std::putc(buffer_[home_], echo_);
  ++home_;
  pos_ = home_ - 1;
  chr_ = 0;  // not the end: scan() moves on to home_
  scan();
}

void FormattedInput::finish(bool accepted) {
  if (!accepted && options_.passive < 0) {
    std::fwrite(buffer_.data() + home_, 1, pos_ - home_, echo_);
  }
  home_ = pos_;
  // Forget what is consumed, now and then.
  if (home_ > 65536) {
    buffer_.erase(0, home_);
    pos_ -= home_;
    home_ = 0;
  }
}

bool FormattedInput::next() {
  while (chr_ != kEnd) {
    if (options_.blanks_equal) {
      while (isBlank(chr_)) skip();
      if (chr_ == kEnd) return false;
    }
    const bool eat_line = !options_.ignore_eol && chr_ != '\n';
    numbers_.clear();
    strings_ = presets_;
    size_t f = 0;
    while (f < fields_.size() && match(f)) ++f;
    if (f == fields_.size()) return true;
    skip();  // a false start
    if (eat_line) {
      while (chr_ != '\n') {
        if (chr_ == kEnd) return false;
        skip();
      }
      skip();
    }
  }
  return false;
}

bool FormattedInput::match(size_t index) {
  const Field& f = fields_[index];
  switch (f.kind) {
    case Field::Kind::literal: {
      size_t i = 0;
      do {
        const int want = static_cast<unsigned char>(f.text[i]);
        if (options_.blanks_equal && isBlank(want)) {
          if (!isBlank(chr_)) return false;
          while (i < f.text.size() && isBlank(static_cast<unsigned char>(f.text[i]))) ++i;
          do scan();
          while (isBlank(chr_));
        } else if (want == chr_) {
          ++i;
          scan();
        } else {
          return false;
        }
      } while (i < f.text.size());
      return true;
    }
    case Field::Kind::string:
    case Field::Kind::number: {
      const bool number = f.kind == Field::Kind::number;
      int delim = kEnd;
      if (index + 1 < fields_.size() && fields_[index + 1].kind == Field::Kind::literal) {
        delim = static_cast<unsigned char>(fields_[index + 1].text[0]);
      }
      std::string word;
      size_t number_start = std::string::npos;
      bool in_word = true;
      do {
        if (number) {
          in_word = (number_start == std::string::npos && isBlank(chr_)) || (chr_ != kEnd && isNumberChar(chr_));
        } else {
          in_word = chr_ != kEnd && chr_ != '\n';
        }
        if (in_word) {
          if (options_.blanks_equal && delim != kEnd) {
            in_word = isBlank(delim) ? !isBlank(chr_) : chr_ != delim;
          } else {
            in_word = static_cast<int>(word.size()) < f.width;
          }
        }
        if (in_word) {
          if (number && number_start == std::string::npos && !isBlank(chr_)) number_start = word.size();
          word += static_cast<char>(chr_);
          scan();
        }
      } while (in_word && word.size() < kMaxWord);
      if (!number) {
        const auto it = strings_.find(f.text);
        if (it == strings_.end()) {
          strings_.emplace(f.text, word);
        } else if (it->second != word) {
          return false;
        }
        return true;
      }
      const double d = number_start == std::string::npos ? 0.0 : std::atof(word.c_str() + number_start);
      const auto it = numbers_.find(f.text);
      if (it == numbers_.end()) {
        numbers_.emplace(f.text, d);
        return true;
      }
      const double difference = (it->second - d) / (d == 0. ? 1. : d);
      return !(difference > .001 || difference < -.001);
    }
  }
  return false;
}

void writeRecord(std::FILE* out, const std::vector<Field>& fields, const std::vector<double>& values,
                 const std::map<std::string, std::string>& strings, bool blanks_equal) {
  bool after_text = false;  // the previous field did not end with a blank
  size_t value = 0;
  for (size_t i = 0; i < fields.size(); ++i) {
    const Field& f = fields[i];
    const bool before_text = blanks_equal && i + 1 < fields.size() &&
                             !(fields[i + 1].kind == Field::Kind::literal && fields[i + 1].text[0] == ' ');
    switch (f.kind) {
      case Field::Kind::literal:
        std::fputs(f.text.c_str(), out);
        after_text = f.text.back() != ' ';
        break;
      case Field::Kind::string: {
        const auto it = strings.find(f.text);
        if (it == strings.end()) throw rad::FormatError(f.text + ": undefined string");
        int pad = f.width - static_cast<int>(it->second.size());
        if (after_text) std::fputs(it->second.c_str(), out);
        if (!(after_text && before_text)) {
          while (pad-- > 0) std::putc(' ', out);
        }
        if (!after_text) std::fputs(it->second.c_str(), out);
        after_text = true;
        break;
      }
      case Field::Kind::number: {
        const double v = values[value++];
        const double magnitude = std::fabs(v);
        // The conversion: "g", ".<width-5>e" in wide fields, ".0f" for
        // whole numbers; then the flags for the side it may grow on.
        char type[16];
        if (f.width <= 9) {
          std::snprintf(type, sizeof type, "g");
        } else {
          std::snprintf(type, sizeof type, ".%de", f.width - 5);
        }
        if (magnitude < 2147483648.0) {
          const double whole = std::floor(magnitude + .5);
          if (whole != 0 && std::fabs(magnitude - whole) <= magnitude * 1e-14) std::snprintf(type, sizeof type, ".0f");
        }
        char format[48];
        if (after_text && before_text) {
          std::snprintf(format, sizeof format, "%%%s", type);
        } else if (after_text) {
          std::snprintf(format, sizeof format, "%%-%d%s", f.width, type);
        } else {
          std::snprintf(format, sizeof format, "%%%d%s", f.width, type);
        }
        char text[512];
        std::snprintf(text, sizeof text, format, v);
        std::fputs(text, out);
        after_text = true;
        break;
      }
    }
  }
}

}  // namespace rcalc
