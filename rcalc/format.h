#pragma once
// rcalc's record formats (-i and -o): literal text with ${name} numeric
// fields (on output, ${expression}) and $(name) string fields; "$$" is a
// literal '$'. The width of a field is the number of characters it takes
// in the format, "${x}" being 4, which output fields are padded to.
//
// Reading a record (FormattedInput) matches the fields against the input
// as Radiance's rcalc does: literal blanks match any run of blanks (unless
// -b), a numeric field takes the characters that may belong to a number
// up to the next literal's first character (or, without a literal after it
// or with -b, up to its width), a string field likewise; a name in two
// fields must have the same value in both (numbers within 0.1%); text that
// matches no record is skipped (and copied to the output with -p or -P).
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace rcalc {

struct Field {
  enum class Kind { literal, string, number };
  Kind kind = Kind::literal;
  std::string text;  // the literal, or the name / expression without blanks
  int width = 0;
};

// The fields of a format (Radiance's readfmt: a final newline field is added
// unless ignore_eol or the format ends with one). Throws rad::FormatError
// ("format error") for a '$' not followed by '{', '(' or '$'.
std::vector<Field> parseFormat(std::string_view spec, bool ignore_eol);

struct MatchOptions {
  bool blanks_equal = true;  // -b toggles
  bool ignore_eol = false;   // -l
  int passive = 0;           // -p: 1, -P: -1
};

// Records read from a stream through an input format. The numbers and
// strings of the last record read are in numbers() and strings().
class FormattedInput {
 public:
  // `fields` is the input format; presets are -s's string values; echo is
  // where -p and -P copy the text they pass.
  FormattedInput(std::FILE* in, std::vector<Field> fields, const MatchOptions& options,
                 const std::map<std::string, std::string>& presets, std::FILE* echo);

  // Reads the next record; false at the end of the input.
  bool next();
  // After a record: consumes it; a record that was not accepted (cond <= 0)
  // is copied to the output with -P.
  void finish(bool accepted);

  const std::map<std::string, double>& numbers() const { return numbers_; }
  const std::map<std::string, std::string>& strings() const { return strings_; }

 private:
  static constexpr int kEnd = -1;

  bool isBlank(int c) const;
  void scan();  // the next character
  void skip();  // back to the start of the record, and one character on
  bool match(size_t field);

  std::FILE* in_;
  std::vector<Field> fields_;
  MatchOptions options_;
  std::map<std::string, std::string> presets_;
  std::FILE* echo_;
  std::string buffer_;  // the input from the start of the current record on
  size_t home_ = 0;     // where the current record starts in buffer_
  size_t pos_ = 0;      // the current character's position
  int chr_ = 0;         // the current character, or kEnd
  bool at_end_ = false;
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> strings_;
};

// Writes an output record through an output format: literals as they are,
// strings and numbers padded to their fields' widths as rcalc does (a blank
// on neither side of a field lets it grow instead; numbers are "%g", or "%e"
// with width - 5 decimals in fields wider than 9, or whole numbers "%.0f").
// values[i] is the value of the i-th numeric field; a string field must have
// a value (else rad::FormatError "name: undefined string").
void writeRecord(std::FILE* out, const std::vector<Field>& fields, const std::vector<double>& values,
                 const std::map<std::string, std::string>& strings, bool blanks_equal);

}  // namespace rcalc
