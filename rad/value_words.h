#pragma once
// The words of Radiance's numeric text files (data files, font files): white
// space separated, '#' starting a comment to the end of the line, each word
// checked as an integer or a real the way Radiance's readers check them.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "rad/error.h"

namespace rad {

// Radiance keeps a word in a 64-byte buffer and refuses longer ones.
inline constexpr size_t kMaxValueWordLength = 63;

class ValueWords {
 public:
  ValueWords(std::string_view text, std::string file_name)
      : text_(text), file_name_(std::move(file_name)) {}

  // The next word, or nullopt at the end of the text. A NUL byte ends the
  // word's meaning, as in Radiance's C strings. Throws FormatError for a word
  // longer than kMaxValueWordLength.
  std::optional<std::string_view> next();

  // The next word as an integer (optional sign and digits only) or a real
  // (Radiance's float syntax: no bare ".", an exponent needs digits). `what`
  // names the value in the errors: "unexpected end of file: expected what" or
  // "expected what, found 'word'". Integers beyond the int range are refused.
  int nextInt(const std::string& what);
  double nextReal(const std::string& what);
  // nullopt at the end of the text instead of an error.
  std::optional<int> nextIntOrEnd(const std::string& what);

  // 1-based line of the last word returned (or of the end of the text).
  int line() const { return word_line_; }
  FileLoc location() const { return {file_name_, word_line_}; }
  [[noreturn]] void fail(const std::string& reason) const;
  // Bytes not yet read: a bound on how many more words can follow.
  size_t remaining() const { return text_.size() - pos_; }
  const std::string& fileName() const { return file_name_; }

 private:
  std::string_view text_;
  std::string file_name_;
  size_t pos_ = 0;
  int line_ = 1;       // line of text_[pos_]
  int word_line_ = 1;  // line of the last word
};

// Radiance's isint()/isflt() on a whole word.
bool isIntegerWord(std::string_view word);
bool isRealWord(std::string_view word);
// atof() of a word that isRealWord() accepted: the nearest double, +-HUGE_VAL
// when too large, 0 when too small.
double realOfWord(std::string_view word);

}  // namespace rad
