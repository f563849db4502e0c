// ProgramBuilder::build and Program::compile: parsing every source in its
// context, merging their definitions by qualified name (a later one replaces
// an earlier one), resolving every name once, checking what is used
// (undefined names, argument counts, recursion that cannot end), and
// computing the constants.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cal/builder.h"
#include "cal/error.h"
#include "cal/library.h"
#include "cal/program.h"
#include "cal/syntax.h"

namespace cal {

std::string contextForFile(std::string_view file_argument) {
  if (file_argument == ".") return "";
  std::string name(file_argument);
  constexpr std::string_view kSuffix = ".cal";
  if (name.size() > kSuffix.size()) {
    const std::string_view tail = std::string_view(name).substr(name.size() - kSuffix.size());
    if (std::equal(tail.begin(), tail.end(), kSuffix.begin(), [](char a, char b) {
          return std::tolower(static_cast<unsigned char>(a)) == b;
        })) {
      name.resize(name.size() - kSuffix.size());
    }
  }
  return name;
}

struct ProgramBuilder::State {
  struct Expression {
    std::string text;  // for a variable reference: its name
    std::string context;
    std::string where;
    bool is_variable = false;
  };
  struct Reference {
    std::string name;
    std::string context;
    int arity = 0;
    std::string where;
    bool fewer_allowed = false;
  };
  std::vector<Source> sources;
  std::set<std::pair<std::string, std::string>> loaded;
  std::vector<std::string> hosts;
  std::vector<std::pair<std::string, int>> host_functions;
  std::vector<Expression> expressions;
  std::vector<Reference> references;
  bool channels = false;
  bool lenient = false;
};

ProgramBuilder::ProgramBuilder() : state_(std::make_unique<State>()) {}
ProgramBuilder::~ProgramBuilder() = default;
ProgramBuilder::ProgramBuilder(ProgramBuilder&&) noexcept = default;
ProgramBuilder& ProgramBuilder::operator=(ProgramBuilder&&) noexcept = default;

void ProgramBuilder::addSource(Source source, bool once_per_context) {
  if (!state_->loaded.emplace(source.name, source.context).second && once_per_context) return;
  state_->sources.push_back(std::move(source));
}

HostId ProgramBuilder::addHostVariable(std::string name) {
  auto& hosts = state_->hosts;
  const auto it = std::find(hosts.begin(), hosts.end(), name);
  if (it != hosts.end()) return HostId{static_cast<int32_t>(it - hosts.begin())};
  hosts.push_back(std::move(name));
  return HostId{static_cast<int32_t>(hosts.size() - 1)};
}

HostFunctionId ProgramBuilder::addHostFunction(std::string name, int arity) {
  auto& functions = state_->host_functions;
  for (size_t i = 0; i < functions.size(); ++i) {
    if (functions[i].first == name) {
      functions[i].second = arity;
      return HostFunctionId{static_cast<int32_t>(i)};
    }
  }
  functions.emplace_back(std::move(name), arity);
  return HostFunctionId{static_cast<int32_t>(functions.size() - 1)};
}

ExpressionId ProgramBuilder::addExpression(std::string text, std::string context, std::string where) {
  state_->expressions.push_back({std::move(text), std::move(context), std::move(where), false});
  return ExpressionId{static_cast<int32_t>(state_->expressions.size() - 1)};
}

ExpressionId ProgramBuilder::addVariableIfDefined(std::string name, std::string where) {
  state_->expressions.push_back({std::move(name), "", std::move(where), true});
  return ExpressionId{static_cast<int32_t>(state_->expressions.size() - 1)};
}

FunctionRef ProgramBuilder::addFunctionReference(std::string name, std::string context, int arity,
                                                 std::string where, bool fewer_allowed) {
  state_->references.push_back({std::move(name), std::move(context), arity, std::move(where), fewer_allowed});
  return FunctionRef{static_cast<int32_t>(state_->references.size() - 1)};
}

void ProgramBuilder::allowChannels() { state_->channels = true; }
void ProgramBuilder::setLenientConstants(bool lenient) { state_->lenient = lenient; }

namespace {

bool isIdChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '`'; }

// Radiance's calcontext(): the internal form of a context, "`a" (or "`a`b"
// for nested ones), with any other character than a name's replaced by '_';
// "" for the global context.
std::string canonicalContext(std::string_view context) {
  size_t i = 0;
  while (i < context.size() && context[i] == '`') ++i;
  if (i == context.size()) return "";
  std::string out = "`";
  for (; i < context.size(); ++i) out += isIdChar(context[i]) ? context[i] : '_';
  while (out.back() == '`') out.pop_back();
  return out;
}

// Radiance's qualname(): a name as seen from `level` contexts out of the
// current one (none past the global context, or beyond level 0 for a name
// with an explicit mark).
std::optional<std::string> qualify(std::string_view name, const std::string& context, int level) {
  if (!name.empty() && name.front() == '`') {
    if (level > 0) return std::nullopt;
    name.remove_prefix(1);
  }
  if (!name.empty() && name.back() == '`') {
    if (level > 0) return std::nullopt;
    name.remove_suffix(1);
    return std::string(name);
  }
  size_t at = 0;
  for (int l = 0; l < level; ++l) {
    if (at >= context.size()) return std::nullopt;
    at = context.find('`', at + 1);
    if (at == std::string::npos) at = context.size();
  }
  return std::string(name) + context.substr(at);
}

// The global name a name refers to, for the host's names and PI: none for a
// name explicitly local to a context.
std::optional<std::string> globalName(std::string_view name, const std::string& context) {
  if (!context.empty() && !name.empty() && name.front() == '`') return std::nullopt;
  return qualify(name, "", 0);
}

std::string plural(int n, const char* word) {
  return std::to_string(n) + ' ' + word + (n == 1 ? "" : "s");
}

constexpr std::string_view kPiName = "PI";
constexpr double kPi = 3.14159265358979323846;

}  // namespace

class Linker {
 public:
  Linker(Program& program, const ProgramBuilder::State& state, bool check_everything)
      : p_(program), st_(state), check_everything_(check_everything) {}

  void run() {
    for (const std::string& h : st_.hosts) {
      host_index_.emplace(h, static_cast<int32_t>(p_.host_names_.size()));
      p_.host_names_.push_back(h);
    }
    for (const auto& [name, arity] : st_.host_functions) {
      host_function_index_.emplace(name, static_cast<int32_t>(p_.host_functions_.size()));
      p_.host_functions_.push_back({name, arity});
    }
    parseSources();
    parseExpressions();
    makeDefinitions();
    // Until nothing changes: a parameter passed on where a function is
    // expected is a function parameter too.
    do {
      changed_ = false;
      for (size_t d = 0; d < asts_.size(); ++d) {
        if (asts_[d].def->is_function) scanCalls(asts_[d].def->body, static_cast<int32_t>(d));
      }
    } while (changed_);
    for (size_t d = 0; d < asts_.size(); ++d) compileBody(static_cast<int32_t>(d));
    linkReferences();
    findReachable();
    findHostReads();
    reportInvalid();
    checkRecursion();
    computeConstants();
    foldConstantCalls();
    fuse();
    // An expression that only names a variable (rcalc's cond, pcomb's ro,
    // a colorfunc's red) evaluates it directly.
    for (auto& e : p_.expressions_) {
      if (e.definition < 0) continue;
      const Program::Node& body = p_.nodes_[p_.defs_[e.definition].body];
      if (body.op == Op::variable) e.definition = body.target;
    }
    p_.bytecode_ = lower(p_);
  }

 private:
  // The final definition of a name (or an expression's pseudo-definition).
  struct Ast {
    const Definition* def = nullptr;
    int32_t file = 0;
    std::string context;
    bool in_expression = false;  // its places are in an expression (line 0)
  };
  // A reference from one definition's body to another definition.
  struct Ref {
    int32_t target;
    int32_t node;
    bool conditional;  // inside an if() or select() branch
  };
  struct Uses {
    std::vector<Ref> refs;
    int32_t host_node = -1;  // a node reading what the host supplies, if any
  };

  [[noreturn]] void failAt(int32_t file, SourcePos pos, const std::string& reason) const {
    throw CalError(p_.files_[file], pos.line, pos.column, reason);
  }

  std::string placeText(int32_t place) const {
    const Program::Place& pl = p_.places_[place];
    if (pl.line == 0) return p_.files_[pl.file] + " column " + std::to_string(pl.column);
    return p_.files_[pl.file] + ':' + std::to_string(pl.line) + ':' + std::to_string(pl.column);
  }

  int32_t addPlace(SourcePos pos) {
    const bool expression = asts_.empty() ? false : asts_[current_].in_expression;
    p_.places_.push_back({file_, expression ? 0 : pos.line, pos.column});
    return static_cast<int32_t>(p_.places_.size() - 1);
  }

  void parseSources() {
    for (const Source& s : st_.sources) {
      const auto file = static_cast<int32_t>(p_.files_.size());
      p_.files_.push_back(s.name);
      parsed_.push_back(parseDefinitions(s.text, s.name));
      const std::string context = canonicalContext(s.context);
      for (const Definition& def : parsed_.back()) {
        if (def.channel > 0) {
          if (!st_.channels) failAt(file, def.pos, "output columns ($N = ...) are not available here");
          outputs_[def.channel] = Ast{&def, file, context, false};
          continue;
        }
        const std::string name = *qualify(def.name, context, 0);
        if (host_index_.count(name) != 0) {
          failAt(file, def.pos, "'" + name + "' is supplied by the host and cannot be defined");
        }
        const auto [it, added] = def_index_.emplace(name, static_cast<int32_t>(named_.size()));
        if (added) {
          named_.push_back(Ast{&def, file, context, false});
          names_.push_back(name);
        } else {
          named_[it->second] = Ast{&def, file, context, false};
        }
      }
    }
  }

  void parseExpressions() {
    for (const auto& e : st_.expressions) {
      const auto file = static_cast<int32_t>(p_.files_.size());
      p_.files_.push_back(e.where);
      Definition& def = expression_defs_.emplace_back();
      if (e.is_variable) {
        // Present only if a variable of that name is defined.
        const std::optional<int32_t> d = findDefinition(e.text, "");
        if (!d || named_[*d].def->is_function) {
          expression_asts_.push_back(std::nullopt);
          continue;
        }
        def.body.kind = Expr::Kind::name;
        def.body.name = e.text;
      } else {
        try {
          def.body = parseExpression(e.text, e.where);
        } catch (const CalError& error) {
          throw CalError(e.where, 0, error.column(), error.reason());
        }
      }
      expression_asts_.push_back(Ast{&def, file, canonicalContext(e.context), true});
    }
  }

  // The program's definitions: the named ones, then one per expression and
  // per output column.
  void makeDefinitions() {
    asts_ = named_;
    for (auto& e : expression_asts_) {
      if (!e) {
        p_.expressions_.push_back({-1, ""});
        continue;
      }
      p_.expressions_.push_back({static_cast<int32_t>(asts_.size()), p_.files_[e->file]});
      asts_.push_back(*e);
    }
    for (const auto& [channel, ast] : outputs_) {
      const ExpressionId id{static_cast<int32_t>(p_.expressions_.size())};
      p_.expressions_.push_back({static_cast<int32_t>(asts_.size()), ""});
      p_.outputs_.push_back({channel, id});
      asts_.push_back(ast);
    }
    p_.defs_.resize(asts_.size());
    uses_.resize(asts_.size());
    node_range_.resize(asts_.size());
    for (size_t d = 0; d < asts_.size(); ++d) {
      current_ = static_cast<int32_t>(d);
      file_ = asts_[d].file;
      Program::Definition& out = p_.defs_[d];
      const Definition& def = *asts_[d].def;
      out.name = d < names_.size() ? names_[d] : "";
      out.is_function = def.is_function;
      out.is_constant = def.is_constant;
      out.params = static_cast<int32_t>(def.params.size());
      out.where = addPlace(d < names_.size() || def.channel > 0 ? def.pos : def.body.pos);
      out.function_params.assign(def.params.size(), -1);
    }
  }

  // The definition a name refers to from a context: the most qualified one.
  std::optional<int32_t> findDefinition(std::string_view name, const std::string& context) const {
    for (int level = 0;; ++level) {
      const std::optional<std::string> q = qualify(name, context, level);
      if (!q) return std::nullopt;
      const auto it = def_index_.find(*q);
      if (it != def_index_.end()) return it->second;
    }
  }

  std::optional<int32_t> findHost(const std::unordered_map<std::string, int32_t>& index,
                                  std::string_view name, const std::string& context) const {
    const std::optional<std::string> g = globalName(name, context);
    if (!g) return std::nullopt;
    const auto it = index.find(*g);
    if (it == index.end()) return std::nullopt;
    return it->second;
  }

  bool isPi(std::string_view name, const std::string& context) const {
    const std::optional<std::string> g = globalName(name, context);
    return g && *g == kPiName;
  }

  // A parameter that its function's body calls, or passes on in a function
  // parameter's place, is a function parameter: its callers pass a
  // function's name there (Radiance's "function names can be passed as
  // arguments"), called with the one argument count recorded for it.
  void markFunctionParam(int32_t d, const Expr& use, const std::string& name, int32_t argc) {
    const std::vector<std::string>& params = asts_[d].def->params;
    const auto it = std::find(params.begin(), params.end(), name);
    if (it == params.end()) return;
    int32_t& arity = p_.defs_[d].function_params[it - params.begin()];
    if (arity >= 0 && arity != argc) {
      failAt(asts_[d].file, use.pos,
             "function parameter '" + name + "' is called with " + std::to_string(arity) + " and with " +
                 std::to_string(argc) + " arguments");
    }
    if (arity < 0) changed_ = true;
    arity = argc;
  }

  void scanCalls(const Expr& e, int32_t d) {
    if (e.kind == Expr::Kind::call) {
      markFunctionParam(d, e, e.name, static_cast<int32_t>(e.operands.size()));
      const std::vector<std::string>& params = asts_[d].def->params;
      const bool is_param = std::find(params.begin(), params.end(), e.name) != params.end();
      const std::optional<int32_t> callee = is_param ? std::nullopt : findDefinition(e.name, asts_[d].context);
      if (callee) {
        const std::vector<int32_t>& wanted = p_.defs_[*callee].function_params;
        for (size_t i = 0; i < e.operands.size() && i < wanted.size(); ++i) {
          if (wanted[i] >= 0 && e.operands[i].kind == Expr::Kind::name) {
            markFunctionParam(d, e.operands[i], e.operands[i].name, wanted[i]);
          }
        }
      }
    }
    for (const Expr& o : e.operands) scanCalls(o, d);
  }

  void compileBody(int32_t d) {
    current_ = d;
    file_ = asts_[d].file;
    context_ = &asts_[d].context;
    params_ = &asts_[d].def->params;
    in_function_ = asts_[d].def->is_function;
    flatten_ = !asts_[d].in_expression && !st_.lenient;
    node_range_[d].first = static_cast<int32_t>(p_.nodes_.size());
    p_.defs_[d].body = compile(asts_[d].def->body, false);
    node_range_[d].second = static_cast<int32_t>(p_.nodes_.size());
  }

  // A node for something wrong, reported only if something uses it.
  int32_t invalid(const std::string& reason, SourcePos pos) {
    p_.messages_.push_back(reason);
    return leaf(Op::invalid, static_cast<int32_t>(p_.messages_.size() - 1), 0, pos);
  }

  // Adds a node; a pure operator or built-in on numbers is replaced by its
  // value, as Radiance folds sin(PI/4) into .707107. One that warns (1/0,
  // sqrt(-1)) is Radiance's "bad constant expression", or is left to warn at
  // evaluation with lenient constants.
  int32_t addNode(Program::Node node, const std::vector<int32_t>& kids, SourcePos pos) {
    const bool foldable = isPure(node.op) || node.op == Op::choose || node.op == Op::select;
    if (foldable && !kids.empty() &&
        std::all_of(kids.begin(), kids.end(), [&](int32_t k) { return p_.nodes_[k].op == Op::number; })) {
      std::vector<double> a;
      for (const int32_t k : kids) a.push_back(p_.nodes_[k].value);
      Warning warning = Warning::none;
      const double v = foldChoice(node.op, a, warning);
      if (warning == Warning::none) return leaf(Op::number, -1, v, pos);
      if (!st_.lenient) failHere(pos, "bad constant expression");
    }
    node.first = static_cast<int32_t>(p_.kids_.size());
    node.count = static_cast<int32_t>(kids.size());
    node.where = addPlace(pos);
    p_.kids_.insert(p_.kids_.end(), kids.begin(), kids.end());
    p_.nodes_.push_back(node);
    return static_cast<int32_t>(p_.nodes_.size() - 1);
  }

  // The value of a foldable operation on numbers: if() and select() as
  // Radiance's library computes them, the pure operations by applyPure.
  static double foldChoice(Op op, const std::vector<double>& a, Warning& warning) {
    double v = 0;
    if (op == Op::choose) {
      v = a[0] > 0 ? a[1] : a[2];
    } else if (op == Op::select) {
      const double rounded = a[0] + .5;
      if (a[0] < -.5 || !(rounded < static_cast<double>(a.size()))) {
        warning = Warning::domain;
        return 0;
      }
      const auto i = static_cast<size_t>(rounded);
      v = i == 0 ? static_cast<double>(a.size() - 1) : a[i];
    } else {
      return applyPure(op, a.data(), static_cast<int>(a.size()), warning);
    }
    if (!std::isfinite(v)) warning = std::isnan(v) ? Warning::domain : Warning::range;
    return v;
  }

  [[noreturn]] void failHere(SourcePos pos, const std::string& reason) const {
    if (asts_[current_].in_expression) throw CalError(p_.files_[file_], 0, pos.column, reason);
    failAt(file_, pos, reason);
  }

  int32_t leaf(Op op, int32_t target, double value, SourcePos pos) {
    Program::Node node;
    node.op = op;
    node.target = target;
    node.value = value;
    return addNode(node, {}, pos);
  }

  bool isNumber(int32_t n, double v) const { return p_.nodes_[n].op == Op::number && p_.nodes_[n].value == v; }

  bool isNumber(int32_t n) const { return p_.nodes_[n].op == Op::number; }

  // Radiance's simplifications of products and powers with a number operand
  // (calexpr.c, made when it reduces constants): x*0, 0*x and 0/x are 0,
  // 0^x is 0, x^0 and 1^x are 1, x^1 is x.
  std::optional<int32_t> simplify(char op, int32_t lhs, int32_t rhs, SourcePos pos) {
    if (st_.lenient) return std::nullopt;
    if (isNumber(lhs) && isNumber(rhs)) return std::nullopt;  // folded
    if (op == '*' || op == '/') {
      if (op == '*' && isNumber(rhs, 0)) return rhs;
      if (isNumber(lhs, 0)) return lhs;
    } else if (op == '^') {
      if (isNumber(lhs, 0)) return lhs;
      if (isNumber(rhs, 0) || isNumber(lhs, 1)) return leaf(Op::number, -1, 1, pos);
      if (isNumber(rhs, 1)) return lhs;
    }
    return std::nullopt;
  }

  // A sum or product in a definition, as Radiance optimises definitions
  // (epflatten): the operands of nested sums (products) in one list, in
  // order, their numbers combined into one at the place of the first.
  int32_t chain(Op op, int32_t lhs, int32_t rhs, SourcePos pos) {
    std::vector<int32_t> operands;
    for (const int32_t side : {lhs, rhs}) {
      const auto it = chains_.find(side);
      if (it != chains_.end() && p_.nodes_[side].op == op) {
        operands.insert(operands.end(), it->second.begin(), it->second.end());
      } else {
        operands.push_back(side);
      }
    }
    const auto first = std::find_if(operands.begin(), operands.end(), [&](int32_t n) { return isNumber(n); });
    if (first != operands.end()) {
      double combined = p_.nodes_[*first].value;
      for (auto it = first + 1; it != operands.end(); ++it) {
        if (isNumber(*it)) combined = op == Op::add ? combined + p_.nodes_[*it].value : combined * p_.nodes_[*it].value;
      }
      const int32_t number = leaf(Op::number, -1, combined, pos);
      std::vector<int32_t> kept;
      for (auto it = operands.begin(); it != operands.end(); ++it) {
        if (it == first) {
          kept.push_back(number);
        } else if (!isNumber(*it)) {
          kept.push_back(*it);
        }
      }
      operands = std::move(kept);
    }
    int32_t result = operands[0];
    for (size_t i = 1; i < operands.size(); ++i) {
      Program::Node node;
      node.op = op;
      result = addNode(node, {result, operands[i]}, pos);
    }
    if (operands.size() > 1) chains_[result] = std::move(operands);
    return result;
  }

  int32_t compile(const Expr& e, bool conditional) {
    switch (e.kind) {
      case Expr::Kind::number: return leaf(Op::number, -1, e.value, e.pos);
      case Expr::Kind::channel: {
        if (!st_.channels) return invalid("input columns ($N) are not available here", e.pos);
        const int32_t n = leaf(Op::channel, static_cast<int32_t>(e.value), 0, e.pos);
        if (uses_[current_].host_node < 0) uses_[current_].host_node = n;
        return n;
      }
      case Expr::Kind::negate: {
        const std::vector<int32_t> kids{compile(e.operands[0], conditional)};
        Program::Node node;
        node.op = Op::negate;
        return addNode(node, kids, e.pos);
      }
      case Expr::Kind::binary: {
        const int32_t lhs = compile(e.operands[0], conditional);
        int32_t rhs = compile(e.operands[1], conditional);
        char op = e.op;
        // Radiance's parser (reducing constants) writes x - c as x + -c and
        // x / c as x * (1/c), refusing x / 0.
        if (!st_.lenient && isNumber(rhs) && !isNumber(lhs)) {
          const double c = p_.nodes_[rhs].value;
          if (op == '-') {
            op = '+';
            rhs = leaf(Op::number, -1, -c, e.pos);
          } else if (op == '/') {
            if (c == 0) failHere(e.pos, "divide by zero constant");
            op = '*';
            rhs = leaf(Op::number, -1, 1. / c, e.pos);
          }
        }
        if (const std::optional<int32_t> s = simplify(op, lhs, rhs, e.pos)) return *s;
        if ((op == '+' || op == '*') && flatten_) return chain(op == '+' ? Op::add : Op::mul, lhs, rhs, e.pos);
        Program::Node node;
        node.op = op == '+'   ? Op::add
                  : op == '-' ? Op::sub
                  : op == '*' ? Op::mul
                  : op == '/' ? Op::div
                              : Op::pow;
        return addNode(node, {lhs, rhs}, e.pos);
      }
      case Expr::Kind::name: return compileName(e, conditional);
      case Expr::Kind::call: return compileCall(e, conditional);
    }
    return -1;
  }

  std::optional<int32_t> paramIndex(const std::string& name) const {
    if (!in_function_) return std::nullopt;
    const auto it = std::find(params_->begin(), params_->end(), name);
    if (it == params_->end()) return std::nullopt;
    return static_cast<int32_t>(it - params_->begin());
  }

  int32_t compileName(const Expr& e, bool conditional) {
    if (const std::optional<int32_t> i = paramIndex(e.name)) {
      if (p_.defs_[current_].function_params[*i] >= 0) {
        return invalid("function parameter '" + e.name + "' needs its arguments", e.pos);
      }
      return leaf(Op::param, *i, 0, e.pos);
    }
    if (const std::optional<int32_t> d = findDefinition(e.name, *context_)) {
      if (p_.defs_[*d].is_function) return invalid("'" + e.name + "' is a function and needs its arguments", e.pos);
      const int32_t n = leaf(Op::variable, *d, 0, e.pos);
      uses_[current_].refs.push_back({*d, n, conditional});
      return n;
    }
    if (const std::optional<int32_t> h = findHost(host_index_, e.name, *context_)) {
      const int32_t n = leaf(Op::host, *h, 0, e.pos);
      if (uses_[current_].host_node < 0) uses_[current_].host_node = n;
      return n;
    }
    if (isPi(e.name, *context_)) return leaf(Op::number, -1, kPi, e.pos);
    if (findBuiltin(e.name) != nullptr || findHost(host_function_index_, e.name, *context_)) {
      return invalid("'" + e.name + "' is a function and needs its arguments", e.pos);
    }
    return invalid("undefined variable '" + e.name + "'", e.pos);
  }

  int32_t compileCall(const Expr& e, bool conditional) {
    const int argc = static_cast<int>(e.operands.size());
    if (const std::optional<int32_t> i = paramIndex(e.name)) {
      std::vector<int32_t> kids;
      for (const Expr& a : e.operands) kids.push_back(compile(a, true));
      Program::Node node;
      node.op = Op::call_param;
      node.target = *i;
      return addNode(node, kids, e.pos);
    }
    if (const std::optional<int32_t> d = findDefinition(e.name, *context_)) {
      const Program::Definition& target = p_.defs_[*d];
      if (!target.is_function) return invalid("'" + e.name + "' is a variable, not a function", e.pos);
      if (argc != target.params) {
        return invalid("'" + e.name + "' takes " + plural(target.params, "argument") + ", given " +
                           std::to_string(argc) + " (defined at " + placeText(target.where) + ")",
                       e.pos);
      }
      std::vector<int32_t> kids;
      for (int i = 0; i < argc; ++i) {
        const int32_t arity = target.function_params[i];
        // An argument is evaluated only if the callee uses it.
        kids.push_back(arity >= 0 ? compileFunctionArgument(e.operands[i], arity, e.name)
                                  : compile(e.operands[i], true));
      }
      Program::Node node;
      node.op = Op::call;
      node.target = *d;
      const int32_t n = addNode(node, kids, e.pos);
      uses_[current_].refs.push_back({*d, n, conditional});
      if (target.is_constant) constant_calls_.push_back(n);
      return n;
    }
    if (const std::optional<int32_t> h = findHost(host_function_index_, e.name, *context_)) {
      const int arity = p_.host_functions_[*h].arity;
      if (arity >= 0 && arity != argc) {
        return invalid("'" + e.name + "' takes " + plural(arity, "argument") + ", given " + std::to_string(argc),
                       e.pos);
      }
      std::vector<int32_t> kids;
      for (const Expr& a : e.operands) kids.push_back(compile(a, conditional));
      Program::Node node;
      node.op = Op::host_call;
      node.target = *h;
      const int32_t n = addNode(node, kids, e.pos);
      if (uses_[current_].host_node < 0) uses_[current_].host_node = n;
      return n;
    }
    const Builtin* b = findBuiltin(e.name);
    if (b == nullptr) {
      if (findHost(host_index_, e.name, *context_) || isPi(e.name, *context_)) {
        return invalid("'" + e.name + "' is a variable, not a function", e.pos);
      }
      return invalid("undefined function '" + e.name + "'", e.pos);
    }
    if (argc < b->min_args || (b->max_args >= 0 && argc > b->max_args)) {
      const std::string wanted = b->max_args < 0 ? "at least " + plural(b->min_args, "argument")
                                                 : plural(b->min_args, "argument");
      return invalid("'" + e.name + "' takes " + wanted + ", given " + std::to_string(argc), e.pos);
    }
    // if()'s and select()'s choices are evaluated only when chosen.
    const bool lazy = b->op == Op::choose || b->op == Op::select;
    std::vector<int32_t> kids;
    for (int i = 0; i < argc; ++i) kids.push_back(compile(e.operands[i], conditional || (lazy && i > 0)));
    Program::Node node;
    node.op = b->op;
    const int32_t n = addNode(node, kids, e.pos);
    if (node.op == Op::host_arg && uses_[current_].host_node < 0) uses_[current_].host_node = n;
    return n;
  }

  // An argument in a function parameter's place: the name of a function
  // (user-defined, built-in, or the caller's own function parameter) that
  // takes arity arguments. Its value is the function's id: a definition
  // index, or -1 - the Op of a built-in.
  int32_t compileFunctionArgument(const Expr& e, int32_t arity, const std::string& callee) {
    const std::string expected = "'" + callee + "' takes a function of " + plural(arity, "argument") + " here";
    if (e.kind != Expr::Kind::name) return invalid(expected + "; give its name", e.pos);
    const std::string not_one = expected + ", and '" + e.name + "' is not one";
    if (const std::optional<int32_t> i = paramIndex(e.name)) {
      if (p_.defs_[current_].function_params[*i] != arity) return invalid(not_one, e.pos);
      return leaf(Op::param, *i, 0, e.pos);
    }
    if (const std::optional<int32_t> d = findDefinition(e.name, *context_)) {
      const Program::Definition& target = p_.defs_[*d];
      if (!target.is_function || target.params != arity ||
          std::any_of(target.function_params.begin(), target.function_params.end(),
                      [](int32_t a) { return a >= 0; })) {
        return invalid(not_one, e.pos);
      }
      return leaf(Op::function_value, *d, *d, e.pos);
    }
    if (const Builtin* b = findBuiltin(e.name)) {
      if (b->op == Op::choose || b->op == Op::select || b->op == Op::host_arg) {
        return invalid("'" + e.name + "' cannot be passed as a function", e.pos);
      }
      if (arity < b->min_args || (b->max_args >= 0 && arity > b->max_args)) return invalid(not_one, e.pos);
      return leaf(Op::function_value, -1, -1.0 - static_cast<double>(b->op), e.pos);
    }
    if (findHost(host_function_index_, e.name, *context_)) {
      return invalid("'" + e.name + "' cannot be passed as a function", e.pos);
    }
    return invalid("undefined function '" + e.name + "'", e.pos);
  }

  // The function references: each names a definition, a built-in or a host
  // function taking its arity.
  void linkReferences() {
    for (const auto& r : st_.references) {
      Program::Reference out;
      out.where = r.where;
      out.callee.arity = r.arity;
      out.callee.taken = r.arity;
      // Whether a callee of `n` parameters can take this reference's values.
      const auto fits = [&](int n) { return n == r.arity || (r.fewer_allowed && n >= 0 && n < r.arity); };
      const std::string context = canonicalContext(r.context);
      const auto fail = [&](const std::string& reason) { throw CalError(r.where, 0, 0, reason); };
      const auto wrong = [&](const std::string& takes) {
        fail("'" + r.name + "' takes " + takes + ", not " + plural(r.arity, "argument"));
      };
      if (const std::optional<int32_t> d = findDefinition(r.name, context)) {
        const Program::Definition& def = p_.defs_[*d];
        if (!def.is_function) fail("'" + r.name + "' is a variable, not a function");
        if (r.arity == kOwnArity) out.callee.arity = def.params;
        else if (!fits(def.params)) wrong(plural(def.params, "argument"));
        out.callee.taken = def.params;
        if (std::any_of(def.function_params.begin(), def.function_params.end(), [](int32_t a) { return a >= 0; })) {
          fail("'" + r.name + "' takes a function as an argument");
        }
        out.callee.kind = Program::Callee::Kind::definition;
        out.callee.index = *d;
        roots_.push_back({*d, r.where});
      } else if (const std::optional<int32_t> h = findHost(host_function_index_, r.name, context)) {
        const int arity = p_.host_functions_[*h].arity;
        if (r.arity == kOwnArity) out.callee.arity = arity;
        else if (arity >= 0 && !fits(arity)) wrong(plural(arity, "argument"));
        out.callee.taken = arity >= 0 ? arity : out.callee.arity;
        out.callee.kind = Program::Callee::Kind::host;
        out.callee.index = *h;
      } else if (const Builtin* b = findBuiltin(r.name)) {
        const int want = r.arity != kOwnArity ? r.arity : b->max_args < 0 ? b->min_args : b->max_args;
        out.callee.arity = want;
        out.callee.taken = want;
        if (want < b->min_args || (b->max_args >= 0 && want > b->max_args && !r.fewer_allowed)) {
          wrong(b->max_args < 0 ? "at least " + plural(b->min_args, "argument") : plural(b->min_args, "argument"));
        }
        if (b->max_args >= 0) out.callee.taken = std::min(want, b->max_args);
        out.callee.kind = Program::Callee::Kind::builtin;
        out.callee.op = b->op;
      } else {
        fail("undefined function '" + r.name + "'");
      }
      p_.function_refs_.push_back(std::move(out));
    }
  }

  // What the roots use: every definition reachable from them (all, when
  // checking everything), with the `where` of the first root that reaches
  // each, and the nodes they evaluate.
  void findReachable() {
    if (check_everything_) {
      for (size_t d = 0; d < asts_.size(); ++d) roots_.push_back({static_cast<int32_t>(d), ""});
    }
    for (const auto& e : p_.expressions_) {
      if (e.definition >= 0) roots_.push_back({e.definition, e.where});
    }
    reachable_.assign(asts_.size(), 0);
    root_where_.assign(asts_.size(), "");
    node_used_.assign(p_.nodes_.size(), 0);
    for (const auto& [d, where] : roots_) visitDefinition(d, where);
  }

  // The host variables that what the roots use reads, and the host
  // functions it calls (the references' too).
  void findHostReads() {
    p_.host_reads_.assign(p_.host_names_.size(), 0);
    p_.host_calls_.assign(p_.host_functions_.size(), 0);
    for (size_t n = 0; n < p_.nodes_.size(); ++n) {
      if (node_used_[n] == 0) continue;
      if (p_.nodes_[n].op == Op::host) p_.host_reads_[p_.nodes_[n].target] = 1;
      if (p_.nodes_[n].op == Op::host_call) p_.host_calls_[p_.nodes_[n].target] = 1;
    }
    for (const Program::Reference& r : p_.function_refs_) {
      if (r.callee.kind == Program::Callee::Kind::host) p_.host_calls_[r.callee.index] = 1;
    }
  }

  void visitDefinition(int32_t d, const std::string& where) {
    if (reachable_[d] != 0) return;
    reachable_[d] = 1;
    root_where_[d] = where;
    std::vector<int32_t> stack{p_.defs_[d].body};
    while (!stack.empty()) {
      const int32_t n = stack.back();
      stack.pop_back();
      if (node_used_[n] != 0) continue;
      node_used_[n] = 1;
      const Program::Node& node = p_.nodes_[n];
      if ((node.op == Op::variable || node.op == Op::call ||
           (node.op == Op::function_value && node.target >= 0))) {
        visitDefinition(node.target, where);
      }
      for (int32_t i = 0; i < node.count; ++i) stack.push_back(p_.kids_[node.first + i]);
    }
  }

  int32_t ownerOf(int32_t node) const {
    for (size_t d = 0; d < node_range_.size(); ++d) {
      if (node >= node_range_[d].first && node < node_range_[d].second) return static_cast<int32_t>(d);
    }
    return 0;
  }

  [[noreturn]] void failAtNode(int32_t node, const std::string& reason) const {
    const Program::Place& pl = p_.places_[p_.nodes_[node].where];
    const std::string& where = root_where_[ownerOf(node)];
    const bool same = pl.line == 0 && p_.files_[pl.file] == where;
    throw CalError(p_.files_[pl.file], pl.line, pl.column, reason, same ? "" : where);
  }

  // The first used node that is invalid, in the order of the sources.
  void reportInvalid() const {
    for (size_t n = 0; n < p_.nodes_.size(); ++n) {
      if (node_used_[n] != 0 && p_.nodes_[n].op == Op::invalid) {
        failAtNode(static_cast<int32_t>(n), p_.messages_[p_.nodes_[n].target]);
      }
    }
  }

  // A cycle of definitions that reach one another outside every if() and
  // select() branch and every argument of a user function (evaluated only if
  // used) can never end: each evaluation starts the next.
  void checkRecursion() {
    std::vector<int> state(asts_.size(), 0);  // 0 unseen, 1 on the path, 2 done
    std::vector<int32_t> path;
    for (size_t d = 0; d < asts_.size(); ++d) {
      if (reachable_[d] != 0) visit(static_cast<int32_t>(d), state, path);
    }
  }

  void visit(int32_t d, std::vector<int>& state, std::vector<int32_t>& path) {
    if (state[d] == 2) return;
    state[d] = 1;
    path.push_back(d);
    for (const Ref& r : uses_[d].refs) {
      if (r.conditional || node_used_[r.node] == 0) continue;
      if (state[r.target] == 1) {
        std::string cycle;
        const auto start = std::find(path.begin(), path.end(), r.target);
        for (auto it = start; it != path.end(); ++it) cycle += p_.defs_[*it].name + " -> ";
        cycle += p_.defs_[r.target].name;
        failAtNode(r.node, "'" + p_.defs_[r.target].name +
                               "' calls itself outside any if() or select(), so it never ends: " + cycle);
      }
      visit(r.target, state, path);
    }
    path.pop_back();
    state[d] = 2;
  }

  // Whether a definition depends (through any references) on what the host
  // supplies; the node that reads it, or -1.
  int32_t hostDependency(int32_t d, std::vector<char>& seen) const {
    if (seen[d] != 0) return -1;
    seen[d] = 1;
    if (uses_[d].host_node >= 0) return uses_[d].host_node;
    for (const Ref& r : uses_[d].refs) {
      const int32_t n = hostDependency(r.target, seen);
      if (n >= 0) return n;
    }
    return -1;
  }

  // Evaluates something now, with Radiance's warnings counted as failures.
  template <typename F>
  static std::optional<double> evaluateNow(const Program& program, F&& f) {
    Context context(program);
    bool warned = false;
    context.setWarnings({&warned, [](const void* data, std::string_view) {
                           *static_cast<bool*>(const_cast<void*>(data)) = true;
                         }});
    const double v = f(context);
    if (warned) return std::nullopt;
    return v;
  }

  // Constant variables are computed now, once; they may not depend on host
  // variables or on arg(), whose values change from one evaluation to the next.
  void computeConstants() {
    p_.constant_values_.assign(asts_.size(), 0.0);
    p_.constant_known_.assign(asts_.size(), 0);
    for (size_t d = 0; d < asts_.size(); ++d) {
      if (reachable_[d] == 0 || !p_.defs_[d].is_constant || p_.defs_[d].is_function) continue;
      std::vector<char> seen(asts_.size(), 0);
      const int32_t n = hostDependency(static_cast<int32_t>(d), seen);
      const Program::Place& pl = p_.places_[p_.defs_[d].where];
      const std::string& where = root_where_[d];
      if (n >= 0) {
        throw CalError(p_.files_[pl.file], pl.line, pl.column,
                       "constant '" + p_.defs_[d].name + "' depends on a value the host supplies (at " +
                           placeText(p_.nodes_[n].where) + ")",
                       where);
      }
      const std::optional<double> v =
          evaluateNow(p_, [&](Context& c) { return evaluate(p_, c, VariableId{static_cast<int32_t>(d)}); });
      if (!v) {
        if (st_.lenient) continue;
        throw CalError(p_.files_[pl.file], pl.line, pl.column, "bad constant expression", where);
      }
      p_.constant_values_[d] = *v;
      p_.constant_known_[d] = 1;
    }
  }

  // A call of a constant function (f(x) : ...) with numbers for arguments is
  // replaced by its value, as Radiance does; unless the function reads what
  // the host supplies (its value could not be known now) or takes functions.
  void foldConstantCalls() {
    for (const int32_t n : constant_calls_) {
      if (node_used_[n] == 0) continue;
      Program::Node& node = p_.nodes_[n];
      const Program::Definition& def = p_.defs_[node.target];
      std::vector<double> args;
      for (int32_t i = 0; i < node.count; ++i) {
        const Program::Node& k = p_.nodes_[p_.kids_[node.first + i]];
        if (k.op != Op::number) break;
        args.push_back(k.value);
      }
      if (static_cast<int32_t>(args.size()) != node.count) continue;
      if (std::any_of(def.function_params.begin(), def.function_params.end(), [](int32_t a) { return a >= 0; })) {
        continue;
      }
      std::vector<char> seen(asts_.size(), 0);
      if (hostDependency(node.target, seen) >= 0) continue;
      const std::optional<double> v =
          evaluateNow(p_, [&](Context& c) { return call(p_, c, FunctionId{node.target}, args); });
      if (!v) {
        if (st_.lenient) continue;
        failAtNode(n, "bad constant expression");
      }
      node.op = Op::number;
      node.value = *v;
      node.count = 0;
    }
  }

  // Sums and products with a number, and host calls of a number, become
  // one node (fewer evaluation steps; the same arithmetic).
  void fuse() {
    for (Program::Node& node : p_.nodes_) {
      if (node.op != Op::add && node.op != Op::mul && node.op != Op::host_call) continue;
      if (node.op == Op::host_call) {
        if (node.count == 1 && isNumber(p_.kids_[node.first])) {
          node.op = Op::host_call_number;
          node.value = p_.nodes_[p_.kids_[node.first]].value;
          node.count = 0;
        }
        continue;
      }
      int32_t* k = p_.kids_.data() + node.first;
      const bool left = isNumber(k[0]);
      const bool right = isNumber(k[1]);
      if (left == right) continue;  // both numbers cannot be: they were folded
      node.value = p_.nodes_[left ? k[0] : k[1]].value;
      if (left) std::swap(k[0], k[1]);
      node.count = 1;
      node.op = node.op == Op::add ? Op::add_number : Op::mul_number;
    }
  }

  Program& p_;
  const ProgramBuilder::State& st_;
  bool check_everything_;
  std::deque<std::vector<Definition>> parsed_;
  std::deque<Definition> expression_defs_;
  std::unordered_map<std::string, int32_t> def_index_;
  std::unordered_map<std::string, int32_t> host_index_;
  std::unordered_map<std::string, int32_t> host_function_index_;
  std::vector<Ast> named_;
  std::vector<std::string> names_;
  std::vector<std::optional<Ast>> expression_asts_;
  std::map<int, Ast> outputs_;
  std::vector<Ast> asts_;
  std::vector<Uses> uses_;
  std::vector<std::pair<int32_t, int32_t>> node_range_;
  std::vector<int32_t> constant_calls_;
  std::vector<std::pair<int32_t, std::string>> roots_;
  std::vector<uint8_t> reachable_;
  std::vector<std::string> root_where_;
  std::vector<uint8_t> node_used_;
  int32_t current_ = 0;
  int32_t file_ = 0;
  const std::string* context_ = nullptr;
  const std::vector<std::string>* params_ = nullptr;
  bool in_function_ = false;
  bool flatten_ = false;
  bool changed_ = false;
  // The operands of each sum or product node built by chain().
  std::unordered_map<int32_t, std::vector<int32_t>> chains_;
};

Program ProgramBuilder::build() && {
  Program program;
  Linker linker(program, *state_, false);
  linker.run();
  return program;
}

Program Program::compile(std::span<const Source> sources, std::span<const std::string> host_variables) {
  // Every definition is checked, and a source added twice is read twice.
  ProgramBuilder::State state;
  state.sources.assign(sources.begin(), sources.end());
  state.hosts.assign(host_variables.begin(), host_variables.end());
  Program program;
  Linker linker(program, state, true);
  linker.run();
  return program;
}

void Program::fail(int32_t node, const std::string& reason) const {
  const Place& pl = places_[nodes_[node].where];
  throw CalError(files_[pl.file], pl.line, pl.column, reason);
}

namespace {
int32_t lookup(const std::vector<Program::Definition>& defs, std::string_view name, bool function) {
  for (size_t i = 0; i < defs.size(); ++i) {
    if (!defs[i].name.empty() && defs[i].name == name && defs[i].is_function == function) {
      return static_cast<int32_t>(i);
    }
  }
  return -1;
}
}  // namespace

VariableId Program::variable(std::string_view name) const {
  const int32_t i = lookup(defs_, name, false);
  if (i < 0) throw std::out_of_range("cal: no variable " + std::string(name));
  return VariableId{i};
}

FunctionId Program::function(std::string_view name) const {
  const int32_t i = lookup(defs_, name, true);
  if (i < 0) throw std::out_of_range("cal: no function " + std::string(name));
  return FunctionId{i};
}

HostId Program::host(std::string_view name) const {
  const auto it = std::find(host_names_.begin(), host_names_.end(), name);
  if (it == host_names_.end()) throw std::out_of_range("cal: no host variable " + std::string(name));
  return HostId{static_cast<int32_t>(it - host_names_.begin())};
}

bool Program::readsHost(HostId h) const { return host_reads_.at(static_cast<size_t>(h.index)) != 0; }

bool Program::callsHostFunction(HostFunctionId f) const {
  return host_calls_.at(static_cast<size_t>(f.index)) != 0;
}

HostFunctionId Program::hostFunction(std::string_view name) const {
  for (size_t i = 0; i < host_functions_.size(); ++i) {
    if (host_functions_[i].name == name) return HostFunctionId{static_cast<int32_t>(i)};
  }
  throw std::out_of_range("cal: no host function " + std::string(name));
}

bool Program::hasVariable(std::string_view name) const { return lookup(defs_, name, false) >= 0; }
bool Program::hasFunction(std::string_view name) const { return lookup(defs_, name, true) >= 0; }

int Program::parameterCount(FunctionId f) const { return defs_.at(static_cast<size_t>(f.index)).params; }

bool Program::present(ExpressionId e) const { return expressions_.at(static_cast<size_t>(e.index)).definition >= 0; }

const std::string& Program::where(ExpressionId e) const { return expressions_.at(static_cast<size_t>(e.index)).where; }

}  // namespace cal
