// Evaluation of a linked Program: a recursive walk over its nodes with every
// name already resolved to an index.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "cal/error.h"
#include "cal/library.h"
#include "cal/program.h"

namespace cal {

using Code = cal::Code;

namespace {
constexpr uint64_t kAlways = std::numeric_limits<uint64_t>::max();

// The argument counts of built-in and host calls evaluated into a buffer on
// the stack; longer lists use the heap.
constexpr int kInlineArgs = 8;
// The operand stack of straight-line code (compile.cpp never needs more).
constexpr int kLinearStack = 32;
}  // namespace

Context::Context(const Program& program, int max_depth)
    : program_(&program),
      max_depth_(max_depth),
      host_(program.hostCount(), 0.0),
      host_functions_(program.hostFunctionCount()),
      cache_(program.definitions().size(), 0.0),
      stamp_(program.definitions().size(), 0) {
  const auto& known = program.constantKnown();
  for (size_t i = 0; i < known.size(); ++i) {
    if (known[i] != 0) {
      cache_[i] = program.constantValues()[i];
      stamp_[i] = kAlways;
    }
  }
}

void Context::badHostCount(size_t given) const {
  throw std::invalid_argument("cal: " + std::to_string(given) + " host values for " + std::to_string(host_.size()) +
                              " host variables");
}

void Context::setArguments(std::span<const double> args) {
  host_args_.assign(args.begin(), args.end());
  ++epoch_;
}

void Context::setHostFunction(HostFunctionId id, HostFunction function) {
  host_functions_.at(static_cast<size_t>(id.index)) = function;
  ++epoch_;
}

// The walk itself. frame is the index of the current call in the context's
// frames_ (-1 outside any function).
class Evaluator {
 public:
  Evaluator(const Program& program, Context& context)
      : program_(program), context_(context), nodes_(program.nodes()), kids_(program.kids()) {}

  double variable(int32_t def) {
    if (context_.stamp_[def] == context_.epoch_ || context_.stamp_[def] == kAlways) {
      return context_.cache_[def];
    }
    const double v = eval(program_.definitions()[def].body, -1);
    context_.cache_[def] = v;
    context_.stamp_[def] = context_.epoch_;
    return v;
  }

  // Argument i of a call, evaluated in its caller's frame the first time it
  // is needed (as Radiance does: an argument a function does not use is
  // never evaluated).
  double argument(int32_t frame, int32_t i) {
    const Context::Frame f = context_.frames_[frame];
    const size_t slot = f.values + static_cast<size_t>(i);
    if (context_.done_[slot] == 0) {
      const double v = eval(kids_[f.first + i], f.caller);
      context_.values_[slot] = v;
      context_.done_[slot] = 1;
    }
    return context_.values_[slot];
  }

  int32_t pushFrame(int32_t caller, int32_t first, int32_t count) {
    Context::Frame f;
    f.caller = caller;
    f.first = first;
    f.count = count;
    f.values = static_cast<uint32_t>(context_.values_.size());
    context_.values_.resize(context_.values_.size() + count);
    context_.done_.resize(context_.done_.size() + count, 0);
    context_.frames_.push_back(f);
    return static_cast<int32_t>(context_.frames_.size() - 1);
  }

  void popFrame() {
    const Context::Frame f = context_.frames_.back();
    context_.frames_.pop_back();
    context_.values_.resize(f.values);
    context_.done_.resize(f.values);
  }

  double callUser(int32_t n, int32_t def, int32_t frame) {
    const Program::Node& node = nodes_[n];
    const int32_t callee = pushFrame(frame, node.first, node.count);
    const double v = eval(program_.definitions()[def].body, callee);
    popFrame();
    return v;
  }

  // Radiance's warnings, each with the value 0 that replaces the result.
  __attribute__((noinline)) double warn(Warning warning, std::string_view function) const {
    if (context_.warnings_.warn == nullptr) return 0;
    std::string message;
    switch (warning) {
      case Warning::division_by_zero: message = "Division by zero"; break;
      case Warning::illegal_power: message = "Illegal power"; break;
      case Warning::domain: message = std::string(function) + "(): domain error"; break;
      case Warning::range: message = std::string(function) + "(): range error"; break;
      case Warning::none: return 0;
    }
    context_.warnings_.warn(context_.warnings_.data, message);
    return 0;
  }

  // Radiance's error state (cal_errno): a division by zero sets "range", a
  // library function or power whose value is NaN "domain" and infinite
  // "range", select() out of range "domain". Each library function and
  // each power clears it before evaluating its arguments and, if it is set
  // when it ends (by its own value or by anything evaluated within it, even
  // an inner call that already warned), warns and gives 0.
  static constexpr uint8_t kDomain = 1;
  static constexpr uint8_t kRange = 2;

  void clearError() const { context_.error_ = 0; }

  // The end of a built-in's call (named only when it warns) or of a host
  // function's (host >= 0).
  double finishLibrary(double v, Program::Op op, int32_t host = -1) const {
    if (context_.error_ == 0) {
      if (std::isfinite(v)) return v;
      context_.error_ = std::isnan(v) ? kDomain : kRange;
    }
    return warn(context_.error_ == kDomain ? Warning::domain : Warning::range,
                host >= 0 ? std::string_view(program_.hostFunctionName(host)) : builtinName(op));
  }

  // select(): argument i + 1 of the n; 0 gives n - 1, the number of choices.
  // An index out of range is a domain error (0).
  template <typename Get>
  double select(double index, int n, Get&& get) const {
    const double rounded = index + .5;
    if (index < -.5 || !(rounded < n)) {
      context_.error_ = kDomain;
      return finishLibrary(0, Program::Op::select);
    }
    const int i = static_cast<int>(rounded);
    if (i == 0) return finishLibrary(n - 1, Program::Op::select);
    return finishLibrary(get(i), Program::Op::select);
  }

  // arg(n): the host's argument n (rounded); below 1, their count.
  double hostArgument(int32_t n, double x) const {
    const double rounded = x + .5;
    const auto available = static_cast<double>(context_.host_args_.size());
    if (!(rounded >= 1)) return available;
    if (!(rounded < available + 1)) failArg(n, rounded);
    return context_.host_args_[static_cast<size_t>(rounded) - 1];
  }

  // The host function's value (the caller checks it as a library function's).
  double hostCall(int32_t function, int32_t n, std::span<const double> args) const {
    const HostFunction& f = context_.host_functions_[function];
    if (f.function == nullptr) {
      const std::string reason = "host function '" + program_.hostFunctionName(function) + "' is not supplied";
      if (n < 0) throw CalError(program_.hostFunctionName(function), 0, 0, reason);
      program_.fail(n, reason);
    }
    return f.function(f.data, args);
  }

  // A call of a built-in or host function whose arguments are all evaluated
  // first (out of eval() so that its buffer does not enlarge eval's frame):
  // node n's own op, or `op` for a built-in passed as a function.
  __attribute__((noinline)) double eagerCall(int32_t n, int32_t frame, Program::Op op) {
    const Program::Node& node = nodes_[n];
    double inline_args[kInlineArgs];
    std::vector<double> heap_args;
    double* a = inline_args;
    if (node.count > kInlineArgs) {
      heap_args.resize(node.count);
      a = heap_args.data();
    }
    clearError();
    for (int32_t i = 0; i < node.count; ++i) a[i] = eval(kids_[node.first + i], frame);
    if (op == Program::Op::host_call) {
      const double v = hostCall(node.target, n, std::span<const double>(a, node.count));
      return finishLibrary(v, op, node.target);
    }
    return finishLibrary(applyLibrary(op, a, node.count), op);
  }

  // A host function of one argument (pcomb's ri(n), Radiance's arg-like
  // functions): no argument buffer.
  __attribute__((noinline)) double hostCallOne(int32_t n, int32_t frame) {
    const Program::Node& node = nodes_[n];
    clearError();
    const double a = eval(kids_[node.first], frame);
    const double v = hostCall(node.target, n, std::span<const double>(&a, 1));
    return finishLibrary(v, Program::Op::host_call, node.target);
  }

  // Straight-line code (compile.cpp, Linker::linearize): the same
  // operations as the tree it replaces, in the same order.
  __attribute__((noinline)) double runLinear(const Program::Node& node, int32_t frame) {
    double stack[kLinearStack];
    int top = -1;  // index of the top value
    const Instruction* code = program_.code().data() + node.first;
    const Instruction* const end = code + node.count;
    for (; code != end; ++code) {
      const Instruction& in = *code;
      switch (in.code) {
        case Code::push_number: stack[++top] = in.value; break;
        case Code::push_host: stack[++top] = context_.host_[in.a]; break;
        case Code::push_param: {
          const double v = argument(frame, in.a);
          stack[++top] = v;
          break;
        }
        case Code::push_variable: {
          const double v = variable(in.a);
          stack[++top] = v;
          break;
        }
        case Code::push_eval: {
          const double v = eval(in.a, frame);
          stack[++top] = v;
          break;
        }
        case Code::add:
          stack[top - 1] = (0.0 + stack[top - 1]) + stack[top];
          --top;
          break;
        case Code::sub:
          stack[top - 1] -= stack[top];
          --top;
          break;
        case Code::mul:
          stack[top - 1] *= stack[top];
          --top;
          break;
        case Code::negate: stack[top] = -stack[top]; break;
        case Code::add_number: stack[top] = (0.0 + stack[top]) + in.value; break;
        case Code::mul_number: stack[top] *= in.value; break;
        case Code::clear_error: clearError(); break;
        case Code::pow: {
          const double v = std::pow(stack[top - 1], stack[top]);
          --top;
          stack[top] = context_.error_ == 0 && std::isfinite(v) ? v : warn(Warning::illegal_power, "");
          break;
        }
        case Code::library: {
          top -= in.count - 1;
          stack[top] = finishLibrary(applyLibrary(in.op, stack + top, in.count), in.op);
          break;
        }
        case Code::host_call: {
          top -= in.count - 1;
          const double v = hostCall(in.a, in.node, std::span<const double>(stack + top, in.count));
          stack[top] = finishLibrary(v, Program::Op::host_call, in.a);
          break;
        }
        case Code::host_call_number: {
          clearError();
          const double v = hostCall(in.a, in.node, std::span<const double>(&in.value, 1));
          stack[++top] = finishLibrary(v, Program::Op::host_call, in.a);
          break;
        }
        case Code::host_arg: stack[top] = finishLibrary(hostArgument(in.node, stack[top]), Program::Op::host_arg); break;
      }
    }
    return stack[0];
  }

  __attribute__((noinline)) double hostCallNumber(int32_t n) {
    const Program::Node& node = nodes_[n];
    clearError();
    const double v = hostCall(node.target, n, std::span<const double>(&node.value, 1));
    return finishLibrary(v, Program::Op::host_call, node.target);
  }

  // A call of a function parameter: its value is the id of the function the
  // caller passed (compile.cpp), a definition or a built-in, whose argument
  // count the compiler has checked.
  __attribute__((noinline)) double callParam(int32_t n, int32_t frame) {
    const double id = argument(frame, nodes_[n].target);
    if (id >= 0) return callUser(n, static_cast<int32_t>(id), frame);
    return eagerCall(n, frame, static_cast<Program::Op>(static_cast<int>(-1 - id)));
  }

  // A fresh start for each top-level evaluation (an earlier one may have
  // thrown half-way, leaving its calls on the stack).
  static void reset(const Program& program, Context& context) {
    if (context.program_ != &program) {
      throw std::invalid_argument("cal: the context belongs to another program");
    }
    context.frames_.clear();
    context.values_.clear();
    context.done_.clear();
    context.depth_ = 0;
  }

  static double topVariable(const Program& program, Context& context, int32_t def) {
    reset(program, context);
    if (def < 0 || static_cast<size_t>(def) >= program.definitions().size() ||
        program.definitions()[def].is_function) {
      throw std::invalid_argument("cal: not a variable of this program");
    }
    Evaluator evaluator(program, context);
    return evaluator.variable(def);
  }

  static double topCall(const Program& program, Context& context, int32_t function, std::span<const double> args) {
    reset(program, context);
    if (function < 0 || static_cast<size_t>(function) >= program.definitions().size() ||
        !program.definitions()[function].is_function) {
      throw std::invalid_argument("cal: not a function of this program");
    }
    const Program::Definition& def = program.definitions()[function];
    for (const int32_t arity : def.function_params) {
      if (arity >= 0) throw std::invalid_argument("cal: " + def.name + " takes a function argument");
    }
    if (static_cast<size_t>(def.params) != args.size()) {
      throw std::invalid_argument("cal: " + def.name + " takes " + std::to_string(def.params) + " arguments");
    }
    Evaluator evaluator(program, context);
    const int32_t frame = evaluator.pushFrame(-1, -1, def.params);
    std::copy(args.begin(), args.end(), context.values_.begin());
    std::fill(context.done_.begin(), context.done_.end(), 1);
    return evaluator.eval(def.body, frame);
  }

  static double topReference(const Program& program, Context& context, FunctionRef ref,
                             std::span<const double> args) {
    const Program::Callee& callee = program.callee(ref);
    if (static_cast<int32_t>(args.size()) != callee.arity) {
      throw std::invalid_argument("cal: the function reference takes " + std::to_string(callee.arity) +
                                  " arguments");
    }
    if (callee.taken >= 0 && static_cast<size_t>(callee.taken) < args.size()) {
      args = args.first(static_cast<size_t>(callee.taken));
    }
    if (callee.kind == Program::Callee::Kind::definition) return topCall(program, context, callee.index, args);
    reset(program, context);
    Evaluator evaluator(program, context);
    using Op = Program::Op;
    evaluator.clearError();
    switch (callee.kind) {
      case Program::Callee::Kind::host:
        return evaluator.finishLibrary(evaluator.hostCall(callee.index, -1, args), Op::host_call, callee.index);
      case Program::Callee::Kind::builtin:
        switch (callee.op) {
          case Op::choose: return evaluator.finishLibrary(args[0] > 0 ? args[1] : args[2], Op::choose);
          case Op::select:
            return evaluator.select(args[0], static_cast<int>(args.size()),
                                    [&](int i) { return args[static_cast<size_t>(i)]; });
          case Op::host_arg: return evaluator.finishLibrary(evaluator.hostArgument(-1, args[0]), Op::host_arg);
          default:
            return evaluator.finishLibrary(applyLibrary(callee.op, args.data(), static_cast<int>(args.size())),
                                           callee.op);
        }
      case Program::Callee::Kind::definition: break;
    }
    return 0;
  }

 private:
  // The errors' messages are built out of eval(), whose frame stays small.
  [[noreturn]] __attribute__((noinline)) void failArg(int32_t n, double rounded) const {
    const std::string reason = "missing real argument " + std::to_string(static_cast<long long>(
                                                              std::min(rounded, 1e15)));
    if (n < 0) throw CalError("arg", 0, 0, reason);
    program_.fail(n, reason);
  }
  [[noreturn]] __attribute__((noinline)) void failDepth(int32_t n) const {
    program_.fail(n, "evaluation nested deeper than " + std::to_string(context_.max_depth_) +
                         " levels (a recursion that does not end?)");
  }
  [[noreturn]] __attribute__((noinline)) void failInvalid(int32_t n) const {
    program_.fail(n, program_.message(nodes_[n].target));
  }

  // One level of the walk: counts the levels of nesting, throwing beyond
  // the context's bound (after a throw the count is reset by the next
  // top-level evaluation, so no cleanup is needed on the way out).
  double eval(int32_t n, int32_t frame) {
    if (++context_.depth_ > context_.max_depth_) failDepth(n);
    const double v = evalNode(n, frame);
    --context_.depth_;
    return v;
  }

  // The common cases are in this one function (no helpers per child) so
  // that each level costs one stack frame.
  __attribute__((always_inline)) double evalNode(int32_t n, int32_t frame) {
    const Program::Node& node = nodes_[n];
    const int32_t* k = kids_.data() + node.first;
    using Op = Program::Op;
    switch (node.op) {
      case Op::number: return node.value;
      case Op::function_value: return node.value;
      case Op::add: {
        // Radiance's sums start from 0 (so -0 + -0 is 0).
        const double a = 0.0 + eval(k[0], frame);
        return a + eval(k[1], frame);
      }
      case Op::sub: return eval(k[0], frame) - eval(k[1], frame);
      case Op::mul: return eval(k[0], frame) * eval(k[1], frame);
      case Op::add_number: return (0.0 + eval(k[0], frame)) + node.value;
      case Op::mul_number: return eval(k[0], frame) * node.value;
      case Op::host_call_number: return hostCallNumber(n);
      case Op::linear: return runLinear(node, frame);
      case Op::div: {
        // Radiance evaluates the divisor first, and not the dividend of 0.
        const double d = eval(k[1], frame);
        if (d == 0) {
          context_.error_ = kRange;
          return warn(Warning::division_by_zero, "");
        }
        return eval(k[0], frame) / d;
      }
      case Op::pow: {
        clearError();
        const double x = eval(k[0], frame);
        const double v = std::pow(x, eval(k[1], frame));
        if (context_.error_ == 0 && std::isfinite(v)) return v;
        return warn(Warning::illegal_power, "");
      }
      case Op::negate: return -eval(k[0], frame);
      case Op::variable: return variable(node.target);
      case Op::host: return context_.host_[node.target];
      case Op::param: return argument(frame, node.target);
      case Op::call: return callUser(n, node.target, frame);
      case Op::call_param: return callParam(n, frame);
      case Op::host_arg: {
        clearError();
        return finishLibrary(hostArgument(n, eval(k[0], frame)), Op::host_arg);
      }
      case Op::channel:
        return context_.channels_.value == nullptr ? 0.0
                                                   : context_.channels_.value(context_.channels_.data, node.target);
      case Op::invalid: failInvalid(n);
      case Op::choose:
        clearError();
        return finishLibrary(eval(k[0], frame) > 0 ? eval(k[1], frame) : eval(k[2], frame), Op::choose);
      case Op::select:
        clearError();
        return select(eval(k[0], frame), node.count, [&](int i) { return eval(k[i], frame); });
      case Op::rand:
      case Op::floor:
      case Op::ceil:
      case Op::sqrt:
      case Op::exp:
      case Op::log:
      case Op::log10:
      case Op::sin:
      case Op::cos:
      case Op::tan:
      case Op::asin:
      case Op::acos:
      case Op::atan:
      case Op::erf:
      case Op::erfc: {
        clearError();
        const double x = eval(k[0], frame);
        return finishLibrary(applyLibrary(node.op, &x, 1), node.op);
      }
      case Op::host_call:
        if (node.count == 1) return hostCallOne(n, frame);
        return eagerCall(n, frame, node.op);
      case Op::min:
      case Op::max:
      case Op::atan2:
      case Op::noise3:
      case Op::noise3x:
      case Op::noise3y:
      case Op::noise3z:
      case Op::fnoise3: return eagerCall(n, frame, node.op);
    }
    return 0;
  }

  const Program& program_;
  Context& context_;
  const std::vector<Program::Node>& nodes_;
  const std::vector<int32_t>& kids_;
};

double evaluate(const Program& program, Context& context, VariableId variable) {
  return Evaluator::topVariable(program, context, variable.index);
}

double evaluate(const Program& program, Context& context, ExpressionId expression) {
  if (expression.index < 0) throw std::invalid_argument("cal: not an expression of this program");
  const int32_t def = program.expressionDefinition(expression);
  if (def < 0) throw std::invalid_argument("cal: the expression is absent");
  return Evaluator::topVariable(program, context, def);
}

double call(const Program& program, Context& context, FunctionId function, std::span<const double> args) {
  return Evaluator::topCall(program, context, function.index, args);
}

double call(const Program& program, Context& context, FunctionRef function, std::span<const double> args) {
  if (function.index < 0) throw std::invalid_argument("cal: not a function reference of this program");
  return Evaluator::topReference(program, context, function, args);
}

}  // namespace cal
