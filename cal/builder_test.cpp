#include "cal/builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cal/error.h"
#include "cal/library.h"
#include "cal/program.h"

namespace cal {
namespace {

// The message of the CalError building throws ("" if none).
std::string buildError(ProgramBuilder builder) {
  try {
    (void)std::move(builder).build();
  } catch (const CalError& e) {
    return e.what();
  }
  return "";
}

TEST(CalBuilder, ContextForFile) {
  EXPECT_EQ(contextForFile("skybright.cal"), "skybright");
  EXPECT_EQ(contextForFile("wood.CAL"), "wood");
  EXPECT_EQ(contextForFile("."), "");
  EXPECT_EQ(contextForFile("lib/x.cal"), "lib/x");
  EXPECT_EQ(contextForFile(".cal"), ".cal");
}

TEST(CalBuilder, EachFileDefinesInItsContextAndSeesTheGlobalOnes) {
  ProgramBuilder b;
  const HostId dx = b.addHostVariable("Dx");
  b.addSource({"rayinit.cal", "sq(x) : x * x; k = 10; PI : 3.14159265358979323846;", ""});
  b.addSource({"a.cal", "k = 1; v = sq(Dx) + k;", "a"});
  b.addSource({"b.cal", "k = 2; v = k + k`; w = `k;", "b"});
  const ExpressionId va = b.addExpression("v + 100", "a", "scene.rad:1: brightfunc 'x'");
  const ExpressionId vb = b.addExpression("v", "b", "scene.rad:2: brightfunc 'y'");
  const ExpressionId g = b.addExpression("k + PI", "", "scene.rad:3: brightfunc 'z'");
  const ExpressionId w = b.addExpression("w", "b", "here");
  const Program p = std::move(b).build();
  Context c(p);
  const std::vector<double> hosts{3};
  c.setHosts(hosts);
  EXPECT_EQ(evaluate(p, c, va), 9 + 1 + 100);
  EXPECT_EQ(evaluate(p, c, vb), 2 + 10);
  EXPECT_DOUBLE_EQ(evaluate(p, c, g), 10 + M_PI);
  EXPECT_EQ(evaluate(p, c, w), 2);
  EXPECT_EQ(c.get(dx), 3);
  EXPECT_TRUE(p.hasVariable("k`a"));
  EXPECT_TRUE(p.hasVariable("v`b"));
  EXPECT_EQ(p.where(va), "scene.rad:1: brightfunc 'x'");
  EXPECT_THROW(c.setHosts(std::vector<double>{1, 2}), std::invalid_argument);
}

TEST(CalBuilder, NestedContextsAndEmbeddedMarks) {
  ProgramBuilder b;
  b.addSource({"g.cal", "x = 1; h`P. = 5;", ""});
  b.addSource({"o.cal", "x = 2;", "outer"});
  b.addSource({"i.cal", "y = x + h`P.; x` = 7;", "inner`outer"});
  const ExpressionId y = b.addExpression("y", "inner`outer", "w");
  const ExpressionId gx = b.addExpression("x", "", "w");
  const Program p = std::move(b).build();
  Context c(p);
  // y`inner`outer sees x`outer first (x` redefined the global x).
  EXPECT_EQ(evaluate(p, c, y), 7);
  EXPECT_EQ(evaluate(p, c, gx), 7);
}

TEST(CalBuilder, AFileIsLoadedOncePerContext) {
  ProgramBuilder b;
  b.addSource({"f.cal", "n = 1;", "f"});
  b.addSource({"f.cal", "n = 2;", "f"});  // the same file again: skipped
  b.addSource({"f.cal", "n = 3;", "g"});
  const ExpressionId f = b.addExpression("n", "f", "w");
  const ExpressionId g = b.addExpression("n", "g", "w");
  const Program p = std::move(b).build();
  Context c(p);
  EXPECT_EQ(evaluate(p, c, f), 1);
  EXPECT_EQ(evaluate(p, c, g), 3);
}

TEST(CalBuilder, FunctionReferences) {
  ProgramBuilder b;
  b.addSource({"rayinit.cal", "red(r, g, b) : max(r, 0); noop(v) : v;", ""});
  b.addSource({"pic.cal", "u(x, y) = x * 2 + y; red(r, g, b) = g;", "pic"});
  const FunctionRef u = b.addFunctionReference("u", "pic", 2, "colorpict 'p'");
  const FunctionRef red_local = b.addFunctionReference("red", "pic", 3, "colorpict 'p'");
  const FunctionRef red_global = b.addFunctionReference("red", "", 3, "colorpict 'q'");
  const FunctionRef s = b.addFunctionReference("sqrt", "pic", 1, "colorpict 'q'");
  const FunctionRef sel = b.addFunctionReference("select", "", 3, "w");
  const Program p = std::move(b).build();
  Context c(p);
  EXPECT_EQ(call(p, c, u, std::vector<double>{3, 1}), 7);
  EXPECT_EQ(call(p, c, red_local, std::vector<double>{-1, 5, 6}), 5);
  EXPECT_EQ(call(p, c, red_global, std::vector<double>{-1, 5, 6}), 0);
  EXPECT_EQ(call(p, c, s, std::vector<double>{16}), 4);
  EXPECT_EQ(call(p, c, sel, std::vector<double>{2, 5, 6}), 6);
  EXPECT_THROW(call(p, c, u, std::vector<double>{3}), std::invalid_argument);

  const auto ref_error = [](const std::string& name, int arity) {
    ProgramBuilder e;
    e.addSource({"f.cal", "f(x) = x; v = 1;", "f"});
    e.addFunctionReference(name, "f", arity, "room.rad:4: colorpict 'c'");
    return buildError(std::move(e));
  };
  EXPECT_EQ(ref_error("f", 2), "room.rad:4: colorpict 'c': 'f' takes 1 argument, not 2 arguments");
  EXPECT_EQ(ref_error("v", 1), "room.rad:4: colorpict 'c': 'v' is a variable, not a function");
  EXPECT_EQ(ref_error("nothing", 1), "room.rad:4: colorpict 'c': undefined function 'nothing'");
  EXPECT_EQ(ref_error("atan2", 1), "room.rad:4: colorpict 'c': 'atan2' takes 2 arguments, not 1 argument");
}

// Radiance's funvalue(): a material's brdf is given the light's direction and
// solid angle, and a function of fewer parameters takes the first values.
TEST(CalBuilder, FunctionReferencesMayTakeFewerValues) {
  ProgramBuilder b;
  b.addSource({"m.cal", "three(x, y, z) = x + 10 * y + 100 * z; four(x, y, z, w) = w; k() = 7;", "m"});
  const FunctionRef three = b.addFunctionReference("three", "m", 4, "plasfunc 'p'", true);
  const FunctionRef four = b.addFunctionReference("four", "m", 4, "plasfunc 'p'", true);
  const FunctionRef k = b.addFunctionReference("k", "m", 4, "plasfunc 'p'", true);
  const FunctionRef root = b.addFunctionReference("sqrt", "m", 4, "plasfunc 'p'", true);
  const Program p = std::move(b).build();
  Context c(p);
  const std::vector<double> given{1, 2, 3, 4};
  EXPECT_EQ(call(p, c, three, given), 321);
  EXPECT_EQ(call(p, c, four, given), 4);
  EXPECT_EQ(call(p, c, k, given), 7);
  EXPECT_EQ(call(p, c, root, std::vector<double>{16, 2, 3, 4}), 4);
  EXPECT_THROW(call(p, c, three, std::vector<double>{1, 2, 3}), std::invalid_argument);

  // More parameters than values is still an error when the scene is loaded.
  ProgramBuilder e;
  e.addSource({"m.cal", "five(a, b, c, d, e) = e;", "m"});
  e.addFunctionReference("five", "m", 4, "room.rad:2: plasfunc 'p'", true);
  EXPECT_EQ(buildError(std::move(e)), "room.rad:2: plasfunc 'p': 'five' takes 5 arguments, not 4 arguments");
}

TEST(CalBuilder, HostFunctions) {
  ProgramBuilder b;
  const HostId px = b.addHostVariable("Px");
  const HostFunctionId corr = b.addHostFunction("source_corr", 2);
  const HostFunctionId any = b.addHostFunction("sum", -1);
  const ExpressionId e = b.addExpression("source_corr(Px, 3) + sum(1, 2, 3, 4, 5, 6, 7, 8, 9, 10)", "", "w");
  const ExpressionId bad = b.addExpression("source_corr(Px, 0)", "", "w");
  const Program p = std::move(b).build();
  Context c(p);
  const auto multiply = [](const void* data, std::span<const double> a) {
    return a[0] * a[1] * *static_cast<const double*>(data);
  };
  const auto sum = [](const void*, std::span<const double> a) {
    double s = 0;
    for (const double x : a) s += x;
    return s;
  };
  const double scale = 2;
  EXPECT_THROW(evaluate(p, c, e), CalError);  // not supplied yet
  c.setHostFunction(corr, {&scale, multiply});
  c.setHostFunction(any, {nullptr, sum});
  c.set(px, 5);
  EXPECT_EQ(evaluate(p, c, e), 30 + 55);
  std::vector<std::string> warnings;
  c.setWarnings({&warnings, [](const void* data, std::string_view m) {
                   static_cast<std::vector<std::string>*>(const_cast<void*>(data))->emplace_back(m);
                 }});
  const auto infinite = [](const void*, std::span<const double>) -> double { return INFINITY; };
  c.setHostFunction(corr, {nullptr, infinite});
  EXPECT_EQ(evaluate(p, c, bad), 0);
  EXPECT_EQ(warnings, std::vector<std::string>{"source_corr(): range error"});

  ProgramBuilder wrong;
  wrong.addHostFunction("source_corr", 2);
  wrong.addExpression("source_corr(1)", "", "obj");
  EXPECT_EQ(buildError(std::move(wrong)), "obj: column 1: 'source_corr' takes 2 arguments, given 1");
}

TEST(CalBuilder, ErrorsNameTheUserAndUnusedDefinitionsAreNotChecked) {
  const auto error = [](const std::string& text, const std::string& expression) {
    ProgramBuilder b;
    b.addHostVariable("Dx");
    b.addSource({"sky.cal", text, "sky"});
    b.addExpression(expression, "sky", "room.rad:12: brightfunc 'skyfunc'");
    return buildError(std::move(b));
  };
  // Nothing uses 'broken': it may name what does not exist (rayinit.cal in
  // rcalc names arg() and the ray variables).
  EXPECT_EQ(error("broken = nothing + f(1, 2); v = Dx * 2;", "v"), "");
  EXPECT_EQ(error("a = b + 1;\nv = a * 2;", "v + 1"),
            "room.rad:12: brightfunc 'skyfunc': sky.cal:1:5: undefined variable 'b'");
  EXPECT_EQ(error("f(x) = x;\nv = f(1, 2);", "v"),
            "room.rad:12: brightfunc 'skyfunc': sky.cal:2:5: 'f' takes 1 argument, given 2 (defined at "
            "sky.cal:1:1)");
  EXPECT_EQ(error("v = 1;", "v + w"), "room.rad:12: brightfunc 'skyfunc': column 5: undefined variable 'w'");
  EXPECT_EQ(error("v = 1;", "v + (2"), "room.rad:12: brightfunc 'skyfunc': column 7: ')' expected");
  EXPECT_EQ(error("v = (1;", "v"), "sky.cal:1:7: ')' expected");
  EXPECT_EQ(error("k : Dx; v = k;", "v"),
            "room.rad:12: brightfunc 'skyfunc': sky.cal:1:1: constant 'k`sky' depends on a value the host supplies "
            "(at sky.cal:1:5)");
  EXPECT_EQ(error("a = a + 1;", "a"),
            "room.rad:12: brightfunc 'skyfunc': sky.cal:1:5: 'a`sky' calls itself outside any if() or select(), so "
            "it never ends: a`sky -> a`sky");
  EXPECT_EQ(error("v = 1;", "$1"), "room.rad:12: brightfunc 'skyfunc': column 1: input columns ($N) are not "
                                   "available here");
  // A local definition may hide a host variable; a global one may not.
  EXPECT_EQ(error("Dx = 2; v = Dx;", "v"), "");
  ProgramBuilder g;
  g.addHostVariable("Dx");
  g.addSource({"g.cal", "Dx = 2;", ""});
  EXPECT_EQ(buildError(std::move(g)), "g.cal:1:1: 'Dx' is supplied by the host and cannot be defined");
}

TEST(CalBuilder, ChannelsOutputsAndOptionalVariables) {
  ProgramBuilder b;
  b.allowChannels();
  b.addSource({"-e", "$3 = $1 * 2; $1 = in(0) + cond; cond = $2 - 1; $3 = $1 + 1;", ""});
  b.addHostFunction("in", 1);
  const ExpressionId cond = b.addVariableIfDefined("cond", "cond");
  const ExpressionId none = b.addVariableIfDefined("nothing", "nothing");
  const Program p = std::move(b).build();
  EXPECT_TRUE(p.present(cond));
  EXPECT_FALSE(p.present(none));
  ASSERT_EQ(p.outputs().size(), 2u);
  EXPECT_EQ(p.outputs()[0].channel, 1);
  EXPECT_EQ(p.outputs()[1].channel, 3);
  Context c(p);
  const std::vector<double> columns{10, 4};
  c.setChannels({&columns, [](const void* data, int n) {
                   const auto& v = *static_cast<const std::vector<double>*>(data);
                   return n <= static_cast<int>(v.size()) ? v[n - 1] : 0.0;
                 }});
  c.setHostFunction(p.hostFunction("in"), {nullptr, [](const void*, std::span<const double>) { return 2.0; }});
  EXPECT_EQ(evaluate(p, c, cond), 3);
  EXPECT_EQ(evaluate(p, c, p.outputs()[0].expression), 5);
  EXPECT_EQ(evaluate(p, c, p.outputs()[1].expression), 11);  // the later $3 replaces the earlier
}

TEST(CalBuilder, RadianceRandAndNoiseValues) {
  // Values printed by Radiance 6 (rcalc -n -e '$1=rand(5)'; rtrace on a
  // brightfunc for the noise functions, see tests/data/cal/README.md).
  EXPECT_NEAR(radianceRand(5), 0.19194096, 5e-9);
  ProgramBuilder b;
  const ExpressionId n = b.addExpression("noise3(.1, .2, .3)", "", "w");
  const Program p = std::move(b).build();
  Context c(p);
  const double v = evaluate(p, c, n);
  EXPECT_GE(v, -1);
  EXPECT_LE(v, 1);
}

}  // namespace
}  // namespace cal
