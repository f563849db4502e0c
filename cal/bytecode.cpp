// Lowering a linked Program's nodes to its Bytecode (cal/bytecode.h).
#include "cal/bytecode.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "cal/library.h"
#include "cal/program.h"

namespace cal {

namespace {

// A sequence higher than this is left to the walk (which the depth bound
// stops anyway unless a Context is given a bound above the default); it
// also bounds the recursion of lowering.
constexpr int32_t kMaxLoweredHeight = 1024;

// A variable's body is inlined where it is used if it has at most this many
// nodes, in at most this many nested inlinings, while the sequence is
// shorter than the third bound and inlining has made fewer instructions
// than the last (so that it cannot multiply a program).
constexpr int32_t kMaxInlinedNodes = 48;
constexpr size_t kMaxInlineNesting = 4;
constexpr size_t kMaxInliningLength = 256;
constexpr size_t kInliningBudgetPerNode = 4;

class Lowering {
 public:
  explicit Lowering(const Program& program)
      : program_(program), nodes_(program.nodes()), kids_(program.kids()) {}

  Bytecode run() {
    measure();
    budget_ = kInliningBudgetPerNode * nodes_.size() + 4096;
    out_.argument.assign(kids_.size(), -1);
    const auto& defs = program_.definitions();
    out_.body.assign(defs.size(), -1);
    for (size_t d = 0; d < defs.size(); ++d) {
      if (defs[d].body >= 0) out_.body[d] = sequence(defs[d].body);
    }
    for (size_t e = 0; e < program_.expressionCount(); ++e) {
      out_.expression.push_back(program_.expressionDefinition(ExpressionId{static_cast<int32_t>(e)}));
    }
    return std::move(out_);
  }

 private:
  // What is being lowered: one sequence's instructions, its height and the
  // values it holds now and at most.
  struct Building {
    std::vector<Instruction> code;
    int32_t height = 0;
    int32_t held = 0;
    int32_t most = 0;
  };

  // Per node: the height of its subtree, and whether evaluating it can
  // touch Radiance's error state (set it, clear it or read it: anything but
  // numbers, host variables, input columns and + - * and negation of them).
  void measure() {
    height_.assign(nodes_.size(), 1);
    size_.assign(nodes_.size(), 1);
    touches_.assign(nodes_.size(), 0);
    const auto& known = program_.constantKnown();
    for (size_t n = 0; n < nodes_.size(); ++n) {
      const Program::Node& node = nodes_[n];
      int32_t h = 0;
      int32_t size = 1;
      bool touches = false;
      // A node's operands are made before it (their indices are lower).
      for (int32_t i = 0; i < node.count; ++i) {
        const auto k = static_cast<size_t>(kids_[static_cast<size_t>(node.first + i)]);
        h = std::max(h, height_[k]);
        size = std::min(size + size_[k], kMaxInlinedNodes + 1);
        touches = touches || touches_[k] != 0;
      }
      height_[n] = std::min(h, kMaxLoweredHeight) + 1;
      size_[n] = size;
      switch (node.op) {
        case Op::number:
        case Op::function_value:
        case Op::host:
        case Op::channel:
        case Op::add:
        case Op::sub:
        case Op::mul:
        case Op::add_number:
        case Op::mul_number:
        case Op::negate: break;
        case Op::variable: touches = touches || known.empty() || known[static_cast<size_t>(node.target)] == 0; break;
        default: touches = true; break;
      }
      touches_[n] = touches ? 1 : 0;
    }
  }

  const Program::Node& node(int32_t n) const { return nodes_[static_cast<size_t>(n)]; }
  int32_t kid(const Program::Node& n, int32_t i) const { return kids_[static_cast<size_t>(n.first + i)]; }
  bool isNumber(int32_t n) const { return node(n).op == Op::number; }
  bool touches(int32_t n) const { return touches_[static_cast<size_t>(n)] != 0; }

  int32_t sequence(int32_t root) {
    Sequence s;
    s.root = root;
    if (height_[static_cast<size_t>(root)] > kMaxLoweredHeight) {
      s.first = -1;
      s.height = std::numeric_limits<int32_t>::max();  // beyond every bound
    } else {
      Building b;
      emit(b, root, 1);
      add(b, {Code::ret});
      s.first = static_cast<int32_t>(out_.instructions.size());
      s.height = b.height;
      s.stack = b.most;
      out_.instructions.insert(out_.instructions.end(), b.code.begin(), b.code.end());
    }
    out_.sequences.push_back(s);
    return static_cast<int32_t>(out_.sequences.size() - 1);
  }

  // Adds an instruction that changes the number of values held by `change`.
  static size_t add(Building& b, Instruction in, int32_t change = 0) {
    b.code.push_back(in);
    b.held += change;
    b.most = std::max(b.most, b.held);
    return b.code.size() - 1;
  }
  static Instruction make(Code code, int32_t a = 0, int32_t b = 0, double k = 0) {
    Instruction in;
    in.code = code;
    in.a = a;
    in.b = b;
    in.k = k;
    return in;
  }
  static Instruction checked(Code code, Op op, bool fresh, int32_t a = 0, int32_t b = 0) {
    Instruction in = make(code, a, b);
    in.op = op;
    in.fresh = fresh;
    return in;
  }
  // Makes instruction `at` skip to the end of the code so far.
  static void land(Building& b, size_t at) {
    b.code[at].a = static_cast<int32_t>(b.code.size() - at - 1);
  }
  // A number operand folded into its operation is still a level of the walk.
  static void reach(Building& b, int32_t level) { b.height = std::max(b.height, level); }

  // Whether variable `def`, used at `level`, has its body inlined there.
  bool inlinable(const Building& b, int32_t def, int32_t level) const {
    const int32_t body = program_.definitions()[static_cast<size_t>(def)].body;
    return body >= 0 && size_[static_cast<size_t>(body)] <= kMaxInlinedNodes &&
           level + height_[static_cast<size_t>(body)] <= kMaxLoweredHeight &&
           emitting_ + height_[static_cast<size_t>(body)] <= kMaxLoweredHeight && budget_ > 0 &&
           inlining_.size() < kMaxInlineNesting && b.code.size() < kMaxInliningLength &&
           std::find(inlining_.begin(), inlining_.end(), def) == inlining_.end();
  }

  // An operation that clears the error state before its operands: with an
  // instruction of its own if any operand touches that state; else the
  // instruction that ends it clears it ("fresh", what this gives).
  bool clearFirst(Building& b, const Program::Node& n) {
    for (int32_t i = 0; i < n.count; ++i) {
      if (touches(kid(n, i))) {
        add(b, make(Code::clear));
        return false;
      }
    }
    return true;
  }

  void emit(Building& b, int32_t n, int32_t level) {
    ++emitting_;
    emitNode(b, n, level);
    --emitting_;
  }

  void emitNode(Building& b, int32_t n, int32_t level) {
    reach(b, level);
    const Program::Node& nd = node(n);
    switch (nd.op) {
      case Op::number:
      case Op::function_value: add(b, make(Code::number, 0, 0, nd.value), 1); return;
      case Op::host: add(b, make(Code::host, nd.target), 1); return;
      case Op::channel: add(b, make(Code::channel, nd.target), 1); return;
      case Op::variable: {
        const auto& known = program_.constantKnown();
        if (!known.empty() && known[static_cast<size_t>(nd.target)] != 0) {
          add(b, make(Code::number, 0, 0, program_.constantValues()[static_cast<size_t>(nd.target)]), 1);
        } else if (inlinable(b, nd.target, level)) {
          const size_t check = add(b, make(Code::cached, 0, nd.target));
          inlining_.push_back(nd.target);
          const size_t start = b.code.size();
          emit(b, program_.definitions()[static_cast<size_t>(nd.target)].body, level + 1);
          budget_ -= std::min(budget_, b.code.size() - start);
          inlining_.pop_back();
          add(b, make(Code::store, 0, nd.target));
          land(b, check);
        } else {
          add(b, make(Code::variable, nd.target, level), 1);
        }
        return;
      }
      case Op::param: add(b, make(Code::param, nd.target, level), 1); return;
      case Op::add:
      case Op::sub:
      case Op::mul: arithmetic(b, nd, level); return;
      case Op::add_number:
        emit(b, kid(nd, 0), level + 1);
        add(b, make(Code::add_k, 0, 0, nd.value));
        return;
      case Op::mul_number:
        if (node(kid(nd, 0)).op == Op::host) {
          reach(b, level + 1);
          add(b, make(Code::host_mul_k, node(kid(nd, 0)).target, 0, nd.value), 1);
        } else {
          emit(b, kid(nd, 0), level + 1);
          add(b, make(Code::mul_k, 0, 0, nd.value));
        }
        return;
      case Op::host_call_number: add(b, make(Code::host_call_k, nd.target, n, nd.value), 1); return;
      case Op::div: divide(b, nd, level); return;
      case Op::pow: {
        const bool fresh = clearFirst(b, nd);
        emit(b, kid(nd, 0), level + 1);
        if (isNumber(kid(nd, 1))) {
          reach(b, level + 1);
          Instruction in = checked(Code::power_k, Op::pow, fresh);
          in.k = node(kid(nd, 1)).value;
          add(b, in);
        } else {
          emit(b, kid(nd, 1), level + 1);
          add(b, checked(Code::power, Op::pow, fresh), -1);
        }
        return;
      }
      case Op::negate:
        emit(b, kid(nd, 0), level + 1);
        add(b, make(Code::negate));
        return;
      case Op::call:
        // Its arguments are evaluated when the callee first uses them.
        for (int32_t i = 0; i < nd.count; ++i) {
          out_.argument[static_cast<size_t>(nd.first + i)] = sequence(kid(nd, i));
        }
        add(b, make(Code::call, level, n), 1);
        return;
      case Op::call_param: add(b, make(Code::walk, level, n), 1); return;
      case Op::invalid: add(b, make(Code::invalid, 0, n), 1); return;
      case Op::choose: {
        const bool fresh = clearFirst(b, nd);
        emit(b, kid(nd, 0), level + 1);
        const size_t branch = add(b, checked(Code::branch, Op::choose, fresh), -1);
        emit(b, kid(nd, 1), level + 1);
        const size_t jump = add(b, make(Code::jump), -1);
        land(b, branch);
        emit(b, kid(nd, 2), level + 1);
        land(b, jump);
        add(b, checked(Code::finish, Op::choose, false));
        return;
      }
      case Op::select: {
        const bool fresh = clearFirst(b, nd);
        emit(b, kid(nd, 0), level + 1);
        // The index is replaced by a value (when out of range, or 0) or
        // popped before a choice is evaluated.
        const size_t select = add(b, checked(Code::select, Op::select, fresh, 0, nd.count));
        std::vector<size_t> table, ends;
        for (int32_t i = 1; i < nd.count; ++i) table.push_back(add(b, make(Code::jump)));
        for (int32_t i = 1; i < nd.count; ++i) {
          land(b, table[static_cast<size_t>(i - 1)]);
          b.held -= 1;
          emit(b, kid(nd, i), level + 1);
          ends.push_back(add(b, make(Code::jump)));
        }
        land(b, select);
        for (const size_t e : ends) land(b, e);
        add(b, checked(Code::finish, Op::select, false));
        return;
      }
      case Op::host_arg: {
        const bool fresh = clearFirst(b, nd);
        emit(b, kid(nd, 0), level + 1);
        add(b, checked(Code::host_arg, Op::host_arg, fresh, 0, n));
        return;
      }
      case Op::host_call:
      default: {  // the library functions
        const bool fresh = clearFirst(b, nd);
        for (int32_t i = 0; i < nd.count; ++i) emit(b, kid(nd, i), level + 1);
        if (nd.count == 1 && unaryLibraryFunction(nd.op) != nullptr) {
        Instruction in = checked(Code::unary, nd.op, fresh);
        in.function = unaryLibraryFunction(nd.op);
        add(b, in);
        return;
      }
      const Code code = nd.op == Op::host_call ? Code::host_call : Code::library;
        // The arguments are passed in place, the top stored above them.
        add(b, checked(code, nd.op, fresh, nd.count, n), 1);
        b.held -= nd.count;
        return;
      }
    }
  }

  // + - *: a number operand is folded into the operation, on whichever side
  // it is (each keeps its side: the results are then the same bits).
  void arithmetic(Building& b, const Program::Node& nd, int32_t level) {
    const int32_t x = kid(nd, 0), y = kid(nd, 1);
    // A host variable times a number is one instruction.
    if (nd.op == Op::mul && (isNumber(x) != isNumber(y)) && node(isNumber(x) ? y : x).op == Op::host) {
      reach(b, level + 1);
      const Code code = isNumber(x) ? Code::host_k_mul : Code::host_mul_k;
      add(b, make(code, node(isNumber(x) ? y : x).target, 0, node(isNumber(x) ? x : y).value), 1);
      return;
    }
    if (isNumber(y) && !isNumber(x)) {
      emit(b, x, level + 1);
      reach(b, level + 1);
      const Code code = nd.op == Op::add ? Code::add_k : nd.op == Op::sub ? Code::sub_k : Code::mul_k;
      add(b, make(code, 0, 0, node(y).value));
    } else if (isNumber(x) && !isNumber(y)) {
      reach(b, level + 1);
      emit(b, y, level + 1);
      const double k = node(x).value;
      const Code code = nd.op == Op::add ? Code::k_add : nd.op == Op::sub ? Code::k_sub : Code::k_mul;
      add(b, make(code, 0, 0, nd.op == Op::add ? 0.0 + k : k));
    } else {
      emit(b, x, level + 1);
      emit(b, y, level + 1);
      add(b, make(nd.op == Op::add ? Code::add : nd.op == Op::sub ? Code::sub : Code::mul), -1);
    }
  }

  // Radiance evaluates the divisor first, and not the dividend of 0.
  void divide(Building& b, const Program::Node& nd, int32_t level) {
    const int32_t x = kid(nd, 0), d = kid(nd, 1);
    if (isNumber(d)) {
      reach(b, level + 1);
      if (node(d).value == 0) {
        add(b, make(Code::divide_zero), 1);
        return;
      }
      emit(b, x, level + 1);
      add(b, make(Code::divide_k, 0, 0, node(d).value));
    } else if (isNumber(x)) {
      emit(b, d, level + 1);
      reach(b, level + 1);
      add(b, make(Code::k_divide, 0, 0, node(x).value));
    } else {
      emit(b, d, level + 1);
      const size_t test = add(b, make(Code::divisor));
      emit(b, x, level + 1);
      add(b, make(Code::divide), -1);
      land(b, test);
    }
  }

  const Program& program_;
  const std::vector<Program::Node>& nodes_;
  const std::vector<int32_t>& kids_;
  std::vector<int32_t> height_;
  std::vector<int32_t> size_;  // nodes in each subtree, at most kMaxInlinedNodes + 1
  std::vector<uint8_t> touches_;
  // The variables whose bodies are being inlined (in the sequences of the
  // arguments of calls in them too), and how many more instructions
  // inlining may make.
  std::vector<int32_t> inlining_;
  size_t budget_ = 0;
  int32_t emitting_ = 0;  // the nodes being emitted (in every sequence): the recursion
  Bytecode out_;
};

}  // namespace

Bytecode lower(const Program& program) { return Lowering(program).run(); }

}  // namespace cal
