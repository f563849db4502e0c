#include "cal/program.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "cal/error.h"

namespace cal {
namespace {

Program compileOne(const std::string& text, std::vector<std::string> hosts = {}) {
  const std::vector<Source> sources{{"f.cal", text}};
  return Program::compile(sources, hosts);
}

// The value of variable v after compiling text alone.
double valueOf(const std::string& text, const std::string& v = "v") {
  const Program p = compileOne(text);
  Context c(p);
  return evaluate(p, c, p.variable(v));
}

// The message of the CalError compiling (and, with a variable name,
// evaluating) throws ("" if none).
std::string errorOf(const std::vector<Source>& sources, const std::string& v = "",
                    std::vector<std::string> hosts = {}) {
  try {
    const Program p = Program::compile(sources, hosts);
    if (!v.empty()) {
      Context c(p);
      evaluate(p, c, p.variable(v));
    }
  } catch (const CalError& e) {
    return e.what();
  }
  return "";
}
std::string errorOf(const std::string& text, const std::string& v = "",
                    std::vector<std::string> hosts = {}) {
  return errorOf(std::vector<Source>{{"f.cal", text}}, v, std::move(hosts));
}

// The value of v and the warnings its evaluation gave.
struct Warned {
  double value = 0;
  std::vector<std::string> warnings;
  bool operator==(const Warned&) const = default;
};
std::ostream& operator<<(std::ostream& out, const Warned& w) {
  out << w.value << " {";
  for (const std::string& m : w.warnings) out << " '" << m << "'";
  return out << " }";
}
Warned warningsOf(const std::string& text) {
  const Program p = compileOne(text);
  Context c(p);
  Warned w;
  c.setWarnings({&w.warnings, [](const void* data, std::string_view m) {
                   static_cast<std::vector<std::string>*>(const_cast<void*>(data))->emplace_back(m);
                 }});
  w.value = evaluate(p, c, p.variable("v"));
  return w;
}

TEST(CalProgram, ArithmeticPrecedenceAndAssociativity) {
  EXPECT_EQ(valueOf("v = 2^3^2;"), 512);
  EXPECT_EQ(valueOf("v = -2^2;"), 4);
  EXPECT_EQ(valueOf("x = 3; v = -x^2;"), 9);
  EXPECT_EQ(valueOf("v = 2^-1;"), 0.5);
  EXPECT_EQ(valueOf("v = 1 - 2 - 3;"), -4);
  EXPECT_EQ(valueOf("v = 8 / 4 / 2;"), 1);
  EXPECT_EQ(valueOf("v = 1 + 2 * 3 ^ 2;"), 19);
  EXPECT_EQ(valueOf("v = (1 + 2) * 3;"), 9);
  EXPECT_EQ(valueOf("v = 2 * -3 + +4;"), -2);
  EXPECT_EQ(valueOf("v = .5 + 1e-3;"), 0.501);
  EXPECT_DOUBLE_EQ(valueOf("v = PI;"), M_PI);
}

TEST(CalProgram, BuiltinFunctions) {
  EXPECT_EQ(valueOf("v = floor(-1.5);"), -2);
  EXPECT_EQ(valueOf("v = ceil(-1.5);"), -1);
  EXPECT_EQ(valueOf("v = sqrt(16);"), 4);
  EXPECT_DOUBLE_EQ(valueOf("v = exp(1);"), std::exp(1.0));
  EXPECT_DOUBLE_EQ(valueOf("v = log(10);"), std::log(10.0));
  EXPECT_DOUBLE_EQ(valueOf("v = log10(1000);"), 3);
  EXPECT_DOUBLE_EQ(valueOf("v = sin(PI/2);"), 1);
  EXPECT_DOUBLE_EQ(valueOf("v = cos(PI);"), -1);
  EXPECT_DOUBLE_EQ(valueOf("v = tan(PI/4);"), std::tan(M_PI / 4));
  EXPECT_DOUBLE_EQ(valueOf("v = asin(1);"), M_PI / 2);
  EXPECT_DOUBLE_EQ(valueOf("v = acos(-1);"), M_PI);
  EXPECT_DOUBLE_EQ(valueOf("v = atan(1);"), M_PI / 4);
  EXPECT_DOUBLE_EQ(valueOf("v = atan2(1, -1);"), 3 * M_PI / 4);
}

TEST(CalProgram, IfIsLazyAndTrueAboveZero) {
  EXPECT_EQ(valueOf("v = if(1, 2, 3);"), 2);
  EXPECT_EQ(valueOf("v = if(0, 2, 3);"), 3);
  EXPECT_EQ(valueOf("v = if(-1, 2, 3);"), 3);
  // The branch not taken is not evaluated (it would be out of range).
  EXPECT_EQ(valueOf("v = if(1, 2, arg(2));"), 2);
  EXPECT_EQ(valueOf("fact(n) = if(n - .5, n * fact(n - 1), 1); v = fact(5);"), 120);
}

TEST(CalProgram, SelectRoundsAndCounts) {
  EXPECT_EQ(valueOf("v = select(0, 7, 8, 9);"), 3);
  EXPECT_EQ(valueOf("v = select(2, 7, 8, 9);"), 8);
  EXPECT_EQ(valueOf("v = select(2.6, 7, 8, 9);"), 9);
  EXPECT_EQ(valueOf("v = select(1.4, 7, 8, 9);"), 7);
  EXPECT_EQ(valueOf("v = select(-0.4, 7, 8, 9);"), 3);
  EXPECT_EQ(valueOf("v = select(2, 7, 8, arg(2));"), 8);  // lazy
  // Out of range: Radiance's domain error, 0 with a warning.
  EXPECT_EQ(warningsOf("v = select(x, 7, 8, 9); x = 4;"), (Warned{0, {"select(): domain error"}}));
  EXPECT_EQ(warningsOf("v = select(x, 7); x = -1;"), (Warned{0, {"select(): domain error"}}));
}

TEST(CalProgram, RadianceArithmeticWarnsAndGivesZero) {
  EXPECT_EQ(warningsOf("v = 1 / x; x = 0;"), (Warned{0, {"Division by zero"}}));
  EXPECT_EQ(warningsOf("v = x ^ .5; x = -1;"), (Warned{0, {"Illegal power"}}));
  EXPECT_EQ(warningsOf("v = sqrt(x); x = -1;"), (Warned{0, {"sqrt(): domain error"}}));
  EXPECT_EQ(warningsOf("v = log(x); x = 0;"), (Warned{0, {"log(): range error"}}));
  EXPECT_EQ(warningsOf("v = exp(x); x = 1000;"), (Warned{0, {"exp(): range error"}}));
  // An error inside a library function's arguments makes it fail too, as
  // Radiance's cal_errno does (values and warnings from real rcalc).
  EXPECT_EQ(warningsOf("v = if(1, sqrt(x), 2); x = -1;"),
            (Warned{0, {"sqrt(): domain error", "if(): domain error"}}));
  EXPECT_EQ(warningsOf("v = sqrt(4 + 1/x) + 1/x + sqrt(4); x = 0;"),
            (Warned{2, {"Division by zero", "sqrt(): range error", "Division by zero"}}));
  EXPECT_EQ(warningsOf("v = (1/x)^2; x = 0;"), (Warned{0, {"Division by zero", "Illegal power"}}));
  EXPECT_EQ(warningsOf("v = 1e300 * x; x = 1e300;"), (Warned{INFINITY, {}}));  // products are not checked
  // On numbers alone it is an error when the program is built (Radiance's
  // "bad constant expression"), unless constants are lenient (rcalc -n).
  EXPECT_EQ(errorOf("v = sqrt(-1);"), "f.cal:1:5: bad constant expression");
  EXPECT_EQ(errorOf("v = x / 0;"), "f.cal:1:7: divide by zero constant");
  EXPECT_EQ(errorOf("k : log(0);"), "f.cal:1:5: bad constant expression");
  EXPECT_EQ(errorOf("v = select(5, 1, 2);"), "f.cal:1:5: bad constant expression");
  EXPECT_EQ(valueOf("v = if(-1, 2, select(1, 3));"), 3);  // folded
}

TEST(CalProgram, RadianceSimplifications) {
  // Sums and products in definitions are flattened and their numbers
  // combined (epflatten): x/7*7 is x*1; sums start from 0 (-0 + -0 is 0).
  EXPECT_EQ(valueOf("v = x/7*7 - x; x = 3;"), 0);
  EXPECT_TRUE(std::isnan(valueOf("v = x*1e300*1e300; x = 0;")));
  EXPECT_FALSE(std::signbit(valueOf("v = -x + -x; x = 0;")));
  EXPECT_EQ(valueOf("v = x - 3 + 1; x = 0;"), -2);
  // x*0, 0/x, 0^x, x^0 and 1^x need not evaluate x (calexpr.c).
  EXPECT_EQ(valueOf("v = y * 0 + 0 / y + 0 ^ y + y ^ 0 + 1 ^ y; y = sqrt(-1 + z); z = 0;"), 2);
  EXPECT_EQ(valueOf("v = y / 4; y = 3;"), 0.75);
}

TEST(CalProgram, RandIsDeterministicAndInTheUnitInterval) {
  const Program p = compileOne("r(x) = rand(x);");
  Context c(p);
  const FunctionId r = p.function("r");
  double previous = -1;
  for (int i = 0; i < 100; ++i) {
    const double x = i * 0.37;
    const double a = call(p, c, r, std::vector<double>{x});
    EXPECT_GE(a, 0);
    EXPECT_LT(a, 1);
    EXPECT_EQ(a, call(p, c, r, std::vector<double>{x}));
    EXPECT_NE(a, previous);
    previous = a;
  }
  EXPECT_EQ(call(p, c, r, std::vector<double>{0.0}), call(p, c, r, std::vector<double>{-0.0}));
}

TEST(CalProgram, UserFunctionsAndArg) {
  EXPECT_EQ(valueOf("f(a, b) = a - b; v = f(5, 2);"), 3);
  EXPECT_EQ(valueOf("f() = 4; v = f();"), 4);
  EXPECT_EQ(valueOf("x = 1; f(x) = x * 2; v = f(3) + x;"), 7);  // a parameter hides x
  // arg(n) is the host's real arguments, inside a function too (func.c).
  const Program p = compileOne("f(a, b) = a * b + arg(0) + if(arg(0) - 1.5, arg(2), 0);");
  Context c(p);
  EXPECT_EQ(call(p, c, p.function("f"), std::vector<double>{3, 4}), 12);
  c.setArguments(std::vector<double>{7, 8});
  EXPECT_EQ(call(p, c, p.function("f"), std::vector<double>{3, 4}), 22);
  EXPECT_EQ(p.parameterCount(p.function("f")), 2);
  EXPECT_THROW(call(p, c, p.function("f"), std::vector<double>{3}), std::invalid_argument);
  EXPECT_THROW(p.variable("f"), std::out_of_range);
  EXPECT_EQ(errorOf("v = arg(2);", "v"), "f.cal:1:5: missing real argument 2");
}

TEST(CalProgram, FunctionsPassedAsArguments) {
  // The reference manual's example: functions may be passed and recursive.
  const Program p = compileOne(
      "func(x) = 5 + 2 * x;\n"
      "rfunc(f, x) = if(x, f(x), f(-x) * rfunc(f, x + 1));\n"
      "twice(f, x) = f(f(x)); pass(g, x) = twice(g, x);\n"
      "a = rfunc(func, 1); b = rfunc(func, -1); c = pass(sqrt, 16); d = twice(func, 1);\n"
      "e = rfunc(floor, 2.5); h(f, y, x) = f(y, x); k = h(atan2, 1, 1);");
  Context c(p);
  EXPECT_EQ(evaluate(p, c, p.variable("a")), 7);
  EXPECT_EQ(evaluate(p, c, p.variable("b")), 7 * 5 * 7);  // f(1) * f(0) * rfunc(f, 1)
  EXPECT_EQ(evaluate(p, c, p.variable("c")), 2);
  EXPECT_EQ(evaluate(p, c, p.variable("d")), 19);
  EXPECT_EQ(evaluate(p, c, p.variable("e")), 2);
  EXPECT_DOUBLE_EQ(evaluate(p, c, p.variable("k")), M_PI / 4);
  EXPECT_THROW(call(p, c, p.function("twice"), std::vector<double>{1, 2}), std::invalid_argument);

  const std::string twice = "twice(f, x) = f(f(x)); g(a, b) = a; ";
  EXPECT_EQ(errorOf(twice + "v = twice(g, 1);"),
            "f.cal:1:47: 'twice' takes a function of 1 argument here, and 'g' is not one");
  EXPECT_EQ(errorOf(twice + "v = twice(2, 1);"),
            "f.cal:1:47: 'twice' takes a function of 1 argument here; give its name");
  EXPECT_EQ(errorOf(twice + "v = twice(if, 1);"),
            "f.cal:1:47: 'if' cannot be passed as a function");
  EXPECT_EQ(errorOf(twice + "v = twice(atan2, 1);"),
            "f.cal:1:47: 'twice' takes a function of 1 argument here, and 'atan2' is not one");
  EXPECT_EQ(errorOf(twice + "v = twice(nothing, 1);"), "f.cal:1:47: undefined function 'nothing'");
  EXPECT_EQ(errorOf("g(f) = f(1) + f(1, 2);"),
            "f.cal:1:15: function parameter 'f' is called with 1 and with 2 arguments");
  EXPECT_EQ(errorOf("g(f) = f(1) + f;"), "f.cal:1:15: function parameter 'f' needs its arguments");
}

TEST(CalProgram, ArgumentsAreEvaluatedWhenFirstUsed) {
  // An unused argument is never evaluated (this one would be out of range).
  EXPECT_EQ(valueOf("f(a, b) = a; v = f(1, arg(2));"), 1);
  EXPECT_EQ(valueOf("g(x, y) = if(x, y, 0); h(n) = g(n, 1 + h(n - 1)); v = h(3);"), 3);
  // One used several times has one value.
  EXPECT_EQ(valueOf("f(a) = a + a + a; v = f(2 * 3);"), 18);
}

TEST(CalProgram, HostVariablesAndArgumentsStartNewEpochs) {
  const Program p = compileOne("d2 = Dx*Dx + Dy*Dy; n = arg(0); a1 = arg(1);", {"Dx", "Dy"});
  Context c(p);
  c.set(p.host("Dx"), 3);
  c.set(p.host("Dy"), 4);
  EXPECT_EQ(evaluate(p, c, p.variable("d2")), 25);
  c.set(p.host("Dx"), 0);
  EXPECT_EQ(evaluate(p, c, p.variable("d2")), 16);
  EXPECT_EQ(evaluate(p, c, p.variable("n")), 0);
  c.setArguments(std::vector<double>{7, 8});
  EXPECT_EQ(evaluate(p, c, p.variable("n")), 2);
  EXPECT_EQ(evaluate(p, c, p.variable("a1")), 7);
  EXPECT_EQ(c.get(p.host("Dy")), 4);
}

TEST(CalProgram, PureOperationsOnNumbersAreFolded) {
  const Program p = compileOne("v = sin(PI / 4) * 2 + rand(3) - rand(3) + x; x = 1;");
  const Program::Node& root = p.nodes()[p.definitions()[p.variable("v").index].body];
  // (folded number) + x, fused into one node holding the number.
  EXPECT_EQ(root.op, Program::Op::add_number);
  EXPECT_DOUBLE_EQ(root.value, std::sqrt(2.0));
  EXPECT_EQ(p.nodes()[p.kids()[root.first]].op, Program::Op::variable);
  Context c(p);
  EXPECT_DOUBLE_EQ(evaluate(p, c, p.variable("v")), std::sqrt(2.0) + 1);
}

TEST(CalProgram, HostVariablesAcrossFiles) {
  // rayinit.cal-like names used from a second file; a host call sees arg(0).
  const std::vector<Source> sources{{"a.cal", "dot(x, y, z) = x * Dx + y * Dy + z * Dz;"},
                                    {"b.cal", "v = dot(0, 0, 1); n(a, b, c) = arg(0) + arg(3) + c;"}};
  const std::vector<std::string> hosts{"Dx", "Dy", "Dz"};
  const Program p = Program::compile(sources, hosts);
  Context c(p);
  c.set(p.host("Dz"), -0.5);
  EXPECT_EQ(evaluate(p, c, p.variable("v")), -0.5);
  c.setArguments(std::vector<double>{1, 2, 3, 4});
  EXPECT_EQ(call(p, c, p.function("n"), std::vector<double>{1, 2, 7}), 14);
  EXPECT_THROW(p.host("Px"), std::out_of_range);
}

TEST(CalProgram, ConstantFunctionsOfNumbersAreFolded) {
  const Program p = compileOne("cf(x) : x * 2; v = cf(cf(3)) + cf(y); y = 1; h(x) : x + Px;", {"Px"});
  const Program::Node& root = p.nodes()[p.definitions()[p.variable("v").index].body];
  EXPECT_EQ(root.op, Program::Op::add_number);  // cf(cf(3)) is the number 12
  EXPECT_EQ(root.value, 12);
  EXPECT_EQ(p.nodes()[p.kids()[root.first]].op, Program::Op::call);
  Context c(p);
  EXPECT_EQ(evaluate(p, c, p.variable("v")), 14);
  const Program q = compileOne("h(x) : x + Px; v = h(1);", {"Px"});  // reads the host: not folded
  Context d(q);
  d.set(q.host("Px"), 2);
  EXPECT_EQ(evaluate(q, d, q.variable("v")), 3);
}

TEST(CalProgram, ConstantsAreComputedOnce) {
  const Program p = compileOne("k : sqrt(PI / 2); k2 : k * 2; cf(x) : 10 * x; v = cf(k2);");
  Context c(p);
  EXPECT_DOUBLE_EQ(evaluate(p, c, p.variable("k")), std::sqrt(M_PI / 2));
  EXPECT_DOUBLE_EQ(evaluate(p, c, p.variable("v")), 20 * std::sqrt(M_PI / 2));
  EXPECT_DOUBLE_EQ(p.constantValues()[p.variable("k2").index], 2 * std::sqrt(M_PI / 2));
}

TEST(CalProgram, LaterDefinitionsReplaceEarlierOnesAcrossFiles) {
  const std::vector<Source> sources{{"a.cal", "x = 1; f(t) = t; v = x + f(10);"},
                                    {"b.cal", "x = 2; f(t) = -t;"}};
  const Program p = Program::compile(sources);
  Context c(p);
  EXPECT_EQ(evaluate(p, c, p.variable("v")), -8);
  // Constants too, as Radiance allows.
  const Program q = Program::compile(std::vector<Source>{{"a.cal", "k : 1; v = k;"}, {"b.cal", "k : 2;"}});
  Context d(q);
  EXPECT_EQ(evaluate(q, d, q.variable("v")), 2);
  // A built-in may be redefined (icalc(1): "unless sin() or PI were redefined").
  EXPECT_EQ(valueOf("sin(x) = 2 * x; PI = 3; v = sin(PI);"), 6);
}

TEST(CalProgram, CompileErrorsNameTheUse) {
  EXPECT_EQ(errorOf("v = y + 1;"), "f.cal:1:5: undefined variable 'y'");
  EXPECT_EQ(errorOf("v = g(1);"), "f.cal:1:5: undefined function 'g'");
  EXPECT_EQ(errorOf("f(a) = a;\nv = f(1, 2);"),
            "f.cal:2:5: 'f' takes 1 argument, given 2 (defined at f.cal:1:1)");
  EXPECT_EQ(errorOf("v = sin(1, 2);"), "f.cal:1:5: 'sin' takes 1 argument, given 2");
  EXPECT_EQ(errorOf("v = if(1, 2);"), "f.cal:1:5: 'if' takes 3 arguments, given 2");
  EXPECT_EQ(errorOf("v = select();"), "f.cal:1:5: 'select' takes at least 1 argument, given 0");
  EXPECT_EQ(errorOf("v = atan2(1);"), "f.cal:1:5: 'atan2' takes 2 arguments, given 1");
  EXPECT_EQ(errorOf("f(a) = a; v = f;"), "f.cal:1:15: 'f' is a function and needs its arguments");
  EXPECT_EQ(errorOf("v = sqrt;"), "f.cal:1:5: 'sqrt' is a function and needs its arguments");
  EXPECT_EQ(errorOf("x = 1; v = x(2);"), "f.cal:1:12: 'x' is a variable, not a function");
  EXPECT_EQ(errorOf("v = PI(2);"), "f.cal:1:5: 'PI' is a variable, not a function");
  EXPECT_EQ(errorOf("v = Dx(2);", "", {"Dx"}), "f.cal:1:5: 'Dx' is a variable, not a function");
  EXPECT_EQ(errorOf("Dx = 1;", "", {"Dx"}),
            "f.cal:1:1: 'Dx' is supplied by the host and cannot be defined");
  EXPECT_EQ(errorOf("k : Dx + 1;", "", {"Dx"}),
            "f.cal:1:1: constant 'k' depends on a value the host supplies (at f.cal:1:5)");
  EXPECT_EQ(errorOf("y = arg(1); k : 2 * y;"),
            "f.cal:1:13: constant 'k' depends on a value the host supplies (at f.cal:1:5)");
  EXPECT_EQ(errorOf(std::vector<Source>{{"a.cal", "a = 1"}, {"b.cal", "b = (2"}}),
            "b.cal:1:7: ')' expected");
}

TEST(CalProgram, RecursionThatCannotEndIsACompileError) {
  EXPECT_EQ(errorOf("a = a + 1;"),
            "f.cal:1:5: 'a' calls itself outside any if() or select(), so it never ends: a -> a");
  EXPECT_EQ(errorOf("a = b;\nb = 2 * c;\nc = a;"),
            "f.cal:3:5: 'a' calls itself outside any if() or select(), so it never ends: a -> b -> c -> a");
  EXPECT_EQ(errorOf("f(x) = f(x - 1);"),
            "f.cal:1:8: 'f' calls itself outside any if() or select(), so it never ends: f -> f");
  EXPECT_EQ(errorOf("f(x) = if(f(x), 1, 2);"),
            "f.cal:1:11: 'f' calls itself outside any if() or select(), so it never ends: f -> f");
  EXPECT_EQ(errorOf("f(x) = sqrt(f(x));"),
            "f.cal:1:13: 'f' calls itself outside any if() or select(), so it never ends: f -> f");
  // Inside a branch, or an argument the callee may not use, it may end.
  EXPECT_EQ(errorOf("g(x, y) = if(x, y, 0); h(n) = g(n, h(n - 1));"), "");
  EXPECT_EQ(errorOf("f(x) = if(x, f(x - 1), 0); g(n) = select(n, 1, g(n - 1));"), "");
}

TEST(CalProgram, RuntimeRecursionIsBounded) {
  const Program p = compileOne("f(x) = if(x, f(x + 1), 0); v = f(1);");
  Context c(p);
  try {
    evaluate(p, c, p.variable("v"));
    FAIL() << "no error";
  } catch (const CalError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.reason().find("nested deeper than 10000 levels"), std::string::npos) << e.what();
  }
  // The context is usable again afterwards.
  const Program q = compileOne("fact(n) = if(n - .5, n * fact(n - 1), 1); v = fact(10);");
  Context d(q, 20);
  EXPECT_THROW(evaluate(q, d, q.variable("v")), CalError);
  Context e(q);
  EXPECT_EQ(evaluate(q, e, q.variable("v")), 3628800);
  EXPECT_EQ(evaluate(q, e, q.variable("v")), 3628800);
}

TEST(CalProgram, ContextOfAnotherProgramIsRejected) {
  const Program p = compileOne("v = 1;");
  const Program q = compileOne("v = 2;");
  Context c(q);
  EXPECT_THROW(evaluate(p, c, p.variable("v")), std::invalid_argument);
}

TEST(CalProgram, TwoThreadsShareOneProgram) {
  const Program p = compileOne(
      "s(n) = if(n - .5, sin(n * Px) + s(n - 1), 0); v = s(50) + rand(Px) + select(2, 1, Px);",
      {"Px"});
  const VariableId v = p.variable("v");
  const HostId px = p.host("Px");
  auto run = [&](std::vector<double>& out) {
    Context c(p);
    for (int i = 0; i < 2000; ++i) {
      c.set(px, i * 0.001);
      out.push_back(evaluate(p, c, v));
    }
  };
  std::vector<double> a;
  std::vector<double> b;
  std::thread ta(run, std::ref(a));
  std::thread tb(run, std::ref(b));
  ta.join();
  tb.join();
  std::vector<double> serial;
  run(serial);
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

}  // namespace
}  // namespace cal
