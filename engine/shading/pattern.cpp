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
#include "rad/data_file.h"
#include "rad/font.h"
#include "rad/picture.h"
#include "rad/picture_data.h"
#include "rad/raypath.h"
#include "rad/spectral_picture.h"
#include "rad/spectrum.h"
#include "rad/text_layout.h"

namespace engine {
namespace {

using parser::Type;

// The ray variables every function sees, in the order of Radiance's
// channels ($1..$27 in func.c), then the variables function materials set
// (setbrdfunc(); 0 for patterns): what Patterns supplies as host variables.
enum Channel : int {
  kDx, kDy, kDz, kNx, kNy, kNz, kPx, kPy, kPz, kT, kRdot, kS, kTx, kTy, kTz,
  kIx, kIy, kIz, kJx, kJy, kJz, kKx, kKy, kKz, kTs, kLu, kLv,
  kNxP, kNyP, kNzP, kRdotP, kCrP, kCgP, kCbP, kDxA, kDyA, kDzA, kChannelCount
};
constexpr std::array<const char*, kChannelCount> kChannelNames{
    "Dx", "Dy", "Dz", "Nx", "Ny", "Nz", "Px",  "Py",    "Pz",  "T",   "Rdot", "S",
    "Tx", "Ty", "Tz", "Ix", "Iy", "Iz", "Jx",  "Jy",    "Jz",  "Kx",  "Ky",   "Kz",
    "Ts", "Lu", "Lv", "NxP", "NyP", "NzP", "RdotP", "CrP", "CgP", "CbP", "DxA", "DyA", "DzA"};
static_assert(kChannelCount == Patterns::kHostCount);

// The ray variables a program reads: bit i for channel (host variable) i.
using ChannelMask = std::uint64_t;
constexpr ChannelMask kAllChannels = ~ChannelMask{0};
static_assert(kChannelCount <= 64);

// Whether `reads` has any of the channels first .. first + count - 1.
constexpr bool readsAny(ChannelMask reads, int first, int count = 1) {
  return ((reads >> first) & ((ChannelMask{1} << count) - 1)) != 0;
}

// The visible band Radiance samples spectra over (WLPART[3], WLPART[0]) and
// its number of samples for a spectral function (MAXCSAMP), at least a
// twelfth of the band wide (a quarter of a third, with three components).
constexpr double kShortestWavelength = 380, kLongestWavelength = 780;
constexpr int kSpectralSamples = 24;
constexpr double kMinSpectralStep = 0.25 / 3 * (kLongestWavelength - kShortestWavelength);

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

// One pattern, texture or mixture, ready to evaluate: where its values come
// from (expressions, a data set or picture looked up at coordinates the
// expressions give, a text's glyphs, a constant) and what they do.
struct Patterns::Step {
  enum class Kind : std::uint8_t { brightness, color, texture, pattern_mixture, material_mixture };
  enum class Source : std::uint8_t {
    function, data, picture, text, constant, spectral_function, spectral_data, spectral_picture
  };
  Kind kind = Kind::brightness;
  Source source = Source::function;
  // function: the values; data, picture: the coordinates (a picture's u, v).
  std::array<cal::ExpressionId, rad::kMaxDataDimensions> expressions{};
  std::int8_t expression_count = 0;
  std::int8_t value_count = 1;  // 1 (brightness, mixture coefficient) or 3
  // data: one set per value (the same set may repeat); picture: one set of
  // three channels; spectral_data, spectral_picture: one set, its last axis
  // the wavelength.
  std::array<const rad::DataSet*, 3> data{};
  // Applied to what data and pictures give (none: the values themselves);
  // per value, whether it takes one argument (that value's channel, or the
  // first) or all three.
  std::array<cal::FunctionRef, 3> functions{};
  std::array<bool, 3> takes_all{};
  std::array<bool, 3> own_arity{};       // the function's own count decides (else it is fixed)
  std::array<std::int8_t, 3> function_arg{};  // the string argument naming it
  std::int8_t function_count = 0;
  bool one_takes_own_channel = false;    // one argument: its own channel (colordata), else the first
  // text: the layout, and the values inside and outside the glyphs.
  const rad::TextLayout* text = nullptr;
  rad::Color foreground, background;
  // constant: the colour (spectrum, specfile); spectral_function: the band.
  rad::Color constant{1.f, 1.f, 1.f};
  double band_low = 0, band_high = 0;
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
  Builder(const parser::Scene& scene, const std::string& function_path, Patterns::Storage& storage)
      : scene_(scene), function_path_(function_path), storage_(storage) {}

  void loadLibrary() {
    if (library_loaded_) return;
    library_loaded_ = true;
    const auto found = rad::findOnRaypath("rayinit.cal", function_path_);
    if (!found) throw rad::IoError("cannot find function file \"rayinit.cal\" (searched " + function_path_ + ")");
    cal_.addSource({*found, readWhole(*found), ""});
    for (const char* name : kChannelNames) cal_.addHostVariable(name);
    // rtrace's photometry functions (source.cal names them).
    cal_.addHostFunction("source_corr", 2);
    cal_.addHostFunction("source_theta", 1);
    cal_.addHostFunction("source_phi", 1);
  }
  bool libraryLoaded() const { return library_loaded_; }
  std::vector<std::int32_t> chains;  // FunctionCompiler::walkChain()'s

  // The context of an object's function file (string argument `file_arg`).
  std::string loadFunctionFile(const parser::Object& o, std::size_t file_arg) {
    loadLibrary();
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

  // The transform in the string arguments from `first` on (Radiance's
  // getfunc() takes the first word that starts one).
  FunctionTransform transformOf(const parser::Object& o, std::size_t first) {
    FunctionTransform xf;
    std::size_t i = first;
    while (i < o.strings.size() && !isTransformOption(o.strings[i])) ++i;
    if (i >= o.strings.size()) return xf;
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
  cal::FunctionRef function(const parser::Object& o, std::size_t arg, const std::string& context, int arity,
                            bool fewer_allowed = false) {
    return cal_.addFunctionReference(std::string(o.strings[arg]), context, arity, describe(scene_, o), fewer_allowed);
  }

  // A file the primitive names, found along the function path.
  std::string find(const parser::Object& o, std::string_view name, const char* what) {
    const auto found = rad::findOnRaypath(name, function_path_);
    if (!found) fail(scene_, o, std::string("cannot find ") + what + " \"" + std::string(name) + "\"");
    return *found;
  }
  // Data files, pictures and fonts are read once however many primitives
  // use them; their errors name the primitive.
  const rad::DataSet* dataFile(const parser::Object& o, std::string_view name) {
    const std::string path = find(o, name, "data file");
    auto& slot = data_files_[path];
    if (!slot) slot = load(o, [&] { return rad::readDataFilePath(path); });
    return slot;
  }
  const rad::DataSet* picture(const parser::Object& o, std::string_view name) {
    const std::string path = find(o, name, "picture file");
    auto& slot = pictures_[path];
    if (!slot) slot = load(o, [&] { return rad::pictureData(rad::readPictureFile(path), path); });
    return slot;
  }
  const rad::DataSet* spectralPicture(const parser::Object& o, std::string_view name) {
    const std::string path = find(o, name, "hyperspectral picture");
    auto& slot = spectral_pictures_[path];
    if (!slot) slot = load(o, [&] { return rad::spectralPictureData(rad::readSpectralPictureFile(path), path); });
    return slot;
  }
  std::shared_ptr<const rad::Font> font(const parser::Object& o, std::string_view name) {
    const std::string path = find(o, name, "font file");
    auto& slot = fonts_[path];
    if (!slot) {
      try {
        slot = std::make_shared<const rad::Font>(rad::readFontPath(path));
      } catch (const rad::Error& e) {
        fail(scene_, o, e.what());
      }
    }
    return slot;
  }
  std::string textFile(const parser::Object& o, std::string_view name) {
    return readWhole(find(o, name, "text file"));
  }

  cal::Program build() && {
    try {
      return std::move(cal_).build();
    } catch (const cal::CalError& e) {
      throw parser::SceneError(e.what());
    }
  }

 private:
  template <class Read>
  const rad::DataSet* load(const parser::Object& o, Read read) {
    try {
      storage_.data.push_back(std::make_unique<const rad::DataSet>(read()));
    } catch (const rad::Error& e) {
      fail(scene_, o, e.what());
    }
    return storage_.data.back().get();
  }

  const parser::Scene& scene_;
  const std::string& function_path_;
  Patterns::Storage& storage_;
  cal::ProgramBuilder cal_;
  bool library_loaded_ = false;
  std::unordered_map<std::string, bool> loaded_;
  std::unordered_map<std::string, const rad::DataSet*> data_files_, pictures_, spectral_pictures_;
  std::unordered_map<std::string, std::shared_ptr<const rad::Font>> fonts_;
};

}  // namespace pattern_detail

using pattern_detail::Builder;

std::string FunctionCompiler::functionFile(const parser::Object& o, std::size_t file_arg) {
  return builder_->loadFunctionFile(o, file_arg);
}

FunctionTransform FunctionCompiler::transform(const parser::Object& o, std::size_t file_arg) {
  return builder_->transformOf(o, file_arg + 1);
}

cal::ExpressionId FunctionCompiler::expression(const parser::Object& o, std::size_t arg, const std::string& context) {
  builder_->loadLibrary();
  return builder_->expression(o, arg, context);
}

cal::FunctionRef FunctionCompiler::function(const parser::Object& o, std::size_t arg, const std::string& context,
                                            int given) {
  builder_->loadLibrary();
  return builder_->function(o, arg, context, given, true);
}

const rad::DataSet* FunctionCompiler::dataFile(const parser::Object& o, std::size_t arg) {
  return builder_->dataFile(o, o.strings[arg]);
}

void FunctionCompiler::walkChain(std::int32_t modifier) { builder_->chains.push_back(modifier); }

std::string FunctionCompiler::findFile(const parser::Object& o, std::size_t arg, const char* what) {
  return builder_->find(o, o.strings[arg], what);
}

bool Patterns::handles(Type t) {
  switch (t) {
    case Type::brightfunc: case Type::colorfunc: case Type::texfunc: case Type::mixfunc:
    case Type::brightdata: case Type::colordata: case Type::texdata: case Type::mixdata:
    case Type::colorpict: case Type::mixpict:
    case Type::brighttext: case Type::colortext: case Type::mixtext:
    case Type::spectrum: case Type::specfile: case Type::specfunc: case Type::specdata: case Type::specpict:
      return true;
    default:
      return false;
  }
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

  storage_ = std::make_unique<Storage>();
  Builder builder(scene, function_path, *storage_);
  if (materials) {
    FunctionCompiler compiler(builder);
    materials(compiler);
  }
  std::vector<std::int32_t> step_of(objects.size(), -1);
  std::vector<char> walked(objects.size(), 0);
  std::vector<char> reaches(objects.size(), 0);  // 1: no, 2: yes (mixture sides reach a material)

  // The modifier of that name defined last before object `before` (lastmod()).
  const auto last_modifier = [&](std::int32_t before, std::string_view name) {
    for (std::int32_t i = before - 1; i >= 0; --i)
      if (at(i).name == name && parser::isModifier(at(i).type)) return i;
    return parser::kVoid;
  };
  const auto side = [&](std::int32_t mix, std::size_t k) {
    const std::string_view name = at(mix).strings[k];
    if (name == "void") return parser::kVoid;
    const std::int32_t m = last_modifier(mix, name);
    if (m == parser::kVoid) fail(scene, at(mix), "undefined modifier \"" + std::string(name) + "\"");
    return m;
  };

  // Whether shading can reach a material from object m (through patterns and mixtures).
  std::function<bool(std::int32_t)> reaches_material = [&](std::int32_t m) -> bool {
    for (; m != parser::kVoid; m = at(m).modifier) {
      const parser::Object& o = at(m);
      if (o.type == Type::alias && !o.strings.empty()) return o.material != parser::kVoid;
      if (flags(m) & parser::kMaterial) return true;
      if (flags(m) & parser::kMixture) {
        char& r = reaches[static_cast<std::size_t>(m)];
        if (!r) {
          if (o.strings.size() < 2) fail(scene, o, "bad # arguments");
          r = (reaches_material(side(m, 0)) || reaches_material(side(m, 1))) ? 2 : 1;
        }
        if (r == 2) return true;
      }
    }
    return false;
  };

  // The step for a pattern, texture or mixture object (decoded once).
  std::function<std::int32_t(std::int32_t)> step_for;
  // The patterns met walking from m to void; a material there conflicts.
  std::function<void(std::int32_t, std::int32_t, std::vector<std::int32_t>&)> collect =
      [&](std::int32_t m, std::int32_t surface, std::vector<std::int32_t>& out) {
        for (; m != parser::kVoid; m = at(m).modifier) {
          const parser::Object& o = at(m);
          if (o.type == Type::alias) continue;  // a pass-through alias: shading it is shading its target
          if ((flags(m) & parser::kMaterial) || ((flags(m) & parser::kMixture) && reaches_material(m)))
            fail(scene, at(surface), "conflicting material \"" + std::string(o.name) + "\"");
          out.push_back(step_for(m));
        }
      };
  const auto append_chain = [&](const std::vector<std::int32_t>& list, std::int32_t& first, std::int32_t& count) {
    first = static_cast<std::int32_t>(chain_.size());
    count = static_cast<std::int32_t>(list.size());
    chain_.insert(chain_.end(), list.begin(), list.end());
  };

  // A primitive's arguments as Radiance's p_*.c, t_*.c, mx_*.c and text.c
  // read them (string argument positions in their comments).
  const auto decode_step = [&](const parser::Object& o, bool material_mixture) -> Step {
    Step s;
    s.args = o.reals;
    const auto need = [&](std::size_t strings, std::size_t reals = 0) {
      if (o.strings.size() < strings || o.reals.size() < reals) fail(scene, o, "bad # arguments");
    };
    const Step::Kind mix = material_mixture ? Step::Kind::material_mixture : Step::Kind::pattern_mixture;
    std::string context;
    const auto function_file = [&](std::size_t k) { context = builder.loadFunctionFile(o, k); };
    const auto expressions = [&](std::size_t first, std::size_t count) {
      for (std::size_t k = 0; k < count; ++k) s.expressions[k] = builder.expression(o, first + k, context);
      s.expression_count = static_cast<std::int8_t>(count);
      s.transform = builder.transformOf(o, first + count);
    };
    // A fixed number of values is passed as Radiance's funvalue() passes
    // them: a function of fewer parameters takes the first (genssky's sky
    // gives specpict rayinit.cal's noop).
    const auto function = [&](std::size_t arg, int arity) {
      const auto k = static_cast<std::size_t>(s.function_count++);
      s.functions[k] = builder.function(o, arg, context, arity, arity != cal::kOwnArity);
      s.own_arity[k] = arity == cal::kOwnArity;
      s.function_arg[k] = static_cast<std::int8_t>(arg);
    };
    const auto data_sets = [&](std::size_t first, std::size_t count) {
      for (std::size_t k = 0; k < count; ++k) {
        s.data[k] = k > 0 && o.strings[first + k] == o.strings[first] ? s.data[0]
                                                                     : builder.dataFile(o, o.strings[first + k]);
        if (s.data[k]->dimensions() != s.data[0]->dimensions()) fail(scene, o, "dimension error");
      }
      return static_cast<std::size_t>(s.data[0]->dimensions());
    };
    // colorpict and mixpict: the picture (4th), file (5th), u and v (6th, 7th).
    const auto picture_source = [&] {
      need(7);
      s.source = Step::Source::picture;
      s.data[0] = builder.picture(o, o.strings[3]);
      function_file(4), expressions(5, 2);
    };
    switch (o.type) {
      case Type::brightfunc:  // value file xf
        need(2), function_file(1), expressions(0, 1);
        s.transform = builder.transformOf(o, 2);
        break;
      case Type::colorfunc:  // red green blue file xf
      case Type::texfunc:    // dx dy dz file xf
        need(4), function_file(3), expressions(0, 3);
        s.transform = builder.transformOf(o, 4);
        s.kind = o.type == Type::texfunc ? Step::Kind::texture : Step::Kind::color;
        s.value_count = 3;
        break;
      case Type::mixfunc:  // fore back coefficient file xf
        need(4), function_file(3), expressions(2, 1);
        s.transform = builder.transformOf(o, 4);
        s.kind = mix;
        break;
      case Type::brightdata: {  // func data file x1..xn xf
        need(4);
        s.source = Step::Source::data;
        const std::size_t n = data_sets(1, 1);
        need(3 + n), function_file(2), expressions(3, n), function(0, 1);
        break;
      }
      case Type::colordata:  // rfunc gfunc bfunc rdata gdata bdata file x1..xn xf
      case Type::texdata: {  // xfunc yfunc zfunc xdata ydata zdata file x1..xn xf
        need(8);
        s.source = Step::Source::data;
        const std::size_t n = data_sets(3, 3);
        need(7 + n), function_file(6), expressions(7, n);
        for (std::size_t k = 0; k < 3; ++k) function(k, cal::kOwnArity);
        s.kind = o.type == Type::texdata ? Step::Kind::texture : Step::Kind::color;
        s.value_count = 3;
        s.one_takes_own_channel = o.type == Type::colordata;
        break;
      }
      case Type::mixdata: {  // fore back func data file x1..xn xf
        need(6);
        s.source = Step::Source::data;
        const std::size_t n = data_sets(3, 1);
        need(5 + n), function_file(4), expressions(5, n), function(2, 1);
        s.kind = mix;
        break;
      }
      case Type::colorpict:  // rfunc gfunc bfunc picture file u v xf
        picture_source();
        for (std::size_t k = 0; k < 3; ++k) function(k, cal::kOwnArity);
        s.kind = Step::Kind::color;
        s.value_count = 3;
        s.one_takes_own_channel = true;
        break;
      case Type::mixpict:  // fore back func picture file u v xf
        picture_source();
        function(2, cal::kOwnArity);
        s.kind = mix;
        break;
      case Type::brighttext:  // font textfile | font . words..; A R D fg bg [spacing]
      case Type::colortext:   // ... A R D fg(rgb) bg(rgb) [spacing]
      case Type::mixtext: {   // fore back font textfile | fore back font . words..; A R D [spacing]
        const bool mixes = o.type == Type::mixtext;
        const std::size_t font_arg = mixes ? 2 : 0, text_arg = font_arg + 1;
        const std::size_t spacing = mixes ? 9 : o.type == Type::brighttext ? 11 : 15;
        need(text_arg + 1, spacing);
        std::vector<std::string> lines;
        if (o.strings.size() > text_arg + 1) {
          const std::vector<std::string> words(o.strings.begin() + static_cast<std::ptrdiff_t>(text_arg + 1),
                                               o.strings.end());
          lines = rad::textLinesFromWords(words);
        } else {
          lines = rad::textLinesFromFile(builder.textFile(o, o.strings[text_arg]));
        }
        rad::TextPlacement place;
        const auto& r = o.reals;
        place.anchor = Vec3(r[0], r[1], r[2]), place.right = Vec3(r[3], r[4], r[5]), place.down = Vec3(r[6], r[7], r[8]);
        if (r.size() > spacing) place.spacing = r[spacing];
        try {
          storage_->texts.push_back(
              std::make_unique<const rad::TextLayout>(builder.font(o, o.strings[font_arg]), std::move(lines), place));
        } catch (const rad::Error& e) {
          fail(scene, o, e.what());
        }
        s.source = Step::Source::text;
        s.text = storage_->texts.back().get();
        const auto f = [](double v) { return static_cast<float>(v); };
        if (mixes) {
          s.kind = mix;
          s.foreground = {1.f, 1.f, 1.f}, s.background = {0.f, 0.f, 0.f};
        } else if (o.type == Type::brighttext) {
          s.foreground = {f(r[9]), f(r[9]), f(r[9])}, s.background = {f(r[10]), f(r[10]), f(r[10])};
        } else {
          s.kind = Step::Kind::color;
          s.value_count = 3;
          s.foreground = {f(r[9]), f(r[10]), f(r[11])}, s.background = {f(r[12]), f(r[13]), f(r[14])};
        }
        break;
      }
      case Type::spectrum:  // 0 strings; nmA nmB s1 s2 s3 ...
        s.source = Step::Source::constant;
        s.kind = Step::Kind::color;
        try {
          s.constant = rad::spectrumPrimitiveRgb(o.reals);
        } catch (const rad::Error& e) {
          fail(scene, o, e.what());
        }
        break;
      case Type::specfile:  // datafile
        if (o.strings.size() != 1) fail(scene, o, "bad # arguments");
        s.source = Step::Source::constant;
        s.kind = Step::Kind::color;
        try {
          s.constant = rad::specfileRgb(*builder.dataFile(o, o.strings[0]));
        } catch (const rad::Error& e) {
          fail(scene, o, e.what());
        }
        break;
      case Type::specfunc:  // sfunc file xf; nmA nmB ...
        need(2, 2), function_file(1), function(0, 1);
        s.transform = builder.transformOf(o, 2);
        s.source = Step::Source::spectral_function;
        s.kind = Step::Kind::color;
        s.band_low = std::max(std::min(o.reals[0], o.reals[1]), kShortestWavelength);
        s.band_high = std::min(std::max(o.reals[0], o.reals[1]), kLongestWavelength);
        break;
      case Type::specdata: {  // func data file x1..xn-1 xf
        need(4);
        s.source = Step::Source::spectral_data;
        const std::size_t n = data_sets(1, 1);
        if (n < 2) fail(scene, o, "need at least 2-dimensional data");
        need(2 + n), function_file(2), expressions(3, n - 1), function(0, 2);
        s.kind = Step::Kind::color;
        break;
      }
      case Type::specpict:  // func picture file u v xf
        need(5);
        s.source = Step::Source::spectral_picture;
        s.data[0] = builder.spectralPicture(o, o.strings[1]);
        function_file(2), expressions(3, 2), function(0, 2);
        s.kind = Step::Kind::color;
        break;
      default:
        fail(scene, o, "type not supported yet");
    }
    return s;
  };

  step_for = [&](std::int32_t m) -> std::int32_t {
    if (step_of[static_cast<std::size_t>(m)] >= 0) return step_of[static_cast<std::size_t>(m)];
    const parser::Object& o = at(m);
    if (!handles(o.type)) fail(scene, o, "type not supported yet");
    const bool mixture = flags(m) & parser::kMixture;
    Step s = decode_step(o, mixture && reaches_material(m));
    s.object = m;
    const auto index = static_cast<std::int32_t>(steps_.size());
    steps_.push_back(s);
    step_of[static_cast<std::size_t>(m)] = index;
    if (s.kind == Step::Kind::pattern_mixture) {
      std::vector<std::int32_t> fore, back;
      collect(side(m, 0), m, fore);
      collect(side(m, 1), m, back);
      Step& made = steps_[static_cast<std::size_t>(index)];
      append_chain(fore, made.fore_first, made.fore_count);
      append_chain(back, made.back_first, made.back_count);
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
      if ((flags(m) & parser::kMixture) && reaches_material(m)) {
        if (o.modifier != parser::kVoid) fail(scene, o, "inappropriate modifier");
        e.material = m;
        const std::int32_t step = step_for(m);
        mixture_of_[static_cast<std::size_t>(m)] = static_cast<std::int32_t>(mixtures_.size());
        Mixture mix{side(m, 0), side(m, 1), step};
        mixtures_.push_back(mix);
        for (const std::int32_t s : {mix.fore, mix.back})
          if (s != parser::kVoid) walk(s);
        break;
      }
      before.push_back(step_for(m));
      m = o.modifier;
    }
    append_chain(before, e.before_first, e.before_count);
    append_chain(after, e.after_first, e.after_count);
    entries_[static_cast<std::size_t>(start)] = e;
  };

  // Every object a ray can reach shading from: surfaces' modifiers, and the
  // materials themselves (alternates, sources).
  for (std::int32_t i = 0; i < n; ++i) {
    const parser::Object& o = at(i);
    // An instance's modifier shades what is in it (o_instance()).
    if ((parser::isSurface(o.type) || o.type == parser::Type::instance) && o.modifier != parser::kVoid)
      walk(o.modifier);
    else if (flags(i) & parser::kMaterial) walk(i);
  }
  for (const std::int32_t m : builder.chains) walk(m);
  for (std::int32_t i = 0; i < n; ++i)
    if (!walked[static_cast<std::size_t>(i)]) entries_[static_cast<std::size_t>(i)].material = at(i).material;
  if (builder.libraryLoaded()) {
    program_ = std::make_unique<cal::Program>(std::move(builder).build());
    for (int i = 0; i < kChannelCount; ++i)
      if (program_->readsHost(cal::HostId{i})) reads_ |= ChannelMask{1} << i;
    // The photometry functions read the ray variables themselves.
    for (const char* f : {"source_corr", "source_theta", "source_phi"})
      if (program_->callsHostFunction(program_->hostFunction(f))) reads_ = kAllChannels;
  }
  // Which functions take one argument, which three, is known once linked.
  for (Step& s : steps_)
    for (int k = 0; k < s.function_count; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const int arity = program_->callee(s.functions[kk]).arity;
      if (!s.own_arity[kk]) continue;
      const parser::Object& o = objects[static_cast<std::size_t>(s.object)];
      if (arity != 1 && arity != 3)
        fail(scene, o, "function '" + std::string(o.strings[static_cast<std::size_t>(s.function_arg[kk])]) +
                           "' must take 1 or 3 arguments");
      s.takes_all[kk] = arity == 3;
    }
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
  // What the photometry functions read: the evaluation's ray variables,
  // the ray's own cosine and the primitive's real arguments.
  const double* channels = nullptr;
  double rod = 0;
  std::span<const double> args;
};

// func.c's source_corr(v, kind): v (times A1 when there are several real
// arguments) over the emitter's projected area seen along D: 0 none, 1 a flat
// emitter, 2 a box of sides A2 A3 A4, 3 the same seen from nearby, 4 a
// cylinder of diameter A2 and height A3. NaN (a compute error) for a kind it
// does not know or missing arguments.
double sourceCorrection(const ThreadContext& tc, std::span<const double> a) {
  const double* c = tc.channels;
  const auto& r = tc.args;
  double v = a[0];
  if (r.size() > 1) v *= r[0];
  if (v <= 0) return 0;
  const auto arg = [&](std::size_t i) { return r[i - 1]; };
  switch (static_cast<int>(a[1] + .5)) {
    case 0: return v;
    case 1: return v / tc.rod;
    case 2:
      if (r.size() < 4) break;
      return v / (std::abs(c[kDx]) * arg(3) * arg(4) + std::abs(c[kDy]) * arg(2) * arg(4) +
                  std::abs(c[kDz]) * arg(2) * arg(3));
    case 3: {
      if (r.size() < 4) break;
      const double ts = c[kTs];
      double den = 0;
      const std::array<std::array<std::size_t, 3>, 3> sides{{{2, 3, 4}, {3, 2, 4}, {4, 2, 3}}};
      for (int k = 0; k < 3; ++k) {
        const auto& [own, a1, a2] = sides[static_cast<std::size_t>(k)];
        const double d = std::abs(c[kPx + k] - c[kDx + k] * ts) - arg(own) * .5;
        if (d > 0) den += d * arg(a1) * arg(a2);
      }
      return v * ts / den;
    }
    case 4: {
      if (r.size() < 3) break;
      const double dz = std::min(c[kDz], 1.0 - 1e-6);
      return v / (arg(2) * arg(3) * std::sqrt(1 - dz * dz) + .25 * kPi * arg(2) * arg(2) * std::abs(dz));
    }
    default: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// source_theta(): the angle in degrees from the function's -z axis to -D.
double sourceTheta(const ThreadContext& tc) {
  const double dz = tc.channels[kDz];
  return dz >= 1 ? 0 : dz <= -1 ? 180 : 180 / kPi * std::acos(dz);
}

// source_phi(symmetry): the azimuth of -D from +x towards +y in degrees,
// folded for quadrilateral (90) or bilateral (180) symmetry, or whole (360).
double sourcePhi(const ThreadContext& tc, double symmetry) {
  double angle = 180 / kPi * std::atan2(-tc.channels[kDy], -tc.channels[kDx]);
  if (angle < 0) angle += 360;
  switch (static_cast<int>(symmetry + .5)) {
    case 90:
      if (angle >= 180) angle -= 180;
      return angle < 90 ? angle : 180 - angle;
    case 180: return angle < 180 ? angle : 360 - angle;
    case 360: return angle;
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

ThreadContext& threadState(const cal::Program& program, std::uint64_t owner) {
  thread_local ThreadContext tc;
  if (tc.owner != owner) {
    tc.context = std::make_unique<cal::Context>(program, kPatternMaxDepth);
    tc.context->setWarnings({&tc, [](const void* data, std::string_view) {
                               ++static_cast<const ThreadContext*>(data)->warnings;
                             }});
    tc.context->setHostFunction(program.hostFunction("source_corr"),
                                {&tc, [](const void* d, std::span<const double> a) { return sourceCorrection(*static_cast<const ThreadContext*>(d), a); }});
    tc.context->setHostFunction(program.hostFunction("source_theta"),
                                {&tc, [](const void* d, std::span<const double>) { return sourceTheta(*static_cast<const ThreadContext*>(d)); }});
    tc.context->setHostFunction(program.hostFunction("source_phi"),
                                {&tc, [](const void* d, std::span<const double> a) { return sourcePhi(*static_cast<const ThreadContext*>(d), a[0]); }});
    // (The context's host variables stay where they are.)
    tc.channels = tc.context->writeHosts().data();
    tc.owner = owner;
    tc.bound = 0;
  }
  return tc;
}

// Row vectors: a then b.
parser::Transform then(const parser::Transform& a, const parser::Transform& b) {
  parser::Transform r;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) {
      double sum = 0;
      for (std::size_t k = 0; k < 4; ++k) sum += a.m[i][k] * b.m[k][j];
      r.m[i][j] = sum;
    }
  r.scale = a.scale * b.scale;
  return r;
}

// chanvalue(): the ray variables in the function's coordinates, those of
// `reads` (the others are not computed, and keep what c held); the
// channels it does not compute (function materials') are 0.
void channels(const PatternHit& at, const FunctionTransform& xf, std::span<double> c,
              ChannelMask reads = kAllChannels) {
  const Ray& ray = *at.ray;
  const SurfaceHit& hit = *at.hit;
  const auto& m = xf.inverse.m;
  const double sca = xf.inverse.scale;
  const auto set = [&](int first, const auto& value) {
    if (readsAny(reads, first, 3))
      for (int n = 0; n < 3; ++n) c[static_cast<std::size_t>(first + n)] = value(static_cast<std::size_t>(n));
  };
  set(kDx, [&](std::size_t k) {
    return (ray.dir_world[0] * m[0][k] + ray.dir_world[1] * m[1][k] + ray.dir_world[2] * m[2][k]) / sca;
  });
  set(kNx, [&](std::size_t k) {
    return (hit.normal_world[0] * m[0][k] + hit.normal_world[1] * m[1][k] + hit.normal_world[2] * m[2][k]) / sca;
  });
  set(kPx, [&](std::size_t k) {
    return hit.point_world[0] * m[0][k] + hit.point_world[1] * m[1][k] + hit.point_world[2] * m[2][k] + m[3][k];
  });
  set(kTx, [&](std::size_t k) { return m[3][k]; });
  set(kIx, [&](std::size_t k) { return m[0][k] / sca; });
  set(kJx, [&](std::size_t k) { return m[1][k] / sca; });
  set(kKx, [&](std::size_t k) { return m[2][k] / sca; });
  if (readsAny(reads, kT)) c[kT] = (at.eye_distance + hit.t) * sca;
  if (readsAny(reads, kRdot)) c[kRdot] = std::clamp(hit.rod(ray), -1.0, 1.0);
  if (readsAny(reads, kS)) c[kS] = sca;
  if (readsAny(reads, kTs)) c[kTs] = (hit.t + at.shadow_distance) * sca;
  if (readsAny(reads, kLu)) c[kLu] = hit.uv[0];
  if (readsAny(reads, kLv)) c[kLv] = hit.uv[1];
  for (std::size_t i = kLv + 1; i < c.size(); ++i)
    if (readsAny(reads, static_cast<int>(i))) c[i] = 0;
}

}  // namespace

FunctionTransform placedTransform(const FunctionTransform& xf, const SurfaceHit& hit) {
  if (!hit.placement) return xf;
  const FunctionTransform& p = *hit.placement;
  FunctionTransform r;
  r.inverse = then(p.inverse, xf.inverse);  // world to the mesh's coordinates, then to the function's
  r.forward = then(xf.forward, p.forward);
  r.identity = false;
  return r;
}

void Patterns::apply(std::int32_t first, std::int32_t count, const PatternHit& at, PatternState& state) const {
  for (std::int32_t k = 0; k < count; ++k)
    applyStep(steps_[static_cast<std::size_t>(chain_[static_cast<std::size_t>(first + k)])], at, state);
}

bool Patterns::values(const Step& s, const PatternHit& at, std::array<double, 3>& v) const {
  switch (s.source) {
    case Step::Source::constant:
      for (std::size_t k = 0; k < 3; ++k) v[k] = s.constant[static_cast<int>(k)];
      return true;
    case Step::Source::text: {
      // Text is laid out in the object's coordinates (text.c: Radiance's
      // rox, a mesh's or an instance's, applied to the hit point; text has
      // no transform of its own).
      Vec3 p = at.hit->point_world;
      if (at.hit->placement) {
        const auto local = at.hit->placement->inverse.point(p.data());
        p = Vec3(local[0], local[1], local[2]);
      }
      const bool inside = s.text->inText(p);
      for (std::size_t k = 0; k < 3; ++k)
        v[k] = inside ? s.foreground[static_cast<int>(k)] : s.background[static_cast<int>(k)];
      return true;
    }
    default:
      break;
  }
  ThreadContext& tc = threadState(*program_, id_);
  tc.bound = 0;
  cal::Context& context = *tc.context;
  context.setArguments(s.args);
  if (at.hit->placement) channels(at, placedTransform(s.transform, *at.hit), context.writeHosts(), reads_);
  else channels(at, s.transform, context.writeHosts(), reads_);
  tc.rod = at.hit->rod(*at.ray), tc.args = s.args;
  // A warning on the way (a division by zero, a function's argument out of
  // its domain) is a compute error too, as errno makes it in rpict.
  const std::uint64_t warned = tc.warnings;
  const auto count = static_cast<std::size_t>(s.expression_count);
  const std::span<const cal::ExpressionId> expressions(s.expressions.data(), count);
  // A function's values are its expressions'.
  if (s.source == Step::Source::function)
    return cal::evaluate(*program_, context, expressions, std::span<double>(v.data(), count)) == count &&
           tc.warnings == warned;
  std::array<double, rad::kMaxDataDimensions> coords{};
  if (cal::evaluate(*program_, context, expressions, std::span<double>(coords.data(), count)) != count) return false;
  std::array<double, 3> raw{};
  switch (s.source) {
    case Step::Source::data: {
      const std::span<const double> at_coords(coords.data(), static_cast<std::size_t>(s.expression_count));
      for (int k = 0; k < s.value_count; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        raw[kk] = kk > 0 && s.data[kk] == s.data[0] ? raw[0] : rad::dataValue(*s.data[kk], at_coords);
      }
      break;
    }
    case Step::Source::picture: {
      const std::array<double, 2> vu{coords[1], coords[0]};  // the picture's vertical first
      for (int k = 0; k < 3; ++k) raw[static_cast<std::size_t>(k)] = rad::dataValue(*s.data[0], vu, k);
      break;
    }
    case Step::Source::spectral_function: {
      if (s.band_low >= s.band_high) return false;  // no visible wavelength
      const double step = std::max((s.band_high - s.band_low) / kSpectralSamples, kMinSpectralStep);
      const auto n = static_cast<int>((s.band_high - s.band_low) / step + .1);
      std::array<float, kSpectralSamples> samples{};
      for (int i = 0; i < n; ++i) {
        const double wl = s.band_low + (i + .5) * step;
        const double value = cal::call(*program_, context, s.functions[0], std::span<const double>(&wl, 1));
        if (!std::isfinite(value)) return false;
        samples[static_cast<std::size_t>(i)] = static_cast<float>(value);
      }
      const rad::Color rgb = rad::spectrumToRgb(std::span<const float>(samples.data(), static_cast<std::size_t>(n)),
                                                s.band_low, s.band_high);
      for (std::size_t k = 0; k < 3; ++k) v[k] = rgb[static_cast<int>(k)];
      return tc.warnings == warned;
    }
    case Step::Source::spectral_data:
    case Step::Source::spectral_picture: {
      // A picture is looked up at (v, u), its vertical first, and its
      // spectrum taken at the grid's own wavelengths.
      const bool picture = s.source == Step::Source::spectral_picture;
      const std::array<double, 2> vu{coords[1], coords[0]};
      const rad::DataSet spectrum = rad::dataVector(
          *s.data[0], picture ? std::span<const double>(vu)
                              : std::span<const double>(coords.data(), static_cast<std::size_t>(s.expression_count)));
      const rad::SpectrumSamples samples = rad::sampleSpectrum(
          spectrum, picture ? rad::SpectrumValues::points : rad::SpectrumValues::interpolated);
      std::vector<float> values(samples.values.size());
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::array<double, 2> args{samples.values[i], samples.wavelengths[i]};
        const double value = cal::call(*program_, context, s.functions[0], args);
        if (!std::isfinite(value)) return false;
        values[i] = static_cast<float>(value);
      }
      const rad::Color rgb = rad::spectrumToRgb(values, samples.first_edge_nm, samples.last_edge_nm);
      for (std::size_t k = 0; k < 3; ++k) v[k] = rgb[static_cast<int>(k)];
      return tc.warnings == warned;
    }
    default:
      return false;
  }
  // What data and pictures give goes through the primitive's functions.
  for (int k = 0; k < s.value_count; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const std::span<const double> args =
        s.takes_all[kk] ? std::span<const double>(raw) : std::span<const double>(&raw[s.one_takes_own_channel ? kk : 0], 1);
    v[kk] = cal::call(*program_, context, s.functions[kk], args);
    if (!std::isfinite(v[kk])) return false;
  }
  return tc.warnings == warned;
}

void Patterns::applyStep(const Step& s, const PatternHit& at, PatternState& state) const {
  std::array<double, 3> v{};
  // A value that is not a number is Radiance's "compute error": the pattern
  // is then left out.
  if (s.kind == Step::Kind::material_mixture || !values(s, at, v)) return;
  switch (s.kind) {
    case Step::Kind::brightness:
      for (int i = 0; i < 3; ++i) state.color[i] = static_cast<float>(state.color[i] * v[0]);
      return;
    case Step::Kind::color:
      for (int i = 0; i < 3; ++i) state.color[i] = static_cast<float>(state.color[i] * v[static_cast<std::size_t>(i)]);
      return;
    case Step::Kind::texture: {
      Vec3 d(v[0], v[1], v[2]);
      FunctionTransform placed;
      const FunctionTransform& xf = at.hit->placement ? (placed = placedTransform(s.transform, *at.hit)) : s.transform;
      if (!xf.identity) {
        const auto& f = xf.forward.m;
        d = Vec3(d[0] * f[0][0] + d[1] * f[1][0] + d[2] * f[2][0], d[0] * f[0][1] + d[1] * f[1][1] + d[2] * f[2][1],
                 d[0] * f[0][2] + d[1] * f[1][2] + d[2] * f[2][2]);
      }
      state.perturbation += d / xf.forward.scale;
      return;
    }
    case Step::Kind::pattern_mixture: {
      const double coef = std::clamp(v[0], 0.0, 1.0);
      PatternState fore = state, back = state;
      if (coef > kTiny) apply(s.fore_first, s.fore_count, at, fore);
      if (coef < 1.0 - kTiny) apply(s.back_first, s.back_count, at, back);
      state.perturbation = coef * fore.perturbation + (1.0 - coef) * back.perturbation;
      for (int i = 0; i < 3; ++i)
        state.color[i] = static_cast<float>(coef * fore.color[i] + (1.0 - coef) * back.color[i]);
      return;
    }
    case Step::Kind::material_mixture:
      return;
  }
}

double Patterns::mixtureCoefficient(const Mixture& m, const PatternHit& at) const {
  std::array<double, 3> v{};
  return values(steps_[static_cast<std::size_t>(m.step)], at, v) ? v[0] : -1.0;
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
  const Vec3 a = functionDirection(xf, v.source_direction_world);
  for (int i = 0; i < 3; ++i) scope.hosts_[static_cast<std::size_t>(kDxA + i)] = a[i];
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
