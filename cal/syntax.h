#pragma once
// The syntax of calcomp definition files, as Radiance's reference manual and
// its icalc(1)/rcalc(1) pages describe it: a sequence of definitions
//
//   name = expr ;          a variable
//   name : expr ;          a constant (evaluated once)
//   f(a, b, ..) = expr ;   a function ('=' or ':')
//   $N = expr ;            an output column (rcalc)
//
// with expressions over numbers, names, calls, parentheses and the operators
// + - * / ^. Precedence, loosest first: + and - (left to right), * and /
// (left to right), ^ (right to left: 2^3^2 is 2^9), then one unary - or +
// applied to a primary (so -2^2 is (-2)^2 = 4, as Radiance parses it).
// There are no comparison or logical operators; if() and select() do that.
// $N (N a positive integer) in an expression is input column N (rcalc).
// Comments are enclosed in { } and nest. The last ';' of a text may be left
// out (as in rcalc -e 'a=1;b=2'); empty statements are skipped.
//
// Names are letters, digits, '_', '.' and the context mark '`' (not starting
// with a digit or '.'). The context mark qualifies a name (caldefn.c): a
// leading mark ("`x") keeps it in the current context only, a trailing one
// ("x`") names the global x, and one inside ("x`P.") is part of the name.
#include <string>
#include <string_view>
#include <vector>

namespace cal {

// A 1-based line and column in a source text.
struct SourcePos {
  int line = 0;
  int column = 0;
};

// One expression of the syntax tree.
struct Expr {
  enum class Kind { number, name, call, negate, binary, channel };
  Kind kind = Kind::number;
  char op = 0;                // '+', '-', '*', '/' or '^' for binary
  double value = 0;           // number; channel: its number
  std::string name;           // name, call
  std::vector<Expr> operands; // negate: 1, binary: 2, call: its arguments
  SourcePos pos;
};

// One definition, with the place of its name. An output column ($N = ...)
// has channel N and no name.
struct Definition {
  std::string name;
  int channel = 0;
  bool is_function = false;
  bool is_constant = false;
  std::vector<std::string> params;
  Expr body;
  SourcePos pos;
};

// The deepest recursion of the parser (each parenthesis or call argument costs
// five levels: about 200 nested parentheses), which bounds its stack.
inline constexpr int kMaxNesting = 1000;

// Parses a whole text; file_name is used in errors. Throws CalError.
std::vector<Definition> parseDefinitions(std::string_view text, const std::string& file_name);
// Parses a text that is one expression (a primitive's string argument, an
// rcalc -o field). Throws CalError.
Expr parseExpression(std::string_view text, const std::string& file_name);

// The largest channel number $N accepted.
inline constexpr int kMaxChannel = 1000000;

// Whether c may start a name (a letter, '_' or '`') and continue one (also
// digits and '.').
bool isNameStart(char c);
bool isNameChar(char c);

}  // namespace cal
