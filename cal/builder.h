#pragma once
// cal::ProgramBuilder: a Program from function files loaded in contexts (as
// Radiance loads one file per context), the expressions and function names
// that scene primitives give, and the names the host supplies.
//
// Contexts follow Radiance's caldefn.c: a name defined while a context is
// current is qualified with it ("x" in context "sky" is x`sky); a name used
// there is looked up most qualified first, then in each outer context, down
// to the global one; then among the host's names and the built-ins. A
// leading context mark ("`x") means the current context only, a trailing
// one ("x`") the global name. A later definition of a qualified name
// replaces an earlier one (constants too, as Radiance allows).
//
// Errors are reported by build(), never at evaluation: syntax errors as
// file:line:col; an undefined name, a wrong argument count or a constant
// that needs the host, in anything an expression, a function reference or
// an output column uses, as "where: file:line:col: reason". Definitions that
// nothing uses are not checked beyond their syntax (as Radiance reports them
// only when they are evaluated).
#include <memory>
#include <string>
#include <string_view>

#include "cal/program.h"

namespace cal {

// The context Radiance gives a function file named in a primitive's string
// argument: its name without a final ".cal" (any case); "" for "." (no file).
std::string contextForFile(std::string_view file_argument);

inline constexpr int kOwnArity = -1;

class ProgramBuilder {
 public:
  ProgramBuilder();
  ~ProgramBuilder();
  ProgramBuilder(ProgramBuilder&&) noexcept;
  ProgramBuilder& operator=(ProgramBuilder&&) noexcept;

  // Definitions, in order. A source with the name and context of one added
  // before is skipped (Radiance loads a file once per context) unless
  // once_per_context is false (rcalc's -e and -f, read as often as given).
  void addSource(Source source, bool once_per_context = true);
  // A global name every Context supplies (Dx, Px, ...).
  HostId addHostVariable(std::string name);
  // A global function supplied per Context (Context::setHostFunction); arity
  // -1 = any count.
  HostFunctionId addHostFunction(std::string name, int arity);
  // An expression (not a definition), e.g. in a primitive's string argument,
  // compiled in `context`; `where` begins every message about it, e.g.
  // "room.rad:12: brightfunc 'sky'".
  ExpressionId addExpression(std::string text, std::string context, std::string where);
  // A function a primitive names (colorpict's red/green/blue function, a data
  // type's func), looked up in `context`, which must take `arity` arguments.
  // Arity kOwnArity takes a definition's own count (Radiance's colordata asks
  // fundefined() whether its green and blue functions take one or three);
  // Program::callee(ref).arity tells it afterwards. With `fewer_allowed`, it
  // is called as Radiance's funvalue() calls one: with `arity` values, of
  // which a function of fewer parameters takes the first ones (a function
  // material's brdf(x, y, z), given the direction to a light source and its
  // solid angle).
  FunctionRef addFunctionReference(std::string name, std::string context, int arity,
                                   std::string where, bool fewer_allowed = false);

  // For rcalc: $N input columns in expressions and $N = expr outputs in
  // sources (otherwise both are errors).
  void allowChannels();
  // For rcalc: the global variable `name` as an expression if one is defined
  // (Program::present tells), e.g. rcalc's cond.
  ExpressionId addVariableIfDefined(std::string name, std::string where);
  // For rcalc -n (Radiance does not fold constants then): an operation on
  // numbers that warns (1/0, sqrt(-1)) is left to warn at evaluation instead
  // of being the error "bad constant expression".
  void setLenientConstants(bool lenient);

  // Links everything; throws CalError.
  Program build() &&;

 private:
  friend class Linker;
  friend class Program;
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace cal
