#pragma once
// The one error the cal library throws: a problem in a function file (a
// syntax error, an unresolved name, a wrong argument count, a recursion that
// cannot end) or in its evaluation (an arg() index out of range, a recursion
// deeper than the bound), with the place in the source it concerns.
#include <stdexcept>
#include <string>

namespace cal {

class CalError : public std::runtime_error {
 public:
  // what() is "file:line:column: reason"; for a place in an expression
  // (line 0, the file is its `where`) "where: column C: reason", or
  // "where: reason" for no column (0). A prefix
  // (the `where` of the expression that uses the place) comes first:
  // "prefix: file:line:column: reason".
  CalError(std::string file, int line, int column, std::string reason, std::string prefix = "");

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& reason() const { return reason_; }
  const std::string& prefix() const { return prefix_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string reason_;
  std::string prefix_;
};

}  // namespace cal
