#include "cal/syntax.h"

#include <charconv>
#include <utility>

#include "cal/error.h"

namespace cal {

bool isNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '`';
}

bool isNameChar(char c) { return isNameStart(c) || (c >= '0' && c <= '9') || c == '.'; }

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

struct Token {
  enum class Kind { end, number, name, punct, channel };
  Kind kind = Kind::end;
  char punct = 0;
  double number = 0;
  std::string text;
  SourcePos pos;
};

// Splits a text into tokens, skipping white space and nested { } comments.
class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file_name) : text_(text), file_(file_name) {}

  Token next() {
    skipSpaceAndComments();
    Token t;
    t.pos = here();
    if (at_ >= text_.size()) return t;
    const char c = text_[at_];
    if (isDigit(c) || (c == '.' && at_ + 1 < text_.size() && isDigit(text_[at_ + 1]))) {
      t.kind = Token::Kind::number;
      t.number = readNumber(t.pos);
    } else if (isNameStart(c)) {
      t.kind = Token::Kind::name;
      const size_t start = at_;
      while (at_ < text_.size() && isNameChar(text_[at_])) advance();
      t.text = std::string(text_.substr(start, at_ - start));
    } else if (c == '+' || c == '-' || c == '*' || c == '/' || c == '^' || c == '(' || c == ')' ||
               c == ',' || c == ';' || c == '=' || c == ':') {
      t.kind = Token::Kind::punct;
      t.punct = c;
      advance();
    } else if (c == '$') {
      advance();
      t.kind = Token::Kind::channel;
      if (at_ >= text_.size() || !isDigit(text_[at_])) fail(t.pos, "a column number must follow '$'");
      int n = 0;
      while (at_ < text_.size() && isDigit(text_[at_])) {
        if (n <= kMaxChannel) n = n * 10 + (text_[at_] - '0');
        advance();
      }
      if (n < 1 || n > kMaxChannel) fail(t.pos, "column number out of range");
      t.number = n;
    } else {
      fail(t.pos, std::string("unexpected character '") + c + "'");
    }
    return t;
  }

  [[noreturn]] void fail(SourcePos pos, const std::string& reason) const {
    throw CalError(file_, pos.line, pos.column, reason);
  }

 private:
  SourcePos here() const { return {line_, column_}; }

  void advance() {
    if (text_[at_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++at_;
  }

  void skipSpaceAndComments() {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        advance();
      } else if (c == '{') {
        const SourcePos start = here();
        int depth = 0;
        do {
          if (at_ >= text_.size()) fail(start, "comment not closed (missing '}')");
          if (text_[at_] == '{') ++depth;
          if (text_[at_] == '}') --depth;
          advance();
        } while (depth > 0);
      } else if (c == '}') {
        fail(here(), "'}' outside a comment");
      } else {
        return;
      }
    }
  }

  // Digits with an optional '.' and fraction, then an optional exponent
  // (e or E, an optional sign, digits).
  double readNumber(SourcePos pos) {
    const size_t start = at_;
    while (at_ < text_.size() && isDigit(text_[at_])) advance();
    if (at_ < text_.size() && text_[at_] == '.') {
      advance();
      while (at_ < text_.size() && isDigit(text_[at_])) advance();
    }
    if (at_ < text_.size() && (text_[at_] == 'e' || text_[at_] == 'E')) {
      advance();
      if (at_ < text_.size() && (text_[at_] == '+' || text_[at_] == '-')) advance();
      if (at_ >= text_.size() || !isDigit(text_[at_])) fail(pos, "exponent without digits in number");
      while (at_ < text_.size() && isDigit(text_[at_])) advance();
    }
    double value = 0;
    const std::string_view digits = text_.substr(start, at_ - start);
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const bool negative_exponent = digits.find("e-") != std::string_view::npos ||
                                   digits.find("E-") != std::string_view::npos;
    if (ec == std::errc::result_out_of_range && negative_exponent) return 0;  // too small: 0, as atof gives
    if (ec != std::errc() || ptr != digits.data() + digits.size()) fail(pos, "number out of range");
    return value;
  }

  std::string_view text_;
  const std::string& file_;
  size_t at_ = 0;
  int line_ = 1;
  int column_ = 1;
};

// Recursive descent over the grammar in syntax.h.
class Parser {
 public:
  Parser(std::string_view text, const std::string& file_name) : lexer_(text, file_name) {
    tok_ = lexer_.next();
  }

  Expr parseWhole() {
    Expr e = parseSum(0);
    if (tok_.kind != Token::Kind::end) fail("unexpected text after the expression");
    return e;
  }

  std::vector<Definition> parseAll() {
    std::vector<Definition> defs;
    while (tok_.kind != Token::Kind::end) {
      if (isPunct(';')) {
        take();
        continue;
      }
      defs.push_back(parseDefinition());
      if (isPunct(';')) {
        take();
      } else if (tok_.kind != Token::Kind::end) {
        fail("';' expected after a definition");
      }
    }
    return defs;
  }

 private:
  bool isPunct(char c) const { return tok_.kind == Token::Kind::punct && tok_.punct == c; }
  void take() { tok_ = lexer_.next(); }
  [[noreturn]] void fail(const std::string& reason) const { lexer_.fail(tok_.pos, reason); }
  Definition parseDefinition() {
    Definition def;
    if (tok_.kind == Token::Kind::channel) {
      def.channel = static_cast<int>(tok_.number);
      def.pos = tok_.pos;
      take();
      expect('=', "'=' expected after an output column");
      def.body = parseSum(0);
      return def;
    }
    if (tok_.kind != Token::Kind::name) fail("a definition must start with a name");
    def.name = tok_.text;
    def.pos = tok_.pos;
    take();
    if (isPunct('(')) {
      def.is_function = true;
      take();
      if (!isPunct(')')) {
        while (true) {
          if (tok_.kind != Token::Kind::name) fail("parameter name expected");
          if (tok_.text.find('`') != std::string::npos) fail("a parameter name cannot have a context mark (`)");
          for (const std::string& p : def.params) {
            if (p == tok_.text) fail("parameter '" + p + "' given twice");
          }
          def.params.push_back(tok_.text);
          take();
          if (isPunct(',')) {
            take();
            continue;
          }
          break;
        }
      }
      expect(')', "')' expected after the parameters");
    }
    if (isPunct(':')) {
      def.is_constant = true;
    } else if (!isPunct('=')) {
      fail("'=' or ':' expected after '" + def.name + "'");
    }
    take();
    def.body = parseSum(0);
    return def;
  }

  void nest(int depth) const {
    if (depth > kMaxNesting) fail("expression nested too deeply");
  }

  Expr binary(char op, Expr lhs, Expr rhs, SourcePos pos) {
    Expr e;
    e.kind = Expr::Kind::binary;
    e.op = op;
    e.pos = pos;
    e.operands.push_back(std::move(lhs));
    e.operands.push_back(std::move(rhs));
    return e;
  }

  // A left-associative level: operands of the next level joined by `a` or `b`.
  Expr parseLeft(int depth, char a, char b, Expr (Parser::*next)(int)) {
    nest(depth);
    Expr lhs = (this->*next)(depth + 1);
    while (isPunct(a) || isPunct(b)) {
      const char op = tok_.punct;
      const SourcePos pos = tok_.pos;
      take();
      lhs = binary(op, std::move(lhs), (this->*next)(depth + 1), pos);
    }
    return lhs;
  }
  Expr parseSum(int depth) { return parseLeft(depth, '+', '-', &Parser::parseProduct); }
  Expr parseProduct(int depth) { return parseLeft(depth, '*', '/', &Parser::parsePower); }

  Expr parsePower(int depth) {
    nest(depth);
    Expr lhs = parseUnary(depth + 1);
    if (!isPunct('^')) return lhs;
    const SourcePos pos = tok_.pos;
    take();
    return binary('^', std::move(lhs), parsePower(depth + 1), pos);
  }

  // One sign at most, on a primary: "--x" is a syntax error, as in Radiance.
  Expr parseUnary(int depth) {
    nest(depth);
    if (isPunct('-')) {
      const SourcePos pos = tok_.pos;
      take();
      Expr operand = parsePrimary(depth + 1);
      if (operand.kind == Expr::Kind::number) {
        operand.value = -operand.value;
        operand.pos = pos;
        return operand;
      }
      Expr e;
      e.kind = Expr::Kind::negate;
      e.pos = pos;
      e.operands.push_back(std::move(operand));
      return e;
    }
    if (isPunct('+')) take();
    return parsePrimary(depth + 1);
  }

  Expr parsePrimary(int depth) {
    nest(depth);
    Expr e;
    e.pos = tok_.pos;
    if (tok_.kind == Token::Kind::channel) {
      e.kind = Expr::Kind::channel;
      e.value = tok_.number;
      take();
      return e;
    }
    if (tok_.kind == Token::Kind::number) {
      e.kind = Expr::Kind::number;
      e.value = tok_.number;
      take();
      return e;
    }
    if (tok_.kind == Token::Kind::name) {
      e.name = tok_.text;
      take();
      if (!isPunct('(')) {
        e.kind = Expr::Kind::name;
        return e;
      }
      e.kind = Expr::Kind::call;
      take();
      if (!isPunct(')')) {
        while (true) {
          e.operands.push_back(parseSum(depth + 1));
          if (isPunct(',')) {
            take();
            continue;
          }
          break;
        }
      }
      expect(')', "')' expected after the arguments of '" + e.name + "'");
      return e;
    }
    if (isPunct('(')) {
      take();
      Expr inner = parseSum(depth + 1);
      expect(')', "')' expected");
      return inner;
    }
    if (tok_.kind == Token::Kind::end) fail("unexpected end of input in an expression");
    if (tok_.kind == Token::Kind::punct) fail(std::string("unexpected '") + tok_.punct + "' in an expression");
    fail("unexpected '" + tok_.text + "' in an expression");
  }

  void expect(char c, const std::string& reason) {
    if (!isPunct(c)) fail(reason);
    take();
  }

  Lexer lexer_;
  Token tok_;
};

}  // namespace

std::vector<Definition> parseDefinitions(std::string_view text, const std::string& file_name) {
  Parser parser(text, file_name);
  return parser.parseAll();
}

Expr parseExpression(std::string_view text, const std::string& file_name) {
  Parser parser(text, file_name);
  return parser.parseWhole();
}

}  // namespace cal
