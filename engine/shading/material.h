#pragma once
// Per-material parameters, decoded once from the scene's real arguments so
// that shading a hit is an index and a std::visit, never a string lookup.
// scene-format.md §4 gives the argument lists and their meaning.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <variant>
#include <vector>

#include "bsdf/bsdf.h"
#include "engine/ray.h"
#include "engine/shading/anisotropic.h"
#include "engine/shading/clip_set.h"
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

// dielectric and interface (Radiance's m_dielectric): a boundary between two
// media, each with its transmission per unit distance (Radiance's
// primaries; 1 is clear). `inside` is the medium behind the surface normal,
// `outside` (interface only; a dielectric's outside is the surrounding
// medium the ray already travels in) the one in front of it. `index` is the
// inside's refractive index over the outside's: a dielectric's n + h/500
// (Hartmann's formula at Radiance's mean wavelength of 500 nm), an
// interface's n1/n2. Radiance's dispersion (its DISPERSE build option) is
// not modelled: the CMake build of Radiance does not enable it either.
struct DielectricMaterial {
  rad::Color inside;
  rad::Color outside;
  double index = 1.0;
  bool interface = false;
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

// mist (Radiance's m_mist): the boundary of a volume whose extinction adds
// to the medium inside it, with its own albedo and eccentricity when given,
// and the light sources whose light scatters inside it (object names, a
// relayed source as "mirror>source"; resolved once the sources are known).
struct MistMaterial {
  rad::Color extinction{0.f, 0.f, 0.f};
  rad::Color albedo{0.f, 0.f, 0.f};
  double eccentricity = 0;
  bool has_extinction = false, has_albedo = false, has_eccentricity = false;
  std::span<const std::string_view> source_names;
  std::int32_t sources = -1;  // index of its list in RayEngine's table
};

// BSDF and aBSDF (Radiance's m_bsdf.c): a BSDF from an XML file (bsdf/),
// oriented by an up vector, plus optional diffuse colours added to its
// Lambertian parts. BSDF's thickness (an expression, like the up vector's
// components) makes it a proxy that lets view and shadow rays through.
struct BsdfMaterial {
  std::shared_ptr<const bsdf::Bsdf> data;  // shared by every material naming the same file
  bool aperture = false;                   // aBSDF
  bool thickness_given = false;            // BSDF (aBSDF has none)
  bool proxy = false;                      // BSDF whose thickness is written other than "0" (isBSDFproxy())
  cal::ExpressionId thickness{};
  std::array<cal::ExpressionId, 3> up{};
  rad::Color front_diffuse, back_diffuse, transmitted_diffuse;  // added to the file's
  std::span<const double> args;
  FunctionTransform transform;
};

// antimatter (Radiance's m_clip): the modifiers it cuts, as clip_set.h's
// slots, and the material it shows from inside what it cuts (its first
// string when that is not "void"). clip_set.h gives the rules.
struct AntimatterMaterial {
  ClipMask clipped = 0;
  std::int32_t inside_modifier = parser::kVoid;  // object index of the first modifier, or kVoid
};

// prism1, prism2 (Radiance's m_direct; prism.h): one or two redirections,
// each a coefficient and a direction (expressions of the function file).
struct PrismMaterial {
  int count = 1;
  std::array<std::array<cal::ExpressionId, 4>, 2> redirections{};  // coefficient, dx, dy, dz
  std::span<const double> args;
  FunctionTransform transform;
};

using MaterialParams = std::variant<std::monostate, NormalMaterial, GlassMaterial, MirrorMaterial, EmitterMaterial,
                                    FunctionMaterial, BrtdfMaterial, DielectricMaterial, MistMaterial,
                                    AntimatterMaterial, AnisoMaterial, AshikMaterial, PrismMaterial, BsdfMaterial,
                                    WgmdMaterial>;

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
  // The clip_set.h slot of a modifier some antimatter names, else -1 (also
  // for kVoid and when the scene has no antimatter).
  int clipSlot(std::int32_t modifier) const {
    if (clip_slot_.empty() || modifier < 0) return -1;
    return clip_slot_[static_cast<std::size_t>(modifier)];
  }

 private:
  friend MaterialTable buildMaterials(const parser::Scene& scene, FunctionCompiler& functions);
  static const MaterialParams kNone;
  std::vector<std::int32_t> slot_;  // per object: index into params_, or -1
  std::vector<MaterialParams> params_;
  std::vector<std::int8_t> clip_slot_;  // per object, once an antimatter is read (then a count)
};

// Decodes antimatter object `object` (antimatter.cpp), giving slots in
// `clip_slots` (per object, -1 none, then how many are given) to the modifiers it names. Throws
// parser::SceneError naming it for no modifier, an undefined one or too many
// clipped modifiers in the scene.
AntimatterMaterial decodeAntimatter(const parser::Scene& scene, std::size_t object,
                                    std::vector<std::int8_t>& clip_slots);

// Decodes every material of the scene. Throws parser::SceneError for the
// first object the engine cannot render and for bad argument counts.
// Function materials compile their expressions and functions with
// `functions`.
MaterialTable buildMaterials(const parser::Scene& scene, FunctionCompiler& functions);

// Radiance's istransp(): a material rays may see through (rpict -i passes
// through it; a mirror's alternate of this kind is shown to every ray).
bool isTransparent(const MaterialParams& m);

// Radiance's isBSDFproxy(): a BSDF whose thickness argument is any text but
// "0" (rpict -i passes through it as through a transparent material).
bool isBsdfProxy(const MaterialParams& m);

// Radiance's spotout() for a local spotlight: true when the emission
// direction (from the source towards the receiver, unit) lies outside the cone.
inline bool outsideSpot(const EmitterMaterial& m, const Vec3& emit_dir_world) {
  return m.spot_solid_angle < 2.0 * 3.14159265358979323846 * (1.0 - m.spot_aim_world.dot(emit_dir_world));
}

}  // namespace engine
