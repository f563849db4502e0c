#pragma once
// Patterns, textures and mixtures (Radiance's p_func.c, p_data.c, t_func.c,
// t_data.c, mx_func.c, mx_data.c, text.c and raytexture()/raymixture()):
// what modifies a material's colour and normal from hit to hit, decoded once
// from the scene. Every function file and expression is compiled into one
// cal::Program, and every data file, picture and font read, when the scene
// is loaded (so undefined names and missing files are reported then, naming
// the object, never at the first ray).
//
// The chain a ray meets is Radiance's: from a surface's modifier, patterns
// and textures apply until a material or a mixture of materials is reached
// (rayshade()'s loop); the material then applies its own modifiers
// (raytexture()) when it shades. Each object's walk is done here once: an
// Entry lists the patterns met before the material ("before") and the
// material's own ("after").
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "cal/program.h"
#include "engine/ray.h"
#include "parser/scene.h"
#include "parser/xform.h"
#include "rad/data_file.h"
#include "rad/text_layout.h"
#include "rad/color.h"

namespace engine {

// What patterns and textures leave on a ray (Radiance's pcol and pert).
struct PatternState {
  rad::Color color{1.f, 1.f, 1.f};
  Vec3 perturbation{0, 0, 0};
};

// Where a pattern is evaluated: the ray, its hit and the path lengths the
// ray variables T and Ts need.
struct PatternHit {
  const Ray* ray = nullptr;
  const SurfaceHit* hit = nullptr;
  double eye_distance = 0;     // from the view point to the ray's origin (T's part before this ray)
  double shadow_distance = 0;  // along the shadow ray's earlier segments, 0 for other rays
};

// A function's coordinate transform (Radiance's XF pair): `inverse` takes
// world coordinates to the function's, `forward` the other way.
struct FunctionTransform {
  parser::Transform inverse;
  parser::Transform forward;
  bool identity = true;
};

// A function's transform as it applies at a hit: on a mesh triangle's own
// material (hit.placement), the mesh's transform comes first, as Radiance's
// rox makes it.
FunctionTransform placedTransform(const FunctionTransform& xf, const SurfaceHit& hit);

// A direction in a function's coordinates (the ray variables' D and N, the
// light directions function materials are given): chanvalue()'s rule.
inline Vec3 functionDirection(const FunctionTransform& xf, const Vec3& d) {
  const auto& m = xf.inverse.m;
  const double s = xf.inverse.scale;
  return {(d[0] * m[0][0] + d[1] * m[1][0] + d[2] * m[2][0]) / s, (d[0] * m[0][1] + d[1] * m[1][1] + d[2] * m[2][1]) / s,
          (d[0] * m[0][2] + d[1] * m[1][2] + d[2] * m[2][2]) / s};
}

// The variables function materials add to the ray's (Radiance's
// setbrdfunc()): NxP NyP NzP, the perturbed normal facing the ray; RdotP,
// its cosine with the ray; CrP CgP CbP, the material's colour times its
// patterns'; and the prisms' DxA DyA DzA (m_direct's), the direction to the
// light source a shadow ray is after (zero for other rays).
struct MaterialVariables {
  Vec3 perturbed_normal_world{0, 0, 1};
  double perturbed_dot = 0;
  rad::Color color{1.f, 1.f, 1.f};
  Vec3 source_direction_world{0, 0, 0};
};

namespace pattern_detail {
class Builder;
}

// What function materials (plasfunc, metfunc, transfunc, BRTDfunc, the data
// kinds) compile into the scene's one program, while Patterns is made.
// Errors are parser::SceneErrors naming the object (at once, or when the
// program is linked) and rad::IoErrors for files that cannot be read.
class FunctionCompiler {
 public:
  // Loads the function file that string argument `file_arg` names (once per
  // context; "." is no file) and gives the context its names are in.
  std::string functionFile(const parser::Object& o, std::size_t file_arg);
  // The transform after the function file (from string argument file_arg + 1).
  FunctionTransform transform(const parser::Object& o, std::size_t file_arg);
  // String argument `arg` as an expression in `context`.
  cal::ExpressionId expression(const parser::Object& o, std::size_t arg, const std::string& context);
  // The function string argument `arg` names, called with `given` values
  // (funvalue(): a function of fewer parameters takes the first ones).
  cal::FunctionRef function(const parser::Object& o, std::size_t arg, const std::string& context, int given);
  // The data file string argument `arg` names, read once however many use
  // it, kept as long as the Patterns.
  const rad::DataSet* dataFile(const parser::Object& o, std::size_t arg);
  // Asks for the pattern chain from object `modifier` (patterns and
  // textures only) to have its Patterns::Entry, as a material's own
  // modifier has: WGMDfunc's independent modifiers.
  void walkChain(std::int32_t modifier);
  // Where the file string argument `arg` names is found (along the function
  // path); an error naming the object, calling it `what`, when nowhere.
  std::string findFile(const parser::Object& o, std::size_t arg, const char* what);

 private:
  friend class Patterns;
  explicit FunctionCompiler(pattern_detail::Builder& builder) : builder_(&builder) {}
  pattern_detail::Builder* builder_;
};

class Patterns {
 public:
  // The host variables every function is given: the ray variables and the
  // MaterialVariables.
  static constexpr std::size_t kHostCount = 37;

  // Throws parser::SceneError (an object's bad arguments, an undefined
  // modifier) and rad::IoError (a function file that cannot be found or
  // read); cal errors become SceneErrors naming the object.
  // `function_path` is where function files are looked for (RAYPATH
  // semantics, the toolchain's library last). `materials`, when given, is
  // called first, to compile the function materials' expressions and
  // functions into the same program.
  Patterns(const parser::Scene& scene, const std::string& function_path,
           const std::function<void(FunctionCompiler&)>& materials = {});
  ~Patterns();
  Patterns(Patterns&&) noexcept;
  Patterns& operator=(Patterns&&) noexcept;

  // How shading reaches a material from an object (a surface's modifier, a
  // mixture's side, an alternate material).
  struct Entry {
    std::int32_t material = parser::kVoid;  // a material or a mixture of materials; kVoid: none
    std::int32_t before_first = 0, before_count = 0;
    std::int32_t after_first = 0, after_count = 0;
  };
  const Entry& entry(std::int32_t object) const { return entries_[static_cast<std::size_t>(object)]; }
  // Whether the scene has any pattern, texture or mixture at all.
  bool any() const { return !steps_.empty(); }

  // Applies the patterns of an entry (before the material, or the
  // material's own) to `state`.
  void applyBefore(const Entry& e, const PatternHit& at, PatternState& state) const {
    apply(e.before_first, e.before_count, at, state);
  }
  void applyAfter(const Entry& e, const PatternHit& at, PatternState& state) const {
    apply(e.after_first, e.after_count, at, state);
  }

  // A mixture of materials (mixfunc whose sides reach a material).
  struct Mixture {
    std::int32_t fore = parser::kVoid, back = parser::kVoid;  // entry objects (kVoid: void)
    std::int32_t step = -1;                                     // its coefficient's step
  };
  // The mixture a material index stands for, or null.
  const Mixture* mixture(std::int32_t material) const;
  double mixtureCoefficient(const Mixture& m, const PatternHit& at) const;

  // A function material's evaluations at a hit, as Radiance's setbrdfunc()
  // prepares them: the ray variables (`at`) in the material's coordinates
  // (`xf`, from placedTransform()),
  // its real arguments for arg(n) and the MaterialVariables. The values are
  // set in the calling thread's context when first needed and again after
  // anything else was evaluated there (a source's pattern between two source
  // samples), so that evaluations in between share cached variables.
  class MaterialScope {
   public:
    MaterialScope() = default;  // evaluates nothing until one from materialScope() is assigned
    // NaN when the evaluation is not a number or warned (a division by
    // zero, a domain error): Radiance's "compute error".
    double value(cal::ExpressionId e);
    double call(cal::FunctionRef f, std::span<const double> values);

   private:
    friend class Patterns;
    void bind();
    const Patterns* patterns_ = nullptr;
    std::span<const double> args_;
    std::array<double, kHostCount> hosts_{};
    std::uint64_t token_ = 0;
  };
  MaterialScope materialScope(const PatternHit& at, const FunctionTransform& xf, std::span<const double> args,
                              const MaterialVariables& v) const;

  // The types this file renders.
  static bool handles(parser::Type t);

  // What the decoded steps point into: data sets (data files, pictures as
  // data) and text layouts, owned here and shared by the steps that use them.
  struct Storage {
    std::vector<std::unique_ptr<const rad::DataSet>> data;
    std::vector<std::unique_ptr<const rad::TextLayout>> texts;
  };

 private:
  struct Step;
  // The values a step gives at a hit (one or three); false for Radiance's
  // "compute error".
  bool values(const Step& s, const PatternHit& at, std::array<double, 3>& v) const;
  void apply(std::int32_t first, std::int32_t count, const PatternHit& at, PatternState& state) const;
  void applyStep(const Step& s, const PatternHit& at, PatternState& state) const;

  const parser::Scene* scene_ = nullptr;
  std::unique_ptr<cal::Program> program_;
  std::unique_ptr<Storage> storage_;
  std::vector<Entry> entries_;
  std::vector<std::int32_t> chain_;  // step indices referenced by entries
  std::vector<Step> steps_;
  std::vector<Mixture> mixtures_;
  std::vector<std::int32_t> mixture_of_;  // per object: index into mixtures_, or -1
  std::uint64_t id_ = 0;                  // tells this program's per-thread contexts from another's
  std::uint64_t reads_ = 0;               // the ray variables the program reads (bit i: host variable i)
};

}  // namespace engine
