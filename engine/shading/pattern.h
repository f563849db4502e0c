#pragma once
// Patterns, textures and mixtures (Radiance's p_func.c, t_func.c, mx_func.c
// and raytexture()/raymixture()): what modifies a material's colour and
// normal from hit to hit, decoded once from the scene, with every function
// file and expression compiled into one cal::Program when the scene is
// loaded (so undefined names and missing files are reported then, naming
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
#include <memory>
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

class Patterns {
 public:
  // Throws parser::SceneError (an object's bad arguments, an undefined
  // modifier) and rad::IoError (a function file that cannot be found or
  // read); cal errors become SceneErrors naming the object.
  // `function_path` is where function files are looked for (RAYPATH
  // semantics, the toolchain's library last).
  Patterns(const parser::Scene& scene, const std::string& function_path);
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
