#pragma once
// What the scene generators that mimic a Radiance program (gensky,
// gendaylit) give back, and how they fail. They run in-process for inline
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

// Appends printf-formatted text (the generators' output is printf's, digit
// for digit).
void appendFormat(std::string& out, const char* format, ...) __attribute__((format(printf, 2, 3)));

// C's atof and atoi, which is how these programs read their numbers: the
// longest prefix that is a number, 0 when there is none.
double leadingReal(const std::string& word);
int leadingInt(const std::string& word);

}  // namespace parser
