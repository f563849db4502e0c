#pragma once
// Per-material parameters, decoded once from the scene's real arguments so
// that shading a hit is an index and a std::visit, never a string lookup.
// scene-format.md §4 gives the argument lists and their meaning.
#include <array>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "engine/ray.h"
#include "engine/shading/anisotropic.h"
#include "engine/shading/pattern.h"
#include "engine/shading/wgmd.h"
#include "parser/scene.h"
#include "rad/color.h"
#include "rad/data_file.h"

namespace engine {

// plastic, metal, trans (normal.c's model, scene-format.md §4.1).
struct NormalMaterial {
  rad::Color color;           // C, reflectance 0..1 per channel
  double specularity = 0;     // spec
  double roughness2 = 0;      // alpha^2 = rough^2
  double transmissivity = 0;  // trans only: T (6th real)
  double trans_specular = 0;  // trans only: Ts (7th real)
  bool metal = false;         // coloured specular
  bool has_transmission = false;  // type trans
};

// glass: a thin pane (§4.2).
struct GlassMaterial {
  rad::Color transmissivity;   // per channel, clamped >= 1e-15 when any is > 1e-15
  double refractive_index = 1.52;
  bool opaque = false;         // all transmissivities <= 1e-15: blocks shadow rays
};

// How a material's optional alternate (illum, mirror: 1 string) is set.
inline constexpr std::int32_t kNoAlternate = -2;   // no string argument
inline constexpr std::int32_t kVoidAlternate = -1; // the string is "void"

struct MirrorMaterial {
  rad::Color color;
  std::int32_t alternate = kNoAlternate;  // object index of the alternate material
};

enum class EmitterKind : std::uint8_t { light, illum, glow, spotlight };

// light, illum, glow, spotlight (§4.5).
struct EmitterMaterial {
  EmitterKind kind = EmitterKind::light;
  rad::Color radiance;       // W/sr/m^2 per channel
  double glow_radius = 0;    // glow: maxrad, world units
  // spotlight: solid angle of the cone (sr), unit aim, focal length (|aim|).
  double spot_solid_angle = 0;
  Vec3 spot_aim_world{0, 0, 0};
  double spot_focal_length = 0;
  std::int32_t alternate = kNoAlternate;  // illum only
};

// plasfunc, metfunc, transfunc and plasdata, metdata, transdata (Radiance's
// m_brdf2): a diffuse part from the colour, and a specular part towards
// light sources only, the function `brdf` of the direction to the source
// (x, y, z in the function's coordinates) and its solid angle. The data kinds
// give it first the value of their data file at coordinates that functions
// of the same direction and solid angle compute. No specular rays are
// traced: the specular share of the reflectance goes with the ambient.
struct FunctionMaterial {
  enum class Kind : std::uint8_t { plastic, metal, trans };
  Kind kind = Kind::plastic;
  rad::Color color;
  double specularity = 0;     // rspec: A4
  double transmissivity = 0;  // trans: A5 (1 - rspec), transfunc only
  double trans_specular = 0;  // tspec: trans A6
  std::span<const double> args;  // every real argument, for arg(n)
  FunctionTransform transform;
  cal::FunctionRef brdf;      // called with (x, y, z, omega), the data kinds' with (value, x, y, z, omega)
  const rad::DataSet* data = nullptr;  // the data kinds' data file (Patterns owns it)
  std::array<cal::FunctionRef, rad::kMaxDataDimensions> coordinates{};  // one per dimension, of (x, y, z, omega)
};

// BRTDfunc (Radiance's m_brdf): specular reflection and transmission rays
// whose colours are expressions, a directional part towards light sources
// (one function per channel of the direction and solid angle), and diffuse
// reflection (front and back) and transmission.
struct BrtdfMaterial {
  std::array<cal::ExpressionId, 3> reflection{};    // rrefl grefl brefl
  std::array<cal::ExpressionId, 3> transmission{};  // rtrns gtrns btrns
  // rbrtd gbrtd bbrtd: each channel's function, or, as Radiance spares the
  // work, the value of an earlier channel naming the same function (`same`
  // its index, else -1), or 0 when the string is "0" (`zero`).
  std::array<cal::FunctionRef, 3> directional{};
  std::array<std::int8_t, 3> same{-1, -1, -1};
  std::array<bool, 3> zero{};
  bool directional_given = false;  // the first function string does not start with '0'
  bool transparent = false;        // a transmission string other than "0" (Radiance's istransp)
  rad::Color front_diffuse, back_diffuse, transmitted_diffuse;
  std::span<const double> args;
  FunctionTransform transform;
};

using MaterialParams = std::variant<std::monostate, NormalMaterial, GlassMaterial, MirrorMaterial, EmitterMaterial,
                                    FunctionMaterial, BrtdfMaterial, AnisoMaterial, AshikMaterial, WgmdMaterial>;

// The decoded material of every scene object: material objects (and aliases
// standing for one) have theirs, every other object std::monostate. Only
// the materials are stored, beside one index per object, since a
// MaterialParams is a few hundred bytes and most objects of a large scene
// are surfaces.
class MaterialTable {
 public:
  const MaterialParams& operator[](std::size_t object) const {
    const std::int32_t slot = slot_[object];
    return slot < 0 ? kNone : params_[static_cast<std::size_t>(slot)];
  }
  std::size_t size() const { return slot_.size(); }

 private:
  friend MaterialTable buildMaterials(const parser::Scene& scene, FunctionCompiler& functions);
  static const MaterialParams kNone;
  std::vector<std::int32_t> slot_;  // per object: index into params_, or -1
  std::vector<MaterialParams> params_;
};

// Decodes every material of the scene. Throws parser::SceneError for the
// first object the engine cannot render and for bad argument counts.
// Function materials compile their expressions and functions with
// `functions`.
MaterialTable buildMaterials(const parser::Scene& scene, FunctionCompiler& functions);

// Radiance's istransp(): a material rays may see through (rpict -i passes
// through it; a mirror's alternate of this kind is shown to every ray).
bool isTransparent(const MaterialParams& m);

// Radiance's spotout() for a local spotlight: true when the emission
// direction (from the source towards the receiver, unit) lies outside the cone.
inline bool outsideSpot(const EmitterMaterial& m, const Vec3& emit_dir_world) {
  return m.spot_solid_angle < 2.0 * 3.14159265358979323846 * (1.0 - m.spot_aim_world.dot(emit_dir_world));
}

}  // namespace engine
