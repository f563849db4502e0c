// The bytecode against the walk (Context::setReferenceEvaluation): random
// programs over every operation, built once and evaluated both ways, give
// the same bits, the same warnings in the same order and the same errors,
// at depth bounds that make evaluation cross from the bytecode to the walk
// at every level.
#include "cal/bytecode.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cal/builder.h"
#include "cal/error.h"
#include "cal/program.h"

namespace cal {
namespace {

// Random function files: variables that use those before them (and any,
// inside a branch), functions (recursive ones behind an if), functions
// passed as arguments, and every operator and built-in.
class Generator {
 public:
  explicit Generator(uint32_t seed) : random_(seed) {}

  std::string file() {
    std::string text = "c0 : 2.5; c1 : c0 * 3 - 1; sq(x) : x * x;\n";
    text += "apply(g, x) = g(x) + g(x * 2);\n";
    text += "twice(g, x, y) = g(g(x, y), y);\n";
    text += "down(n, a) = if(n - .5, down(n - 1, a * 1.5) + a, a);\n";
    text += "lazy(a, b) = if(a, b, 1);\n";
    for (int f = 0; f < kFunctions; ++f) {
      text += "f" + std::to_string(f) + "(a, b) " + (pick(4) == 0 ? ":" : "=") + " " + expression(3, f, true) + ";\n";
    }
    for (int v = 0; v < kVariables; ++v) {
      variable_ = v;
      text += "v" + std::to_string(v) + " = " + expression(4, kFunctions, false) + ";\n";
    }
    variable_ = kVariables;
    return text;
  }

  std::string expression() { return expression(5, kFunctions, false); }

  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
  double real() {
    static const double special[] = {0, -0.0, 1, -1, .5, 2, 1e300, -1e300, 1e-300, 3, 700, -3.5};
    if (pick(3) == 0) return special[pick(static_cast<int>(std::size(special)))];
    return std::uniform_real_distribution<double>(-4, 4)(random_);
  }

  static constexpr int kFunctions = 3;
  static constexpr int kVariables = 8;

 private:
  std::string number() {
    static const char* const numbers[] = {"0", "1", "2", ".5", "3.25", "1e300", "1e-300", "PI", "c0", "c1", "(-0)"};
    return numbers[pick(static_cast<int>(std::size(numbers)))];
  }

  // An expression of at most `depth` levels, in function `function` (its
  // parameters a and b; it may call the functions before it) or, with
  // in_function false, in variable variable_'s definition.
  std::string expression(int depth, int function, bool in_function, bool branch = false) {
    if (depth <= 0) return leaf(function, in_function, branch);
    const auto sub = [&](bool in_branch = false) {
      return expression(depth - 1 - pick(2), function, in_function, branch || in_branch);
    };
    static const char* const unary[] = {"rand", "floor", "ceil", "sqrt", "exp", "log", "log10", "sin",
                                         "cos",  "tan",   "asin", "acos", "atan", "erf", "erfc"};
    static const char* const triple[] = {"noise3", "noise3x", "noise3y", "noise3z", "fnoise3"};
    static const char* const operators[] = {"+", "-", "*", "/", "^"};
    switch (pick(16)) {
      case 0:
      case 1:
      case 2:
      case 3: return "(" + sub() + operators[pick(5)] + sub() + ")";
      case 4: return "-(" + sub() + ")";
      case 5: return "if(" + sub() + ", " + sub(true) + ", " + sub(true) + ")";
      case 6: {
        std::string s = "select(" + sub();
        for (int i = pick(4); i >= 0; --i) s += ", " + sub(true);
        return s + ")";
      }
      case 7: return std::string(unary[pick(static_cast<int>(std::size(unary)))]) + "(" + sub() + ")";
      case 8: {
        std::string s = pick(2) == 0 ? "min(" : "max(";
        s += sub();
        for (int i = pick(3); i > 0; --i) s += ", " + sub();
        return s + ")";
      }
      case 9: return "atan2(" + sub() + ", " + sub() + ")";
      case 10:
        return std::string(triple[pick(static_cast<int>(std::size(triple)))]) + "(" + sub() + ", " + sub() + ", " +
               sub() + ")";
      case 11: {
        std::string s = "hf(";
        for (int i = pick(3); i >= 0; --i) s += sub() + (i > 0 ? ", " : "");
        return s + ")";
      }
      case 12:
        if (function > 0) return "f" + std::to_string(pick(function)) + "(" + sub() + ", " + sub() + ")";
        return "sq(" + sub() + ")";
      case 13: {
        switch (pick(5)) {
          case 0: return "apply(" + std::string(pick(2) == 0 ? "sin" : "sqrt") + ", " + sub() + ")";
          case 1: return function > 0 ? "twice(f" + std::to_string(pick(function)) + ", " + sub() + ", " + sub() + ")"
                                      : "twice(atan2, " + sub() + ", " + sub() + ")";
          case 2: return "down(" + std::to_string(pick(6)) + ", " + sub() + ")";
          case 3: return "lazy(" + sub() + ", " + sub() + ")";
          default: return "arg(" + std::to_string(pick(5)) + ")";
        }
      }
      case 14: return "$" + std::to_string(1 + pick(3));
      default: return leaf(function, in_function, branch);
    }
  }

  std::string leaf(int function, bool in_function, bool branch) {
    (void)function;
    // Mostly not numbers (operations on numbers alone are folded, and a
    // fold that warns is refused).
    switch (pick(8)) {
      case 0: return number();
      case 1:
      case 2: return pick(2) == 0 ? "Dx" : "Dy";
      case 3:
      case 4:
        if (in_function) return pick(2) == 0 ? "a" : "b";
        [[fallthrough]];
      default:
        // Variables before this one (in a function: none); any one inside
        // a branch (a recursion that may end).
        if (branch && pick(3) == 0) return "v" + std::to_string(pick(kVariables));
        if (!in_function && variable_ > 0) return "v" + std::to_string(pick(variable_));
        return pick(2) == 0 ? "Dx" : number();
    }
  }

  std::mt19937 random_;
  int variable_ = kVariables;
};

struct Outcome {
  std::vector<uint64_t> bits;        // each value's bits, or 0 after an error
  std::vector<std::string> messages;  // warnings and errors, in order
  bool operator==(const Outcome&) const = default;
};

void record(Outcome& out, const std::function<double()>& f) {
  try {
    out.bits.push_back(std::bit_cast<uint64_t>(f()));
  } catch (const CalError& e) {
    out.bits.push_back(0);
    out.messages.push_back(std::string("error: ") + e.what());
  }
}

// Everything the program gives for the same hosts, in one mode.
Outcome run(const Program& p, const std::vector<ExpressionId>& expressions, HostFunctionId hf, int max_depth,
            bool reference, uint32_t seed) {
  Outcome out;
  Context c(p, max_depth);
  c.setReferenceEvaluation(reference);
  c.setWarnings({&out, [](const void* data, std::string_view m) {
                   static_cast<Outcome*>(const_cast<void*>(data))->messages.emplace_back(m);
                 }});
  c.setHostFunction(hf, {nullptr, [](const void*, std::span<const double> a) {
                           double s = 0;
                           for (const double x : a) s = s * .5 + x;
                           return a.size() == 2 ? 1 / s : s;
                         }});
  c.setChannels({nullptr, [](const void*, int n) { return n * .75 - 1; }});
  const double args[] = {2, -1.5, 0};
  c.setArguments(args);
  Generator values(seed);
  const HostId dx = p.host("Dx"), dy = p.host("Dy");
  for (int ray = 0; ray < 3; ++ray) {
    c.set(dx, values.real());
    c.set(dy, values.real());
    for (const ExpressionId e : expressions) record(out, [&] { return evaluate(p, c, e); });
    // Again in the same epoch (kept values), and all at once.
    record(out, [&] { return evaluate(p, c, expressions.back()); });
    c.newEpoch();
    std::vector<double> batch(expressions.size());
    record(out, [&] { return static_cast<double>(evaluate(p, c, expressions, batch)); });
    for (const double v : batch) out.bits.push_back(std::bit_cast<uint64_t>(v));
    for (int f = 0; f < Generator::kFunctions; ++f) {
      const std::vector<double> a{values.real(), values.real()};
      record(out, [&] { return call(p, c, p.function("f" + std::to_string(f)), a); });
    }
    record(out, [&] { return evaluate(p, c, p.variable("v" + std::to_string(Generator::kVariables - 1))); });
  }
  return out;
}

TEST(CalBytecode, AgreesWithTheWalkOnRandomPrograms) {
  int built = 0, compared = 0;
  for (uint32_t seed = 1; seed <= 300; ++seed) {
    Generator g(seed);
    ProgramBuilder b;
    b.allowChannels();
    b.addHostVariable("Dx");
    b.addHostVariable("Dy");
    const HostFunctionId hf = b.addHostFunction("hf", -1);
    b.addSource({"gen.cal", g.file(), ""});
    std::vector<ExpressionId> expressions;
    for (int i = 0; i < 6; ++i) expressions.push_back(b.addExpression(g.expression(), "", "e" + std::to_string(i)));
    expressions.push_back(b.addExpression("v" + std::to_string(Generator::kVariables - 1), "", "last"));
    std::optional<Program> p;
    try {
      p.emplace(std::move(b).build());
    } catch (const CalError&) {
      continue;  // e.g. a constant expression that warns, or a division by the number 0
    }
    ++built;
    for (const int max_depth : {300, 40, 17, 9, 4, 2, 1, 0}) {
      const Outcome bytecode = run(*p, expressions, hf, max_depth, false, seed);
      const Outcome walk = run(*p, expressions, hf, max_depth, true, seed);
      ASSERT_EQ(bytecode.bits, walk.bits) << "seed " << seed << " depth " << max_depth;
      ASSERT_EQ(bytecode.messages, walk.messages) << "seed " << seed << " depth " << max_depth;
      ++compared;
    }
  }
  // Most programs build (and are compared at every bound).
  EXPECT_GT(built, 200);
  EXPECT_EQ(compared, built * 8);
}

// Numbers folded into operations, on either side, with signed zeros,
// infinities and NaNs, with constants folded as Radiance does and (rcalc
// -n) not: the same bits as the walk's.
TEST(CalBytecode, FoldedNumbersGiveTheSameBits) {
  const char* const numbers[] = {"0", "(-0)", "1", "(-2.5)", "1e308", "(-1e308)"};
  const char* const operators[] = {"+", "-", "*", "/", "^"};
  for (const bool lenient : {false, true}) {
    ProgramBuilder b;
    b.setLenientConstants(lenient);
    const HostId dx = b.addHostVariable("Dx");
    // Variables are flattened (numbers move first); expressions are not.
    b.addSource({"f.cal", "n = 1e308 * Dx * 10 - 1e308 * Dx * 10;", ""});
    std::vector<ExpressionId> expressions;
    for (const char* k : numbers) {
      for (const char* op : operators) {
        // (Dividing by the number 0 is an error unless constants are left.)
        const bool zero_divisor = std::string(op) == "/" && std::stod(std::string(k).substr(k[0] == '(')) == 0;
        if (lenient || !zero_divisor) {
          expressions.push_back(b.addExpression(std::string("Dx ") + op + " " + k, "", "e"));
          expressions.push_back(b.addExpression(std::string("n ") + op + " " + k, "", "e"));
        }
        expressions.push_back(b.addExpression(std::string(k) + " " + op + " Dx", "", "e"));
        expressions.push_back(b.addExpression(std::string("Dx * ") + k + " " + op + " Dx * " + k, "", "e"));
      }
    }
    std::optional<Program> p;
    try {
      p.emplace(std::move(b).build());
    } catch (const CalError& e) {
      FAIL() << e.what();
    }
    for (const double x : {0.0, -0.0, 1.0, -3.0, 1e308, -std::numeric_limits<double>::infinity()}) {
      Outcome got[2];
      for (const bool reference : {false, true}) {
        Outcome& out = got[reference ? 1 : 0];
        Context c(*p);
        c.setReferenceEvaluation(reference);
        c.setWarnings({&out, [](const void* data, std::string_view m) {
                         static_cast<Outcome*>(const_cast<void*>(data))->messages.emplace_back(m);
                       }});
        c.set(dx, x);
        for (const ExpressionId e : expressions) record(out, [&] { return evaluate(*p, c, e); });
      }
      EXPECT_EQ(got[0].bits, got[1].bits) << "Dx " << x << (lenient ? " lenient" : "");
      EXPECT_EQ(got[0].messages, got[1].messages) << "Dx " << x << (lenient ? " lenient" : "");
    }
  }
}

// Deep recursion and long sums: the bytecode hands over to the walk near
// the bound and fails at the node the walk fails at.
TEST(CalBytecode, DepthBoundIsTheWalks) {
  std::string sum = "s = Dx";
  for (int i = 0; i < 3000; ++i) sum += " + Dx * " + std::to_string(i % 7);
  const std::vector<Source> sources{
      {"f.cal", "f(x) = if(x, f(x - 1) + 1, 0); g(x) = if(x, 1 + g(x - 1), sin(Dx)); v = f(Dx); w = g(Dx);\n" +
                    sum + ";\n"}};
  const std::vector<std::string> hosts{"Dx"};
  const Program p = Program::compile(sources, hosts);
  for (const int max_depth : {10000, 3001, 3000, 2999, 500, 77, 31, 5}) {
    for (const double dx : {3.0, 40.0, 200.0, 2000.0}) {
      for (const char* name : {"v", "w", "s"}) {
        std::string results[2];
        for (const bool reference : {false, true}) {
          Context c(p, max_depth);
          c.setReferenceEvaluation(reference);
          c.set(p.host("Dx"), dx);
          try {
            results[reference ? 1 : 0] = std::to_string(evaluate(p, c, p.variable(name)));
          } catch (const CalError& e) {
            results[reference ? 1 : 0] = e.what();
          }
        }
        EXPECT_EQ(results[0], results[1]) << name << " " << dx << " at " << max_depth;
      }
    }
  }
}

// A variable's small body is inlined where it is used: one sequence, and
// still evaluated once per epoch (its warning given once).
TEST(CalBytecode, InlinedVariablesAreKeptPerEpoch) {
  const std::vector<Source> sources{{"f.cal", "w = 1 / Dx; a = w + 1; b = w * 2; v = a + b;"}};
  const std::vector<std::string> hosts{"Dx"};
  const Program p = Program::compile(sources, hosts);
  const Bytecode& code = p.bytecode();
  const Sequence& v = code.sequences[static_cast<size_t>(code.body[static_cast<size_t>(p.variable("v").index)])];
  int variables = 0, inlined = 0;
  for (int32_t i = v.first; code.instructions[static_cast<size_t>(i)].code != Code::ret; ++i) {
    variables += code.instructions[static_cast<size_t>(i)].code == Code::variable ? 1 : 0;
    inlined += code.instructions[static_cast<size_t>(i)].code == Code::cached ? 1 : 0;
  }
  EXPECT_EQ(variables, 0);
  EXPECT_EQ(inlined, 4);  // a, w, b, w
  std::vector<std::string> warnings;
  Context c(p);
  c.setWarnings({&warnings, [](const void* data, std::string_view m) {
                   static_cast<std::vector<std::string>*>(const_cast<void*>(data))->emplace_back(m);
                 }});
  c.set(p.host("Dx"), 0);
  EXPECT_EQ(evaluate(p, c, p.variable("v")), 1);
  EXPECT_EQ(warnings, std::vector<std::string>{"Division by zero"});
  c.set(p.host("Dx"), 4);
  EXPECT_EQ(evaluate(p, c, p.variable("v")), 1.25 + .5);
}

TEST(CalBytecode, BatchStopsAtTheFirstValueThatIsNotFinite) {
  ProgramBuilder b;
  const HostId dx = b.addHostVariable("Dx");
  b.addSource({"f.cal", "big = 1e300 * Dx; n = big * big - big * big;", ""});
  const ExpressionId e0 = b.addExpression("Dx + 1", "", "e0");
  const ExpressionId e1 = b.addExpression("n", "", "e1");
  const ExpressionId e2 = b.addExpression("arg(7)", "", "e2");
  const Program p = std::move(b).build();
  Context c(p);
  std::vector<double> values(3, -1);
  const std::vector<ExpressionId> all{e0, e1, e2};
  c.set(dx, 10);
  EXPECT_EQ(evaluate(p, c, all, values), 1u);  // n is NaN; arg(7) is never evaluated
  EXPECT_EQ(values[0], 11);
  EXPECT_TRUE(std::isnan(values[1]));
  c.set(dx, 0);
  EXPECT_THROW(evaluate(p, c, all, values), CalError);  // n is 0: arg(7) is missing
  const std::vector<ExpressionId> two{e0, e1};
  EXPECT_EQ(evaluate(p, c, two, values), 2u);
  EXPECT_THROW(evaluate(p, c, two, std::span<double>(values.data(), 1)), std::invalid_argument);
}

}  // namespace
}  // namespace cal
