#include "parser/gen_functions.h"

#include <optional>

#include "cal/builder.h"
#include "cal/error.h"
#include "cal/program.h"

namespace parser {
namespace {

// The spline functions of genrev, genworm and gensurf: f(p0, p1, p2, p3, t)
// between the first and last points, summed as the real ones sum them.
double hermite(const void*, std::span<const double> a) {
  const double t = a[4];
  return a[0] * ((2.0 * t - 3.0) * t * t + 1.0) + a[1] * (-2.0 * t + 3.0) * t * t +
         a[2] * ((t - 2.0) * t + 1.0) * t + a[3] * (t - 1.0) * t * t;
}

double bezier(const void*, std::span<const double> a) {
  const double t = a[4];
  return a[0] * (1. + t * (-3. + t * (3. - t))) + a[1] * 3. * t * (1. + t * (-2. + t)) +
         a[2] * 3. * t * t * (1. - t) + a[3] * t * t * t;
}

double bspline(const void*, std::span<const double> a) {
  const double t = a[4];
  return a[0] * (1. / 6. + t * (-1. / 2. + t * (1. / 2. - 1. / 6. * t))) +
         a[1] * (2. / 3. + t * t * (-1. + 1. / 2. * t)) +
         a[2] * (1. / 6. + t * (1. / 2. + t * (1. / 2. - 1. / 2. * t))) + a[3] * (1. / 6. * t * t * t);
}

void collect(const void* data, std::string_view message) {
  static_cast<std::vector<std::string>*>(const_cast<void*>(data))->emplace_back(message);
}

}  // namespace

struct GeneratorFunctions::State {
  std::string program;
  cal::ProgramBuilder builder;
  cal::HostFunctionId splines[3];
  std::vector<cal::FunctionRef> functions;
  std::vector<cal::ExpressionId> values;
  std::optional<cal::Program> linked;
  std::unique_ptr<cal::Context> context;
  std::vector<std::string>* warnings = nullptr;
  // Per defined function: its role ("x(t)") and the length of what its
  // definition puts before the expression ("x`SYS(t)=").
  std::vector<std::pair<std::string, int>> definitions;

  // A message of the cal library; in a function's definition, located in
  // the command line's expression: "x(t): column 5: unexpected ...".
  [[noreturn]] void fail(const cal::CalError& e) const {
    for (const auto& [role, offset] : definitions) {
      if (e.file() == role && e.line() == 1 && e.column() > offset)
        throw SceneError(role + ": column " + std::to_string(e.column() - offset) + ": " + e.reason());
    }
    throw SceneError(e.what());
  }

  cal::Context& use(std::vector<std::string>& sink) {
    if (warnings != &sink) {
      warnings = &sink;
      context->setWarnings({&sink, collect});
    }
    return *context;
  }
};

GeneratorFunctions::GeneratorFunctions(std::string program) : state_(std::make_unique<State>()) {
  state_->program = std::move(program);
  state_->splines[0] = state_->builder.addHostFunction("hermite", 5);
  state_->splines[1] = state_->builder.addHostFunction("bezier", 5);
  state_->splines[2] = state_->builder.addHostFunction("bspline", 5);
}
GeneratorFunctions::~GeneratorFunctions() = default;
GeneratorFunctions::GeneratorFunctions(GeneratorFunctions&&) noexcept = default;
GeneratorFunctions& GeneratorFunctions::operator=(GeneratorFunctions&&) noexcept = default;

void GeneratorFunctions::addDefinitions(const std::string& text) {
  state_->builder.addSource({"-e", text, ""}, false);
}

void GeneratorFunctions::addFile(const GeneratorInput& in, const std::string& name) {
  std::optional<FoundFile> file = findFunctionFile(in, name);
  if (!file) throw GeneratorFailure(state_->program + ": cannot find file '" + name + "'");
  state_->builder.addSource({file->path, std::move(file->text), ""}, false);
}

bool GeneratorFunctions::takeOption(const std::vector<std::string>& av, std::size_t& i, const GeneratorInput& in) {
  if (i + 1 >= av.size()) return false;
  if (av[i] == "-e") {
    addDefinitions(av[++i]);
  } else if (av[i] == "-f") {
    addFile(in, av[++i]);
  } else {
    return false;
  }
  return true;
}

int GeneratorFunctions::defineFunction(const std::string& role, const std::string& params,
                                       const std::string& expression) {
  // A name no definition of the user's can take (a context of its own), as
  // the real ones define theirs ("X`SYS").
  const std::string name = role.substr(0, role.find('(')) + "`SYS";
  const std::string head = name + "(" + params + ")=";
  state_->definitions.emplace_back(role, static_cast<int>(head.size()));
  state_->builder.addSource({role, head + expression + ";", ""}, false);
  const int arity = params.find(',') == std::string::npos ? 1 : 2;
  state_->functions.push_back(state_->builder.addFunctionReference(name, "", arity, role));
  return static_cast<int>(state_->functions.size()) - 1;
}

int GeneratorFunctions::addValue(const std::string& role, const std::string& expression) {
  state_->values.push_back(state_->builder.addExpression(expression, "", role));
  return static_cast<int>(state_->values.size()) - 1;
}

void GeneratorFunctions::build() {
  try {
    state_->linked.emplace(std::move(state_->builder).build());
  } catch (const cal::CalError& e) {
    state_->fail(e);
  }
  state_->context = std::make_unique<cal::Context>(*state_->linked);
  state_->context->setHostFunction(state_->splines[0], {nullptr, hermite});
  state_->context->setHostFunction(state_->splines[1], {nullptr, bezier});
  state_->context->setHostFunction(state_->splines[2], {nullptr, bspline});
}

double GeneratorFunctions::value(int handle, std::vector<std::string>& warnings) {
  try {
    return cal::evaluate(*state_->linked, state_->use(warnings), state_->values[static_cast<std::size_t>(handle)]);
  } catch (const cal::CalError& e) {
    state_->fail(e);
  }
}

double GeneratorFunctions::call(int handle, std::span<const double> args, std::vector<std::string>& warnings) {
  try {
    return cal::call(*state_->linked, state_->use(warnings), state_->functions[static_cast<std::size_t>(handle)],
                     args);
  } catch (const cal::CalError& e) {
    state_->fail(e);
  }
}

bool GeneratorFunctions::definesFunction(const std::string& name, int arity) const {
  const cal::Program& p = *state_->linked;
  return p.hasFunction(name) && p.parameterCount(p.function(name)) == arity;
}

double GeneratorFunctions::callNamed(const std::string& name, std::span<const double> args,
                                     std::vector<std::string>& warnings) {
  try {
    return cal::call(*state_->linked, state_->use(warnings), state_->linked->function(name), args);
  } catch (const cal::CalError& e) {
    state_->fail(e);
  }
}

}  // namespace parser
