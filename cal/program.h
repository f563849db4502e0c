#pragma once
// A compiled set of calcomp definitions (cal::Program) and its evaluation
// (cal::Context, cal::evaluate, cal::call). Programs are built with
// cal::ProgramBuilder (cal/builder.h), or with Program::compile for a list of
// sources in the global context.
//
// Every name is resolved when the program is built (to a definition, a
// parameter, a host variable or function, or a built-in), so evaluation does
// no lookup by name, and the program is lowered to a flat bytecode
// (cal/bytecode.h) that evaluation runs. A Program is immutable afterwards,
// and any number of threads may evaluate it at once, each with its own
// Context.
//
// Caching: a variable's value is computed once per "evaluation epoch" of its
// Context and reused until the host changes a host variable or the host
// arguments (each change starts a new epoch), the way Radiance evaluates a
// variable once per ray. Constants are computed once, when the Program is
// built, and so are pure operations on numbers and calls of constant
// functions (f(x) : ...) with numbers for arguments. Function results are
// not cached; a function's argument is evaluated when the function first
// uses it (never, if it does not) and kept for the rest of that call, as
// Radiance's are.
//
// Arithmetic is Radiance's: a division by zero, a power that is not a finite
// number and a built-in function whose result is NaN or infinite give 0 and
// a warning (Context::setWarnings), as do select() with an index out of
// range; arg(n) beyond the real arguments is an error (CalError).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cal/bytecode.h"
#include "cal/op.h"

namespace cal {

// One source text, the name its errors give, and the context its names are
// defined in ("" = global; Radiance's calcontext(): a function file loaded
// for a primitive has the context of its file name without ".cal", see
// contextForFile in cal/builder.h).
struct Source {
  std::string name;
  std::string text;
  std::string context = {};
};

// Handles into a Program.
struct VariableId {
  int32_t index = -1;
};
struct FunctionId {
  int32_t index = -1;
};
// A variable the host supplies in each Context (Radiance's Dx, Px, Nx, ...).
struct HostId {
  int32_t index = -1;
};
// A function the host supplies in each Context.
struct HostFunctionId {
  int32_t index = -1;
};
// An expression added with ProgramBuilder::addExpression.
struct ExpressionId {
  int32_t index = -1;
};
// A function named with ProgramBuilder::addFunctionReference.
struct FunctionRef {
  int32_t index = -1;
};

// A host function's implementation: data is passed back unchanged.
struct HostFunction {
  const void* data = nullptr;
  double (*function)(const void* data, std::span<const double> args) = nullptr;
};

class Context;

class Program {
 public:
  // Parses and links the sources (each in its own context, "" = global).
  // host_variables are the names the host supplies (a global definition of
  // one of them is an error). Every definition must be valid, used or not.
  // Throws CalError with the place concerned: a syntax error, an undefined
  // name, a wrong argument count, a constant that depends on a host
  // variable or on arg(), or a recursion that can never end (a cycle of
  // definitions that calls itself outside every if() and select() branch).
  static Program compile(std::span<const Source> sources,
                         std::span<const std::string> host_variables = {});

  // The variable, function or host variable of that (fully qualified) name;
  // throws std::out_of_range when there is none (or it is of the other kind).
  VariableId variable(std::string_view name) const;
  FunctionId function(std::string_view name) const;
  HostId host(std::string_view name) const;
  HostFunctionId hostFunction(std::string_view name) const;
  // Whether anything the expressions, function references and output
  // columns may evaluate reads host variable h (Program::compile's
  // programs: anything defined). A host that evaluates only those need not
  // set the others.
  bool readsHost(HostId h) const;
  // The same for a host function: whether anything may call it.
  bool callsHostFunction(HostFunctionId f) const;
  bool hasVariable(std::string_view name) const;
  bool hasFunction(std::string_view name) const;
  // The number of parameters of a function.
  int parameterCount(FunctionId f) const;

  // The output columns ($N = expr, rcalc's), by increasing N.
  struct Output {
    int channel = 0;
    ExpressionId expression;
  };
  const std::vector<Output>& outputs() const { return outputs_; }
  // Whether an expression from ProgramBuilder::addVariableIfDefined exists.
  bool present(ExpressionId e) const;
  // The `where` an expression or function reference was added with.
  const std::string& where(ExpressionId e) const;

  // What the evaluator reads; public for it, not for hosts.
  using Op = cal::Op;
  struct Node {
    Op op = Op::number;
    int32_t target = -1;  // definition, host variable, parameter, message or channel index
    int32_t first = 0;    // first child in kids_
    int32_t count = 0;    // number of children
    int32_t where = 0;    // index into places_
    double value = 0;
  };
  struct Definition {
    std::string name;        // qualified; "" for an expression
    bool is_function = false;
    bool is_constant = false;
    int32_t params = 0;
    int32_t body = -1;       // node index
    int32_t where = 0;       // the place of its name
    // Per parameter: -1, or the argument count of the function it takes.
    std::vector<int32_t> function_params;
  };
  struct Place {
    int32_t file = 0;
    int32_t line = 0;  // 0: in an expression (the file is its `where`)
    int32_t column = 0;
  };
  // What a FunctionRef calls: a definition, a built-in or a host function.
  struct Callee {
    enum class Kind : uint8_t { definition, builtin, host } kind = Kind::definition;
    Op op = Op::number;  // builtin
    int32_t index = -1;  // definition or host function
    int32_t arity = 0;   // the values a call gives
    int32_t taken = 0;   // the first of them the callee takes (fewer_allowed)
  };

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<int32_t>& kids() const { return kids_; }
  const std::vector<Definition>& definitions() const { return defs_; }
  // Per definition: its value if it is a constant variable, else 0.
  const std::vector<double>& constantValues() const { return constant_values_; }
  // Per definition: whether constantValues() holds its value.
  const std::vector<uint8_t>& constantKnown() const { return constant_known_; }
  size_t hostCount() const { return host_names_.size(); }
  size_t hostFunctionCount() const { return host_functions_.size(); }
  const std::string& hostFunctionName(int32_t i) const { return host_functions_[i].name; }
  int32_t expressionDefinition(ExpressionId e) const { return expressions_.at(e.index).definition; }
  size_t expressionCount() const { return expressions_.size(); }
  const Callee& callee(FunctionRef f) const { return function_refs_.at(f.index).callee; }
  const std::string& message(int32_t i) const { return messages_[i]; }
  // The flat form evaluation runs (empty while the program is being linked).
  const Bytecode& bytecode() const { return bytecode_; }
  // Throws a CalError at a node's place.
  [[noreturn]] void fail(int32_t node, const std::string& reason) const;

 private:
  friend class Linker;

  struct Expression {
    int32_t definition = -1;  // -1: absent (addVariableIfDefined)
    std::string where;
  };
  struct HostFunctionInfo {
    std::string name;
    int arity = -1;
  };
  struct Reference {
    Callee callee;
    std::string where;
  };

  std::vector<std::string> files_;
  std::vector<Place> places_;
  std::vector<Node> nodes_;
  std::vector<int32_t> kids_;
  std::vector<Definition> defs_;
  std::vector<double> constant_values_;
  std::vector<uint8_t> constant_known_;
  std::vector<std::string> host_names_;
  std::vector<uint8_t> host_reads_;  // per host variable: readsHost()
  std::vector<uint8_t> host_calls_;  // per host function: callsHostFunction()
  std::vector<HostFunctionInfo> host_functions_;
  std::vector<Expression> expressions_;
  std::vector<Reference> function_refs_;
  std::vector<Output> outputs_;
  std::vector<std::string> messages_;  // of Op::invalid nodes
  Bytecode bytecode_;
};

// The bound on nested evaluation (each operator, call and variable is one
// level): beyond it evaluation throws CalError instead of exhausting the stack.
inline constexpr int kDefaultMaxDepth = 10000;

// Per-thread evaluation state for one Program: the host variables and
// functions, the host arguments (what arg(n) gives, Radiance's real
// arguments of a primitive), the variable cache and the calls under way.
//
// It keeps a pointer to its Program, which must outlive it and not move.
// The default depth bound needs up to 2 MB of stack in a release build (more
// under sanitizers): a thread that evaluates needs that much.
class Context {
 public:
  explicit Context(const Program& program, int max_depth = kDefaultMaxDepth);

  // Sets a host variable (0 until set; the id must be this program's);
  // starts a new evaluation epoch.
  void set(HostId id, double value) {
    host_[static_cast<size_t>(id.index)] = value;
    ++epoch_;
  }
  double get(HostId id) const { return host_.at(static_cast<size_t>(id.index)); }
  // Sets every host variable at once (values[i] for HostId i; there must be
  // hostCount() of them, else std::invalid_argument); one new epoch.
  void setHosts(std::span<const double> values) {
    if (values.size() != host_.size()) badHostCount(values.size());
    for (size_t i = 0; i < values.size(); ++i) host_[i] = values[i];
    ++epoch_;
  }
  // The host variables, to be written in place (each keeps its value until
  // written again); starts a new evaluation epoch, so it must be called
  // again before the next change.
  std::span<double> writeHosts() {
    ++epoch_;
    return host_;
  }
  // Sets the host arguments; starts a new evaluation epoch.
  void setArguments(std::span<const double> args) {
    if (args.empty() && host_args_.empty()) {
      ++epoch_;  // (the common case of none, without a call)
      return;
    }
    replaceArguments(args);
  }

  using HostFunction = cal::HostFunction;
  // Supplies a host function (calling one not supplied is a CalError);
  // starts a new evaluation epoch.
  void setHostFunction(HostFunctionId id, HostFunction function);

  // Where $N (N >= 1) comes from (rcalc's input columns); 0 when unset.
  struct Channels {
    const void* data = nullptr;
    double (*value)(const void* data, int channel) = nullptr;
  };
  void setChannels(Channels channels) { channels_ = channels; }
  // Where Radiance's warnings go ("Division by zero", "sqrt(): domain
  // error", ...); dropped when unset.
  struct Warnings {
    const void* data = nullptr;
    void (*warn)(const void* data, std::string_view message) = nullptr;
  };
  void setWarnings(Warnings warnings) { warnings_ = warnings; }

  // Forgets the cached variable values.
  void newEpoch() { ++epoch_; }

  // Evaluates by the recursive walk over the program's nodes instead of its
  // bytecode: the reference that the bytecode must agree with in every
  // value, warning and error (slower; for tests that compare the two).
  void setReferenceEvaluation(bool on) { reference_ = on; }

 private:
  friend class Evaluator;
  [[noreturn]] void badHostCount(size_t given) const;

  void replaceArguments(std::span<const double> args);

  const Program* program_;
  int max_depth_;
  int depth_ = 0;
  // Radiance's cal_errno (evaluate.cpp): 0, or the error since the library
  // function or power being evaluated began.
  uint8_t error_ = 0;
  bool reference_ = false;
  uint64_t epoch_ = 1;
  std::vector<double> host_;
  std::vector<double> host_args_;
  std::vector<HostFunction> host_functions_;
  Channels channels_;
  Warnings warnings_;
  std::vector<double> cache_;
  std::vector<uint64_t> stamp_;  // the epoch of each cached value; kAlways for constants
  // The calls under way: each frame's arguments are evaluated when first
  // used, in the caller's frame, and kept for the rest of the call.
  struct Frame {
    int32_t caller = -1;  // -1: outside any function
    int32_t first = -1;   // the argument nodes in the program's kids (-1: values given)
    int32_t count = 0;
    uint32_t values = 0;  // the first of its values_ and done_
  };
  std::vector<Frame> frames_;
  std::vector<double> values_;
  std::vector<uint8_t> done_;
  std::vector<double> scratch_;  // arguments of built-in and host calls
  std::vector<double> stack_;    // the bytecode's values
};

// The value of a variable. The context must have been made for this program
// (else std::invalid_argument). Throws CalError on a runtime error.
double evaluate(const Program& program, Context& context, VariableId variable);
// The value of an expression (ProgramBuilder::addExpression).
double evaluate(const Program& program, Context& context, ExpressionId expression);
// The values of several expressions, in order, as evaluate() gives them one
// by one (for less per expression); it stops after the first value that is
// not a finite number (the hosts' "compute error") and gives the number of
// finite values before it (expressions.size() when all are). values must be
// as long as expressions (else std::invalid_argument).
size_t evaluate(const Program& program, Context& context, std::span<const ExpressionId> expressions,
                std::span<double> values);
// Calls a user function with arguments (their count must be its parameter
// count, and it may not take function parameters, else std::invalid_argument).
double call(const Program& program, Context& context, FunctionId function,
            std::span<const double> args);
// Calls a function reference (ProgramBuilder::addFunctionReference) with as
// many arguments as it was added with (else std::invalid_argument).
double call(const Program& program, Context& context, FunctionRef function,
            std::span<const double> args);

}  // namespace cal
