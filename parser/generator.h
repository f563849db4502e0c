#pragma once
// What the scene generators that mimic a Radiance program (gensky,
// gendaylit) give back, how they fail, and the command-line conventions
// they share. They run in-process for inline
// commands and as programs, so they print nothing: the program's main()
// writes the text and the warnings; the scene parser reads the text.
#include <string>
#include <vector>

#include "parser/error.h"

namespace parser {

struct GeneratorOutput {
  std::string text;                   // what the program writes on standard output
  std::vector<std::string> warnings;  // its lines for standard error, whole
};

// A command line the program refuses with its usage summary: what() is the
// reason ("Use error - bad month"); a program's main() adds the summary.
class UsageError : public SceneError {
 public:
  using SceneError::SceneError;
};

// A failure a generator reports in the real program's own words: what() is
// the whole of what the real one writes on standard error (its usage line,
// "genprism: not enough vertices", "Degenerate side in prism"), without the
// final newline; the program prints it as it is and exits 1, as they do.
class GeneratorFailure : public SceneError {
 public:
  using SceneError::SceneError;
};

// C's atof and atoi, which is how these programs read their numbers: the
// longest prefix that is a number, 0 when there is none.
double leadingReal(const std::string& word);
int leadingInt(const std::string& word);

// The first three words that gensky and gendaylit share: "-ang altitude
// azimuth" (degrees, given to the generator in radians), or "month day
// time", whose time word each reads its own way. Throws UsageError ("arg
// count", "bad month", "bad day") as both do.
struct SkyStart {
  int month = 0;  // 0: solar angles given
  int day = 0;
  double altitude = 0, azimuth = 0;
};
SkyStart parseSkyStart(const std::vector<std::string>& argv);
// Throws UsageError("Use error - " + reason).
[[noreturn]] void useError(const std::string& reason);

// The option words after those three, as both read them: each starts with
// '-' or '+' ("bad option" otherwise) and is known by its second character
// alone; values are the words that follow ("missing value after -x" when
// there are none: the real programs read past their arguments).
class OptionWords {
 public:
  explicit OptionWords(const std::vector<std::string>& argv) : argv_(argv) {}
  // Moves to the next option word; false at the end.
  bool next();
  const std::string& word() const { return argv_[option_]; }
  char letter() const { return word()[1]; }
  bool plus() const { return word()[0] == '+'; }
  const std::string& value();
  double real() { return leadingReal(value()); }
  int integer() { return leadingInt(value()); }
  // Passes over the next word, if any, unread.
  void skip() { ++at_; }

 private:
  const std::vector<std::string>& argv_;
  std::size_t at_ = 3;      // the last word read
  std::size_t option_ = 3;  // the option word
};

// Appends printf-formatted text (the generators' output is printf's, digit
// for digit).
void appendFormat(std::string& out, const char* format, ...) __attribute__((format(printf, 2, 3)));

}  // namespace parser
