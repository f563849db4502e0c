// Evaluation of a linked Program: its Bytecode (cal/bytecode.h) run on a
// value stack, and the recursive walk over its nodes (every name already
// resolved to an index) that does what the bytecode does not: sequences
// that may reach the depth bound, calls of function parameters, and
// everything evaluated while the Program is being linked (before it has
// bytecode).
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "cal/bytecode.h"
#include "cal/error.h"
#include "cal/library.h"
#include "cal/program.h"

namespace cal {

namespace {
constexpr uint64_t kAlways = std::numeric_limits<uint64_t>::max();

// The argument counts of built-in and host calls evaluated into a buffer on
// the stack; longer lists use the heap.
constexpr int kInlineArgs = 8;

// Room added to the value stack when it grows, so that it seldom does.
constexpr size_t kStackSlack = 64;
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

void Context::replaceArguments(std::span<const double> args) {
  // Most hosts give the same ones again and again (the same bits: -0 is not 0).
  const auto same = [](double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); };
  if (!std::equal(args.begin(), args.end(), host_args_.begin(), host_args_.end(), same)) {
    host_args_.assign(args.begin(), args.end());
  }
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
      : program_(program),
        context_(context),
        nodes_(program.nodes()),
        kids_(program.kids()),
        code_(program.bytecode()) {}

  // Whether the bytecode runs: the program has it (not while it is being
  // linked), and the context does not ask for the walk.
  bool lowered() const { return !code_.body.empty() && !context_.reference_; }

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

  // A division by zero: 0, with Radiance's warning.
  __attribute__((noinline)) double divisionByZero() const {
    context_.error_ = kRange;
    return warn(Warning::division_by_zero, "");
  }

  // x ^ y; a power that is not a finite number (or whose operands set the
  // error state since it was cleared) gives 0 with a warning.
  double power(double x, double y) const {
    const double v = std::pow(x, y);
    if (context_.error_ == 0 && std::isfinite(v)) return v;
    return warn(Warning::illegal_power, "");
  }

  // $n, from the host (0 when it gives none).
  double channel(int32_t n) const {
    return context_.channels_.value == nullptr ? 0.0 : context_.channels_.value(context_.channels_.data, n);
  }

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
    return evaluator.value(def);
  }

  static double topExpression(const Program& program, Context& context, ExpressionId expression) {
    reset(program, context);
    Evaluator evaluator(program, context);
    // (An expression's definition is always a variable's.)
    return evaluator.value(evaluator.definitionOf(expression));
  }

  // The definition of an expression, from the bytecode's table when there.
  int32_t definitionOf(ExpressionId id) const {
    const auto e = static_cast<size_t>(id.index);
    const std::vector<int32_t>& definitions = code_.expression;
    return e < definitions.size() && definitions[e] >= 0 ? definitions[e] : expressionDefinition(program_, id);
  }

  // The definition of an expression.
  static int32_t expressionDefinition(const Program& program, ExpressionId expression) {
    if (expression.index < 0) throw std::invalid_argument("cal: not an expression of this program");
    const int32_t def = program.expressionDefinition(expression);
    if (def < 0) throw std::invalid_argument("cal: the expression is absent");
    return def;
  }

  static size_t topExpressions(const Program& program, Context& context, std::span<const ExpressionId> expressions,
                               std::span<double> values) {
    if (values.size() < expressions.size()) throw std::invalid_argument("cal: fewer values than expressions");
    reset(program, context);
    Evaluator evaluator(program, context);
    Group group{expressions, values};
    // Each evaluation that ends leaves no call under way.
    while (group.done < expressions.size() && !group.stopped) {
      if (const int32_t seq = evaluator.nextInGroup(group); seq >= 0) {
        evaluator.run<true>(seq, -1, 0, 0, &group);
      } else if (!group.stopped && group.done < expressions.size()) {
        // One the bytecode does not run from the top (the walk does).
        const int32_t def = evaluator.groupDefinition(group);
        evaluator.endInGroup(group, evaluator.value(def), -1);
      }
    }
    return group.done;
  }

  // Expressions evaluated one after the other in one run of the bytecode
  // (topExpressions), while each value is a finite number.
  struct Group {
    std::span<const ExpressionId> expressions;
    std::span<double> values;
    size_t done = 0;       // the finite values given
    bool stopped = false;  // values[done] is not finite
  };

  // The definition of the group's next expression.
  int32_t groupDefinition(const Group& g) const { return definitionOf(g.expressions[g.done]); }

  // Gives the values that are kept; the sequence that evaluates the next
  // one, or -1: all are given, or one is not finite, or the next is not
  // run by the bytecode from the top (value() evaluates it).
  int32_t nextInGroup(Group& g) {
    if (!lowered()) return -1;
    while (g.done < g.expressions.size() && !g.stopped) {
      const int32_t def = groupDefinition(g);
      if (!kept(def)) {
        const int32_t seq = code_.body[static_cast<size_t>(def)];
        if (code_.sequences[static_cast<size_t>(seq)].height > context_.max_depth_) return -1;
        return seq;
      }
      endInGroup(g, context_.cache_[static_cast<size_t>(def)], -1);
    }
    return -1;
  }

  // The value of the group's next expression; keep: the definition that
  // keeps it (-1: none).
  void endInGroup(Group& g, double v, int32_t keep) {
    if (keep >= 0) {
      context_.cache_[static_cast<size_t>(keep)] = v;
      context_.stamp_[static_cast<size_t>(keep)] = context_.epoch_;
    }
    g.values[g.done] = v;
    if (std::isfinite(v)) {
      ++g.done;
    } else {
      g.stopped = true;
    }
  }

  // A variable's value, from the top.
  double value(int32_t def) {
    if (!lowered()) return variable(def);
    if (kept(def)) return context_.cache_[static_cast<size_t>(def)];
    return runVariable(def, 0, 0);
  }

  // Whether a variable's value is kept (for this epoch, or always).
  bool kept(int32_t def) const {
    const uint64_t stamp = context_.stamp_[static_cast<size_t>(def)];
    return stamp == context_.epoch_ || stamp == kAlways;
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
    if (!evaluator.lowered()) return evaluator.eval(def.body, frame);
    return evaluator.run(evaluator.code_.body[static_cast<size_t>(function)], frame, 0, 0);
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
      case Op::div: {
        // Radiance evaluates the divisor first, and not the dividend of 0.
        const double d = eval(k[1], frame);
        if (d == 0) return divisionByZero();
        return eval(k[0], frame) / d;
      }
      case Op::pow: {
        clearError();
        const double x = eval(k[0], frame);
        return power(x, eval(k[1], frame));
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
      case Op::channel: return channel(node.target);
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

  // The bytecode. Each run evaluates one sequence whose root is at depth
  // `depth` + 1, holding its values on the context's stack from `base` on;
  // anything it evaluates in turn (a variable, a call, an argument) holds
  // its values above them.
  // With kGroup, the group's next expressions follow in the same run while
  // they can (topExpressions).
  template <bool kGroup = false>
  double run(int32_t seq, int32_t frame, int32_t depth, size_t base, Group* group = nullptr) {
    const Sequence& s = code_.sequences[static_cast<size_t>(seq)];
    if (s.height > context_.max_depth_ - depth) return walkFrom(s.root, frame, depth);
    std::vector<double>& stack = context_.stack_;
    // One more than it holds: a call stores the top above its arguments.
    const size_t need = base + static_cast<size_t>(s.stack) + 1;
    if (stack.size() < need) stack.resize(need + kStackSlack);
    double* st = stack.data() + base;
    // (Read where they are used: most sequences use few of them.)
    const std::vector<double>& host = context_.host_;
    std::vector<uint64_t>& stamp = context_.stamp_;
    std::vector<double>& cache = context_.cache_;
    const uint64_t& epoch = context_.epoch_;
    // The top of the stack is kept in `top`, the values below it in
    // st[1 .. sp - 1] (st[0] takes the empty top of the first push).
    size_t sp = 0;
    double top = 0;
    using Code = cal::Code;
    for (const Instruction* pc = code_.instructions.data() + s.first;;) {
      switch (pc->code) {
        case Code::number:
          st[sp++] = top;
          top = pc->k;
          break;
        case Code::host:
          st[sp++] = top;
          top = host[pc->a];
          break;
        case Code::host_mul_k:
          st[sp++] = top;
          top = host[pc->a] * pc->k;
          break;
        case Code::host_k_mul:
          st[sp++] = top;
          top = pc->k * host[pc->a];
          break;
        case Code::channel:
          st[sp++] = top;
          top = channel(pc->a);
          break;
        case Code::variable:
          st[sp++] = top;
          if (stamp[pc->a] == epoch) {
            top = cache[pc->a];
          } else {
            top = runVariable(pc->a, depth + pc->b, base + sp);
            st = stack.data() + base;
          }
          break;
        case Code::cached:
          if (stamp[pc->b] == epoch) {
            st[sp++] = top;
            top = cache[pc->b];
            pc += pc->a;
          }
          break;
        case Code::store:
          cache[pc->b] = top;
          stamp[pc->b] = epoch;
          break;
        case Code::param:
          st[sp++] = top;
          top = runArgument(frame, pc->a, depth + pc->b, base + sp);
          st = stack.data() + base;
          break;
        case Code::add:
          top = (0.0 + st[--sp]) + top;
          break;
        case Code::sub:
          top = st[--sp] - top;
          break;
        case Code::mul:
          top = st[--sp] * top;
          break;
        case Code::add_k:
          top = (0.0 + top) + pc->k;
          break;
        case Code::sub_k:
          top = top - pc->k;
          break;
        case Code::mul_k:
          top = top * pc->k;
          break;
        case Code::k_add:
          top = pc->k + top;
          break;
        case Code::k_sub:
          top = pc->k - top;
          break;
        case Code::k_mul:
          top = pc->k * top;
          break;
        case Code::negate:
          top = -top;
          break;
        case Code::divisor:
          if (top == 0) {
            top = divisionByZero();
            pc += pc->a;
          }
          break;
        case Code::divide:
          top = top / st[--sp];
          break;
        case Code::k_divide:
          top = top == 0 ? divisionByZero() : pc->k / top;
          break;
        case Code::divide_k:
          top = top / pc->k;
          break;
        case Code::divide_zero:
          st[sp++] = top;
          top = divisionByZero();
          break;
        case Code::power: {
          const double x = st[--sp];
          if (pc->fresh) clearError();
          top = power(x, top);
          break;
        }
        case Code::power_k:
          if (pc->fresh) clearError();
          top = power(top, pc->k);
          break;
        case Code::clear:
          clearError();
          break;
        case Code::jump:
          pc += pc->a;
          break;
        case Code::branch: {
          if (pc->fresh) clearError();
          const double condition = top;
          top = st[--sp];
          if (!(condition > 0)) pc += pc->a;
          break;
        }
        case Code::select: {
          if (pc->fresh) clearError();
          const double index = top;
          const int n = pc->b;
          const double rounded = index + .5;
          if (index < -.5 || !(rounded < n)) {
            context_.error_ = kDomain;
            top = 0;
            pc += pc->a;
          } else if (const int i = static_cast<int>(rounded); i == 0) {
            top = n - 1;
            pc += pc->a;
          } else {
            top = st[--sp];
            pc += i - 1;  // onto the jump to choice i
          }
          break;
        }
        case Code::finish:
          top = finishLibrary(top, pc->op);
          break;
        case Code::library:
        case Code::host_call: {
          // The arguments in place, the top stored above the others.
          st[sp] = top;
          const int32_t n = pc->a;
          sp -= static_cast<size_t>(n - 1);
          if (pc->fresh) clearError();
          if (pc->code == Code::library) {
            top = finishLibrary(applyLibrary(pc->op, st + sp, n), pc->op);
          } else {
            const int32_t function = nodes_[static_cast<size_t>(pc->b)].target;
            const std::span<const double> args(st + sp, static_cast<size_t>(n));
            top = finishLibrary(hostCall(function, pc->b, args), Program::Op::host_call, function);
          }
          break;
        }
        case Code::unary:
          if (pc->fresh) clearError();
          top = finishLibrary(pc->function(top), pc->op);
          break;
        case Code::host_arg:
          if (pc->fresh) clearError();
          top = finishLibrary(hostArgument(pc->b, top), Program::Op::host_arg);
          break;
        case Code::host_call_k:
          st[sp++] = top;
          clearError();
          top = finishLibrary(hostCall(pc->a, pc->b, std::span<const double>(&pc->k, 1)), Program::Op::host_call,
                              pc->a);
          break;
        case Code::call:
          st[sp++] = top;
          top = runCall(pc->b, frame, depth + pc->a, base + sp);
          st = stack.data() + base;
          break;
        case Code::walk:
          st[sp++] = top;
          top = walkFrom(pc->b, frame, depth + pc->a - 1);
          st = stack.data() + base;
          break;
        case Code::invalid: failInvalid(pc->b);
        case Code::ret:
          if constexpr (kGroup) {
            endInGroup(*group, top, groupDefinition(*group));
            if (const int32_t next = nextInGroup(*group); next >= 0) {
              const Sequence& n = code_.sequences[static_cast<size_t>(next)];
              if (stack.size() < base + static_cast<size_t>(n.stack) + 1) {
                stack.resize(base + static_cast<size_t>(n.stack) + 1 + kStackSlack);
              }
              st = stack.data() + base;
              sp = 0;
              pc = code_.instructions.data() + n.first;
              continue;  // (not past its first instruction)
            }
          }
          return top;
        default: __builtin_unreachable();  // (no range check: every code is handled above)
      }
      ++pc;
    }
  }

  // A variable's value, evaluated and kept for the epoch (its node at `depth`).
  double runVariable(int32_t def, int32_t depth, size_t base) {
    auto& stamp = context_.stamp_[static_cast<size_t>(def)];
    if (stamp == kAlways) return context_.cache_[static_cast<size_t>(def)];
    const double v = run(code_.body[static_cast<size_t>(def)], -1, depth, base);
    context_.cache_[static_cast<size_t>(def)] = v;
    stamp = context_.epoch_;
    return v;
  }

  // Argument i of the current call, evaluated in its caller's frame the
  // first time it is needed.
  double runArgument(int32_t frame, int32_t i, int32_t depth, size_t base) {
    const Context::Frame f = context_.frames_[static_cast<size_t>(frame)];
    const size_t slot = f.values + static_cast<size_t>(i);
    if (context_.done_[slot] != 0) return context_.values_[slot];
    const size_t kid = static_cast<size_t>(f.first + i);
    const int32_t seq = code_.argument[kid];
    const double v = seq >= 0 ? run(seq, f.caller, depth, base) : walkFrom(kids_[kid], f.caller, depth);
    context_.values_[slot] = v;
    context_.done_[slot] = 1;
    return v;
  }

  double runCall(int32_t n, int32_t frame, int32_t depth, size_t base) {
    const Program::Node& node = nodes_[static_cast<size_t>(n)];
    const int32_t callee = pushFrame(frame, node.first, node.count);
    const double v = run(code_.body[static_cast<size_t>(node.target)], callee, depth, base);
    popFrame();
    return v;
  }

  // Node n by the walk, in `frame`, the node at depth `depth` + 1.
  double walkFrom(int32_t n, int32_t frame, int32_t depth) {
    context_.depth_ = depth;
    return eval(n, frame);
  }

  const Program& program_;
  Context& context_;
  const std::vector<Program::Node>& nodes_;
  const std::vector<int32_t>& kids_;
  const Bytecode& code_;
};

double evaluate(const Program& program, Context& context, VariableId variable) {
  return Evaluator::topVariable(program, context, variable.index);
}

double evaluate(const Program& program, Context& context, ExpressionId expression) {
  return Evaluator::topExpression(program, context, expression);
}

size_t evaluate(const Program& program, Context& context, std::span<const ExpressionId> expressions,
                std::span<double> values) {
  return Evaluator::topExpressions(program, context, expressions, values);
}

double call(const Program& program, Context& context, FunctionId function, std::span<const double> args) {
  return Evaluator::topCall(program, context, function.index, args);
}

double call(const Program& program, Context& context, FunctionRef function, std::span<const double> args) {
  if (function.index < 0) throw std::invalid_argument("cal: not a function reference of this program");
  return Evaluator::topReference(program, context, function, args);
}

}  // namespace cal
