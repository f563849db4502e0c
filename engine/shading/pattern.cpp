#include "engine/shading/pattern.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "cal/builder.h"
#include "cal/error.h"
#include "parser/error.h"
#include "rad/error.h"
#include "rad/raypath.h"

namespace engine {
namespace {

using parser::Type;

// The ray variables every function sees, in the order of Radiance's
// channels ($1..$27 in func.c), then the variables function materials set
// (setbrdfunc(); 0 for patterns): what Patterns supplies as host variables.
enum Channel : int {
  kDx, kDy, kDz, kNx, kNy, kNz, kPx, kPy, kPz, kT, kRdot, kS, kTx, kTy, kTz,
  kIx, kIy, kIz, kJx, kJy, kJz, kKx, kKy, kKz, kTs, kLu, kLv,
  kNxP, kNyP, kNzP, kRdotP, kCrP, kCgP, kCbP, kChannelCount
};
constexpr std::array<const char*, kChannelCount> kChannelNames{
    "Dx", "Dy", "Dz", "Nx", "Ny", "Nz", "Px",  "Py",    "Pz",  "T",   "Rdot", "S",
    "Tx", "Ty", "Tz", "Ix", "Iy", "Iz", "Jx",  "Jy",    "Jz",  "Kx",  "Ky",   "Kz",
    "Ts", "Lu", "Lv", "NxP", "NyP", "NzP", "RdotP", "CrP", "CgP", "CbP"};
static_assert(kChannelCount == Patterns::kHostCount);

// Evaluation depth for patterns: well inside a render thread's stack.
constexpr int kPatternMaxDepth = 2000;

// Tells one Patterns' per-thread contexts from another's (a counter, so an
// address reused by a later scene is never mistaken for the old one).
std::atomic<std::uint64_t> next_patterns_id{1};

[[noreturn]] void fail(const parser::Scene& scene, const parser::Object& o, const std::string& what) {
  throw parser::SceneError(scene.place(o), std::string(parser::typeName(o.type)) + " '" + std::string(o.name) +
                                               "': " + what);
}

std::string describe(const parser::Scene& scene, const parser::Object& o) {
  return scene.location(o) + ": " + std::string(parser::typeName(o.type)) + " '" + std::string(o.name) + "'";
}

// Radiance's isxfopt(): the word that starts a transform.
bool isTransformOption(std::string_view w) {
  if (w.size() < 2 || w[0] != '-') return false;
  if ((w[1] == 't' || w[1] == 's' || w[1] == 'i') && w.size() == 2) return true;
  return (w[1] == 'r' || w[1] == 'm') && w.size() == 3 && w[2] >= 'x' && w[2] <= 'z';
}

// The inverse of an xform transform (row vectors: p' = p m + t).
parser::Transform invert(const parser::Transform& f) {
  const auto& m = f.m;
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  parser::Transform r;
  if (det == 0) return r;
  auto& a = r.m;
  a[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  a[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  a[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  a[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
  a[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  a[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  a[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
  a[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  a[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  for (int j = 0; j < 3; ++j)
    a[3][j] = -(m[3][0] * a[0][j] + m[3][1] * a[1][j] + m[3][2] * a[2][j]);
  a[0][3] = a[1][3] = a[2][3] = 0;
  a[3][3] = 1;
  r.scale = f.scale != 0 ? 1.0 / f.scale : 1.0;
  return r;
}

std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw rad::IoError("cannot open function file \"" + path + "\"");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw rad::IoError("cannot read function file \"" + path + "\"");
  return s.str();
}

}  // namespace

// One pattern, texture or mixture, ready to evaluate.
struct Patterns::Step {
  enum class Kind : std::uint8_t { brightness, color, texture, pattern_mixture, material_mixture };
  Kind kind = Kind::brightness;
  std::array<cal::ExpressionId, 3> expressions{};
  FunctionTransform transform;
  std::span<const double> args;
  std::int32_t object = -1;
  // pattern_mixture: each side's patterns (indices into chain_).
  std::int32_t fore_first = 0, fore_count = 0, back_first = 0, back_count = 0;
};

namespace pattern_detail {

// Collects everything the scene's functions need, then compiles it once.
class Builder {
 public:
  Builder(const parser::Scene& scene, const std::string& function_path)
      : scene_(scene), function_path_(function_path) {}

  // rayinit.cal and the host variables, before anything else is compiled.
  void loadLibrary() {
    if (library_loaded_) return;
    library_loaded_ = true;
    const auto found = rad::findOnRaypath("rayinit.cal", function_path_);
    if (!found) throw rad::IoError("cannot find function file \"rayinit.cal\" (searched " + function_path_ + ")");
    cal_.addSource({*found, readWhole(*found), ""});
    for (const char* name : kChannelNames) hosts_.push_back(cal_.addHostVariable(name));
  }

  // The context of an object's function file (string argument `file_arg`).
  std::string loadFunctionFile(const parser::Object& o, std::size_t file_arg) {
    const std::string_view file = o.strings[file_arg];
    if (file == ".") return "";
    const std::string context = cal::contextForFile(file);
    if (loaded_.emplace(context, true).second) {
      const auto found = rad::findOnRaypath(file, function_path_);
      if (!found) fail(scene_, o, "cannot find function file \"" + std::string(file) + "\"");
      cal_.addSource({*found, readWhole(*found), context});
    }
    return context;
  }

  // The transform after the function file (string arguments from `file_arg` + 1).
  FunctionTransform transformOf(const parser::Object& o, std::size_t file_arg) {
    FunctionTransform xf;
    std::size_t i = file_arg + 1;
    while (i < o.strings.size() && !isTransformOption(o.strings[i])) ++i;
    if (i == o.strings.size()) return xf;
    std::vector<std::string> words(o.strings.begin() + static_cast<std::ptrdiff_t>(i), o.strings.end());
    const std::size_t used = parser::parseTransform(words, 0, xf.forward);
    if (used != words.size()) fail(scene_, o, "bad transform");
    xf.forward.scale = std::abs(xf.forward.scale);
    xf.inverse = invert(xf.forward);
    xf.identity = false;
    return xf;
  }

  cal::ExpressionId expression(const parser::Object& o, std::size_t arg, const std::string& context) {
    return cal_.addExpression(std::string(o.strings[arg]), context, describe(scene_, o));
  }

  cal::FunctionRef function(const parser::Object& o, std::size_t arg, const std::string& context, int given) {
    return cal_.addFunctionReference(std::string(o.strings[arg]), context, given, describe(scene_, o), true);
  }

  bool libraryLoaded() const { return library_loaded_; }

  cal::Program build() && {
    try {
      return std::move(cal_).build();
    } catch (const cal::CalError& e) {
      throw parser::SceneError(e.what());
    }
  }

 private:
  const parser::Scene& scene_;
  const std::string& function_path_;
  cal::ProgramBuilder cal_;
  std::vector<cal::HostId> hosts_;
  std::unordered_map<std::string, bool> loaded_;
  bool library_loaded_ = false;
};

}  // namespace pattern_detail

using pattern_detail::Builder;

std::string FunctionCompiler::functionFile(const parser::Object& o, std::size_t file_arg) {
  builder_->loadLibrary();
  return builder_->loadFunctionFile(o, file_arg);
}

FunctionTransform FunctionCompiler::transform(const parser::Object& o, std::size_t file_arg) {
  return builder_->transformOf(o, file_arg);
}

cal::ExpressionId FunctionCompiler::expression(const parser::Object& o, std::size_t arg, const std::string& context) {
  builder_->loadLibrary();
  return builder_->expression(o, arg, context);
}

cal::FunctionRef FunctionCompiler::function(const parser::Object& o, std::size_t arg, const std::string& context,
                                            int given) {
  builder_->loadLibrary();
  return builder_->function(o, arg, context, given);
}

bool Patterns::handles(Type t) {
  return t == Type::brightfunc || t == Type::colorfunc || t == Type::texfunc || t == Type::mixfunc;
}

Patterns::~Patterns() = default;
Patterns::Patterns(Patterns&&) noexcept = default;
Patterns& Patterns::operator=(Patterns&&) noexcept = default;

Patterns::Patterns(const parser::Scene& scene, const std::string& function_path,
                   const std::function<void(FunctionCompiler&)>& materials)
    : scene_(&scene), id_(next_patterns_id.fetch_add(1)) {
  const auto& objects = scene.objects();
  const auto n = static_cast<std::int32_t>(objects.size());
  entries_.resize(objects.size());
  mixture_of_.assign(objects.size(), -1);
  const auto at = [&](std::int32_t i) -> const parser::Object& { return objects[static_cast<std::size_t>(i)]; };
  const auto flags = [&](std::int32_t i) { return parser::typeInfo(at(i).type).flags; };

  Builder builder(scene, function_path);
  if (materials) {
    FunctionCompiler compiler(builder);
    materials(compiler);
  }
  std::vector<std::int32_t> step_of(objects.size(), -1);
  std::vector<char> walked(objects.size(), 0);
  std::vector<char> reaches(objects.size(), 0);  // 1: no, 2: yes (mixture sides reach a material)

  // The modifier of that name defined last before object `before` (lastmod()).
  const auto lastModifier = [&](std::int32_t before, std::string_view name) {
    for (std::int32_t i = before - 1; i >= 0; --i)
      if (at(i).name == name && parser::isModifier(at(i).type)) return i;
    return parser::kVoid;
  };
  const auto side = [&](std::int32_t mix, std::size_t k) {
    const std::string_view name = at(mix).strings[k];
    if (name == "void") return parser::kVoid;
    const std::int32_t m = lastModifier(mix, name);
    if (m == parser::kVoid) fail(scene, at(mix), "undefined modifier \"" + std::string(name) + "\"");
    return m;
  };

  // Whether shading can reach a material from object m (through patterns and mixtures).
  std::function<bool(std::int32_t)> reachesMaterial = [&](std::int32_t m) -> bool {
    for (; m != parser::kVoid; m = at(m).modifier) {
      const parser::Object& o = at(m);
      if (o.type == Type::alias && !o.strings.empty()) return o.material != parser::kVoid;
      if (flags(m) & parser::kMaterial) return true;
      if (o.type == Type::mixfunc) {
        char& r = reaches[static_cast<std::size_t>(m)];
        if (!r) {
          if (o.strings.size() < 4) fail(scene, o, "bad # arguments");
          r = (reachesMaterial(side(m, 0)) || reachesMaterial(side(m, 1))) ? 2 : 1;
        }
        if (r == 2) return true;
      }
    }
    return false;
  };

  // The step for a pattern, texture or mixture object (decoded once).
  std::function<std::int32_t(std::int32_t)> stepFor;
  // The patterns met walking from m to void; a material there conflicts.
  std::function<void(std::int32_t, std::int32_t, std::vector<std::int32_t>&)> collect =
      [&](std::int32_t m, std::int32_t surface, std::vector<std::int32_t>& out) {
        for (; m != parser::kVoid; m = at(m).modifier) {
          const parser::Object& o = at(m);
          if (o.type == Type::alias) continue;  // a pass-through alias: shading it is shading its target
          if ((flags(m) & parser::kMaterial) || (o.type == Type::mixfunc && reachesMaterial(m)))
            fail(scene, at(surface), "conflicting material \"" + std::string(o.name) + "\"");
          out.push_back(stepFor(m));
        }
      };
  const auto appendChain = [&](const std::vector<std::int32_t>& list, std::int32_t& first, std::int32_t& count) {
    first = static_cast<std::int32_t>(chain_.size());
    count = static_cast<std::int32_t>(list.size());
    chain_.insert(chain_.end(), list.begin(), list.end());
  };

  stepFor = [&](std::int32_t m) -> std::int32_t {
    if (step_of[static_cast<std::size_t>(m)] >= 0) return step_of[static_cast<std::size_t>(m)];
    const parser::Object& o = at(m);
    if (!handles(o.type)) fail(scene, o, "type not supported yet");
    builder.loadLibrary();
    Step s;
    s.object = m;
    s.args = o.reals;
    std::size_t file_arg = 0;
    switch (o.type) {
      case Type::brightfunc: file_arg = 1, s.kind = Step::Kind::brightness; break;
      case Type::colorfunc: file_arg = 3, s.kind = Step::Kind::color; break;
      case Type::texfunc: file_arg = 3, s.kind = Step::Kind::texture; break;
      default: file_arg = 3, s.kind = reachesMaterial(m) ? Step::Kind::material_mixture : Step::Kind::pattern_mixture;
    }
    if (o.strings.size() <= file_arg) fail(scene, o, "bad # arguments");
    const std::string context = builder.loadFunctionFile(o, file_arg);
    s.transform = builder.transformOf(o, file_arg);
    switch (s.kind) {
      case Step::Kind::brightness: s.expressions[0] = builder.expression(o, 0, context); break;
      case Step::Kind::color:
      case Step::Kind::texture:
        for (std::size_t k = 0; k < 3; ++k) s.expressions[k] = builder.expression(o, k, context);
        break;
      case Step::Kind::pattern_mixture:
      case Step::Kind::material_mixture: s.expressions[0] = builder.expression(o, 2, context); break;
    }
    const auto index = static_cast<std::int32_t>(steps_.size());
    steps_.push_back(s);
    step_of[static_cast<std::size_t>(m)] = index;
    if (s.kind == Step::Kind::pattern_mixture) {
      std::vector<std::int32_t> fore, back;
      collect(side(m, 0), m, fore);
      collect(side(m, 1), m, back);
      Step& made = steps_[static_cast<std::size_t>(index)];
      appendChain(fore, made.fore_first, made.fore_count);
      appendChain(back, made.back_first, made.back_count);
    }
    return index;
  };

  // rayshade()'s walk from object `start`.
  std::function<void(std::int32_t)> walk = [&](std::int32_t start) {
    if (walked[static_cast<std::size_t>(start)]) return;
    walked[static_cast<std::size_t>(start)] = 1;
    Entry e;
    std::vector<std::int32_t> before, after;
    for (std::int32_t m = start; m != parser::kVoid;) {
      const parser::Object& o = at(m);
      if (o.type == Type::alias) {
        if (o.strings.empty() || o.material == parser::kVoid) {
          m = o.modifier;
          continue;
        }
        // A copy of a material with this alias's own modifiers.
        e.material = o.material;
        collect(o.modifier, start, after);
        break;
      }
      if (flags(m) & parser::kMaterial) {
        e.material = m;
        collect(o.modifier, start, after);
        break;
      }
      if (o.type == Type::mixfunc && reachesMaterial(m)) {
        if (o.modifier != parser::kVoid) fail(scene, o, "inappropriate modifier");
        e.material = m;
        const std::int32_t step = stepFor(m);
        mixture_of_[static_cast<std::size_t>(m)] = static_cast<std::int32_t>(mixtures_.size());
        Mixture mix{side(m, 0), side(m, 1), step};
        mixtures_.push_back(mix);
        for (const std::int32_t s : {mix.fore, mix.back})
          if (s != parser::kVoid) walk(s);
        break;
      }
      before.push_back(stepFor(m));
      m = o.modifier;
    }
    appendChain(before, e.before_first, e.before_count);
    appendChain(after, e.after_first, e.after_count);
    entries_[static_cast<std::size_t>(start)] = e;
  };

  // Every object a ray can reach shading from: surfaces' modifiers, and the
  // materials themselves (alternates, sources).
  for (std::int32_t i = 0; i < n; ++i) {
    const parser::Object& o = at(i);
    if (parser::isSurface(o.type) && o.modifier != parser::kVoid) walk(o.modifier);
    else if (flags(i) & parser::kMaterial) walk(i);
  }
  for (std::int32_t i = 0; i < n; ++i)
    if (!walked[static_cast<std::size_t>(i)]) entries_[static_cast<std::size_t>(i)].material = at(i).material;
  if (builder.libraryLoaded()) program_ = std::make_unique<cal::Program>(std::move(builder).build());
}

const Patterns::Mixture* Patterns::mixture(std::int32_t material) const {
  if (material < 0) return nullptr;
  const std::int32_t k = mixture_of_[static_cast<std::size_t>(material)];
  return k < 0 ? nullptr : &mixtures_[static_cast<std::size_t>(k)];
}

namespace {

// The calling thread's evaluation context for one Patterns, what it was
// last set up for (a MaterialScope's token, 0 for anything else) and the
// warnings its evaluations have given.
struct ThreadContext {
  std::uint64_t owner = 0;
  std::unique_ptr<cal::Context> context;
  std::uint64_t bound = 0;
  std::uint64_t next_token = 0;
  mutable std::uint64_t warnings = 0;
};

ThreadContext& threadState(const cal::Program& program, std::uint64_t owner) {
  thread_local ThreadContext tc;
  if (tc.owner != owner) {
    tc.context = std::make_unique<cal::Context>(program, kPatternMaxDepth);
    tc.context->setWarnings({&tc, [](const void* data, std::string_view) {
                               ++static_cast<const ThreadContext*>(data)->warnings;
                             }});
    tc.owner = owner;
    tc.bound = 0;
  }
  return tc;
}

// The context for a pattern's evaluation (which leaves no MaterialScope set up).
cal::Context& threadContext(const cal::Program& program, std::uint64_t owner) {
  ThreadContext& tc = threadState(program, owner);
  tc.bound = 0;
  return *tc.context;
}

// chanvalue(): the ray variables in the function's coordinates.
void channels(const PatternHit& at, const FunctionTransform& xf, std::array<double, kChannelCount>& c) {
  const Ray& ray = *at.ray;
  const SurfaceHit& hit = *at.hit;
  const auto& m = xf.inverse.m;
  const double sca = xf.inverse.scale;
  for (int n = 0; n < 3; ++n) {
    const auto k = static_cast<std::size_t>(n);
    c[static_cast<std::size_t>(kDx + n)] =
        (ray.dir_world[0] * m[0][k] + ray.dir_world[1] * m[1][k] + ray.dir_world[2] * m[2][k]) / sca;
    c[static_cast<std::size_t>(kNx + n)] =
        (hit.normal_world[0] * m[0][k] + hit.normal_world[1] * m[1][k] + hit.normal_world[2] * m[2][k]) / sca;
    c[static_cast<std::size_t>(kPx + n)] =
        hit.point_world[0] * m[0][k] + hit.point_world[1] * m[1][k] + hit.point_world[2] * m[2][k] + m[3][k];
    c[static_cast<std::size_t>(kTx + n)] = m[3][k];
    c[static_cast<std::size_t>(kIx + n)] = m[0][k] / sca;
    c[static_cast<std::size_t>(kJx + n)] = m[1][k] / sca;
    c[static_cast<std::size_t>(kKx + n)] = m[2][k] / sca;
  }
  c[kT] = (at.eye_distance + hit.t) * sca;
  c[kRdot] = std::clamp(hit.rod(ray), -1.0, 1.0);
  c[kS] = sca;
  c[kTs] = (hit.t + at.shadow_distance) * sca;
  c[kLu] = c[kLv] = 0;
}

}  // namespace

void Patterns::apply(std::int32_t first, std::int32_t count, const PatternHit& at, PatternState& state) const {
  for (std::int32_t k = 0; k < count; ++k)
    applyStep(steps_[static_cast<std::size_t>(chain_[static_cast<std::size_t>(first + k)])], at, state);
}

void Patterns::applyStep(const Step& s, const PatternHit& at, PatternState& state) const {
  cal::Context& context = threadContext(*program_, id_);
  std::array<double, kChannelCount> c{};
  channels(at, s.transform, c);
  context.setArguments(s.args);
  context.setHosts(c);
  // A value that is not a number is Radiance's "compute error": the
  // pattern is then left out.
  switch (s.kind) {
    case Step::Kind::brightness: {
      const double v = cal::evaluate(*program_, context, s.expressions[0]);
      if (!std::isfinite(v)) return;
      for (int i = 0; i < 3; ++i) state.color[i] = static_cast<float>(state.color[i] * v);
      return;
    }
    case Step::Kind::color: {
      std::array<double, 3> v{};
      for (std::size_t i = 0; i < 3; ++i) {
        v[i] = cal::evaluate(*program_, context, s.expressions[i]);
        if (!std::isfinite(v[i])) return;
      }
      for (int i = 0; i < 3; ++i) state.color[i] = static_cast<float>(state.color[i] * v[static_cast<std::size_t>(i)]);
      return;
    }
    case Step::Kind::texture: {
      Vec3 d;
      for (int i = 0; i < 3; ++i) {
        d[i] = cal::evaluate(*program_, context, s.expressions[static_cast<std::size_t>(i)]);
        if (!std::isfinite(d[i])) return;
      }
      if (!s.transform.identity) {
        const auto& f = s.transform.forward.m;
        d = Vec3(d[0] * f[0][0] + d[1] * f[1][0] + d[2] * f[2][0], d[0] * f[0][1] + d[1] * f[1][1] + d[2] * f[2][1],
                 d[0] * f[0][2] + d[1] * f[1][2] + d[2] * f[2][2]);
      }
      state.perturbation += d / s.transform.forward.scale;
      return;
    }
    case Step::Kind::pattern_mixture: {
      double coef = cal::evaluate(*program_, context, s.expressions[0]);
      if (!std::isfinite(coef)) return;
      coef = std::clamp(coef, 0.0, 1.0);
      PatternState fore = state, back = state;
      if (coef > kTiny) apply(s.fore_first, s.fore_count, at, fore);
      if (coef < 1.0 - kTiny) apply(s.back_first, s.back_count, at, back);
      state.perturbation = coef * fore.perturbation + (1.0 - coef) * back.perturbation;
      for (int i = 0; i < 3; ++i)
        state.color[i] = static_cast<float>(coef * fore.color[i] + (1.0 - coef) * back.color[i]);
      return;
    }
    case Step::Kind::material_mixture: return;
  }
}

double Patterns::mixtureCoefficient(const Mixture& m, const PatternHit& at) const {
  const Step& s = steps_[static_cast<std::size_t>(m.step)];
  cal::Context& context = threadContext(*program_, id_);
  std::array<double, kChannelCount> c{};
  channels(at, s.transform, c);
  context.setArguments(s.args);
  context.setHosts(c);
  const double coef = cal::evaluate(*program_, context, s.expressions[0]);
  return std::isfinite(coef) ? coef : -1.0;
}

Patterns::MaterialScope Patterns::materialScope(const PatternHit& at, const FunctionTransform& xf,
                                                std::span<const double> args, const MaterialVariables& v) const {
  MaterialScope scope;
  scope.patterns_ = this;
  scope.args_ = args;
  channels(at, xf, scope.hosts_);
  const Vec3 n = functionDirection(xf, v.perturbed_normal_world);
  scope.hosts_[kNxP] = n[0];
  scope.hosts_[kNyP] = n[1];
  scope.hosts_[kNzP] = n[2];
  scope.hosts_[kRdotP] = v.perturbed_dot;
  for (int i = 0; i < 3; ++i) scope.hosts_[static_cast<std::size_t>(kCrP + i)] = v.color[i];
  scope.token_ = ++threadState(*program_, id_).next_token;
  return scope;
}

void Patterns::MaterialScope::bind() {
  ThreadContext& tc = threadState(*patterns_->program_, patterns_->id_);
  if (tc.bound == token_) return;
  tc.context->setArguments(args_);
  tc.context->setHosts(hosts_);
  tc.bound = token_;
}

double Patterns::MaterialScope::value(cal::ExpressionId e) {
  bind();
  ThreadContext& tc = threadState(*patterns_->program_, patterns_->id_);
  const std::uint64_t before = tc.warnings;
  const double v = cal::evaluate(*patterns_->program_, *tc.context, e);
  return tc.warnings == before && std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
}

double Patterns::MaterialScope::call(cal::FunctionRef f, std::span<const double> values) {
  bind();
  ThreadContext& tc = threadState(*patterns_->program_, patterns_->id_);
  const std::uint64_t before = tc.warnings;
  const double v = cal::call(*patterns_->program_, *tc.context, f, values);
  return tc.warnings == before && std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace engine
