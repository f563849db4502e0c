#include "cal/syntax.h"

#include <gtest/gtest.h>

#include <string>

#include "cal/error.h"

namespace cal {
namespace {

// The message of the CalError a text's parse throws ("" if none).
std::string parseError(const std::string& text) {
  try {
    parseDefinitions(text, "f.cal");
  } catch (const CalError& e) {
    return e.what();
  }
  return "";
}

TEST(CalSyntax, DefinitionKinds) {
  const auto defs = parseDefinitions("a = 1; b : 2; f(x, y) = x; g(z) : z;", "f.cal");
  ASSERT_EQ(defs.size(), 4u);
  EXPECT_FALSE(defs[0].is_function);
  EXPECT_FALSE(defs[0].is_constant);
  EXPECT_TRUE(defs[1].is_constant);
  EXPECT_TRUE(defs[2].is_function);
  EXPECT_EQ(defs[2].params, (std::vector<std::string>{"x", "y"}));
  EXPECT_TRUE(defs[3].is_function);
  EXPECT_TRUE(defs[3].is_constant);
  EXPECT_EQ(defs[2].pos.line, 1);
  EXPECT_EQ(defs[2].pos.column, 15);
}

TEST(CalSyntax, NumbersInRadianceForms) {
  const auto defs = parseDefinitions("a=1; b=.5; c=1e-3; d=2.5E+2; e=3.;", "f.cal");
  ASSERT_EQ(defs.size(), 5u);
  EXPECT_EQ(defs[0].body.value, 1);
  EXPECT_EQ(defs[1].body.value, .5);
  EXPECT_EQ(defs[2].body.value, 1e-3);
  EXPECT_EQ(defs[3].body.value, 250);
  EXPECT_EQ(defs[4].body.value, 3);
  EXPECT_EQ(parseDefinitions("a = 1e-999; b = 2E-400;", "f.cal")[1].body.value, 0);
}

TEST(CalSyntax, NamesWithDigitsUnderscoresAndPeriods) {
  const auto defs = parseDefinitions("_a.b2 = x.y_3;", "f.cal");
  ASSERT_EQ(defs.size(), 1u);
  EXPECT_EQ(defs[0].name, "_a.b2");
  EXPECT_EQ(defs[0].body.kind, Expr::Kind::name);
  EXPECT_EQ(defs[0].body.name, "x.y_3");
}

TEST(CalSyntax, ContextMarksColumnsAndOutputs) {
  const auto defs = parseDefinitions("`a = b` + c`P.; $2 = $1 * 2;", "f.cal");
  ASSERT_EQ(defs.size(), 2u);
  EXPECT_EQ(defs[0].name, "`a");
  EXPECT_EQ(defs[0].body.operands[0].name, "b`");
  EXPECT_EQ(defs[0].body.operands[1].name, "c`P.");
  EXPECT_EQ(defs[1].channel, 2);
  EXPECT_EQ(defs[1].body.operands[0].kind, Expr::Kind::channel);
  EXPECT_EQ(defs[1].body.operands[0].value, 1);
  const Expr e = parseExpression("Dx * 2", "x");
  EXPECT_EQ(e.kind, Expr::Kind::binary);
  try {
    parseExpression("Dx 2", "x");
    FAIL();
  } catch (const CalError& error) {
    EXPECT_EQ(error.reason(), "unexpected text after the expression");
    EXPECT_EQ(error.column(), 4);
  }
}

TEST(CalSyntax, NestedCommentsEmptyStatementsAndOptionalLastSemicolon) {
  const auto defs = parseDefinitions("{ outer { inner } still } ;; a = 1 {c} ; b = 2", "f.cal");
  ASSERT_EQ(defs.size(), 2u);
  EXPECT_EQ(defs[1].name, "b");
  EXPECT_TRUE(parseDefinitions("", "f.cal").empty());
  EXPECT_TRUE(parseDefinitions("{ only a comment }", "f.cal").empty());
}

TEST(CalSyntax, PowerIsRightAssociativeAndTakesTheSignedOperand) {
  // 2^3^2 = 2^(3^2); -2^2 = (-2)^2 with the sign folded into the number.
  const auto defs = parseDefinitions("a = 2^3^2; b = -2^2; c = -x^2; d = 1-2-3;", "f.cal");
  const Expr& a = defs[0].body;
  ASSERT_EQ(a.kind, Expr::Kind::binary);
  EXPECT_EQ(a.operands[0].value, 2);
  EXPECT_EQ(a.operands[1].kind, Expr::Kind::binary);
  const Expr& b = defs[1].body;
  EXPECT_EQ(b.operands[0].value, -2);
  const Expr& c = defs[2].body;
  EXPECT_EQ(c.op, '^');
  EXPECT_EQ(c.operands[0].kind, Expr::Kind::negate);
  const Expr& d = defs[3].body;
  EXPECT_EQ(d.op, '-');
  EXPECT_EQ(d.operands[0].kind, Expr::Kind::binary);
  EXPECT_EQ(d.operands[1].value, 3);
}

TEST(CalSyntax, ErrorsNameTheirPlace) {
  EXPECT_EQ(parseError("a = 1 +;"), "f.cal:1:8: unexpected ';' in an expression");
  EXPECT_EQ(parseError("a = (1;"), "f.cal:1:7: ')' expected");
  EXPECT_EQ(parseError("a = f(1;"), "f.cal:1:8: ')' expected after the arguments of 'f'");
  EXPECT_EQ(parseError("a = 1\nb = 2;"), "f.cal:2:1: ';' expected after a definition");
  EXPECT_EQ(parseError("  { open { nested }\n"), "f.cal:1:3: comment not closed (missing '}')");
  EXPECT_EQ(parseError("a = 1; }"), "f.cal:1:8: '}' outside a comment");
  EXPECT_EQ(parseError("a = 1e+;"), "f.cal:1:5: exponent without digits in number");
  EXPECT_EQ(parseError("a = 1e999;"), "f.cal:1:5: number out of range");
  EXPECT_EQ(parseError("a = b # c;"), "f.cal:1:7: unexpected character '#'");
  EXPECT_EQ(parseError("a = $;"), "f.cal:1:5: a column number must follow '$'");
  EXPECT_EQ(parseError("a = $0;"), "f.cal:1:5: column number out of range");
  EXPECT_EQ(parseError("$1 : 2;"), "f.cal:1:4: '=' expected after an output column");
  EXPECT_EQ(parseError("f(a`b) = 1;"), "f.cal:1:3: a parameter name cannot have a context mark (`)");
  EXPECT_EQ(parseError("a = --b;"), "f.cal:1:6: unexpected '-' in an expression");
  EXPECT_EQ(parseError("a < b;"), "f.cal:1:3: unexpected character '<'");
  EXPECT_EQ(parseError("a;"), "f.cal:1:2: '=' or ':' expected after 'a'");
  EXPECT_EQ(parseError("1 = a;"), "f.cal:1:1: a definition must start with a name");
  EXPECT_EQ(parseError("f(x, x) = x;"), "f.cal:1:6: parameter 'x' given twice");
  EXPECT_EQ(parseError("f(x,) = x;"), "f.cal:1:5: parameter name expected");
  EXPECT_EQ(parseError("f(x = x;"), "f.cal:1:5: ')' expected after the parameters");
  EXPECT_EQ(parseError("a = "), "f.cal:1:5: unexpected end of input in an expression");
  EXPECT_EQ(parseError("a = " + std::string(400, '(') + "1" + std::string(400, ')') + ";"),
            "f.cal:1:" + std::to_string(5 + kMaxNesting / 5) + ": expression nested too deeply");
}

}  // namespace
}  // namespace cal
