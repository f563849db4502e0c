#pragma once
// The function language as genrev, genworm and gensurf give it (Radiance's
// calcomp with their additions): PI, the spline functions hermite, bezier
// and bspline of five arguments, the definitions of -e and -f in the order
// given, the curve's or surface's own functions of t or (s, t) defined by
// the command line's expressions, and expressions evaluated once (the
// segment counts). Built on the cal library; errors are its messages
// ("x(t): column 5: unexpected ..."), warnings Radiance's ("Division by
// zero").
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "parser/gen_input.h"
#include "parser/generator.h"

namespace parser {

class GeneratorFunctions {
 public:
  explicit GeneratorFunctions(std::string program);
  ~GeneratorFunctions();
  GeneratorFunctions(GeneratorFunctions&&) noexcept;
  GeneratorFunctions& operator=(GeneratorFunctions&&) noexcept;

  // An -e option's definitions, and an -f option's file, found as the real
  // ones find it (GeneratorFailure "program: cannot find file 'x.cal'" when
  // there is none); call them in command-line order.
  void addDefinitions(const std::string& expression_text);
  void addFile(const GeneratorInput& in, const std::string& name);
  // When argv[i] is -e or -f and a value follows, adds it as above, moves i
  // to the value and returns true. (Without a value the real ones crash;
  // the caller refuses it with its usage.)
  bool takeOption(const std::vector<std::string>& argv, std::size_t& i, const GeneratorInput& in);
  // A function whose parameters are `params` ("t", or "s,t"), defined by
  // `expression` (a command-line argument). Returns its handle.
  int defineFunction(const std::string& role, const std::string& params, const std::string& expression);
  // An expression evaluated once (a segment count). Returns its handle.
  int addValue(const std::string& role, const std::string& expression);
  // Links everything: throws SceneError ("program: " + the cal message).
  void build();

  // After build():
  double value(int handle, std::vector<std::string>& warnings);
  double call(int handle, std::span<const double> args, std::vector<std::string>& warnings);
  // Whether `name` is defined as a function of `arity` parameters (Radiance's
  // fundefined(name) == arity), e.g. gensurf's valid(s, t); then callNamed
  // calls it.
  bool definesFunction(const std::string& name, int arity) const;
  double callNamed(const std::string& name, std::span<const double> args, std::vector<std::string>& warnings);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace parser
