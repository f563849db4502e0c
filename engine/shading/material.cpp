#include "engine/shading/material.h"

#include <array>
#include <cmath>
#include <map>
#include <string>

#include "engine/medium.h"
#include "bsdf/bsdf_file.h"
#include "parser/error.h"
#include "rad/error.h"

namespace engine {
namespace {

using parser::Type;

// Every type the engine renders today (patterns, textures and mixtures are
// engine/shading/pattern.h's); the scene names the first other one used.
constexpr std::array kSupported{
    Type::polygon, Type::cone,    Type::sphere, Type::ring,     Type::cylinder, Type::cup,   Type::bubble,
    Type::tube,    Type::instance, Type::mesh,  Type::alias,    Type::plastic,  Type::metal, Type::glass,
    Type::trans,   Type::glow,    Type::source, Type::light,    Type::illum,    Type::spotlight, Type::mirror,
    Type::brightfunc, Type::colorfunc, Type::texfunc, Type::mixfunc, Type::brightdata, Type::colordata,
    Type::texdata, Type::mixdata, Type::colorpict, Type::mixpict, Type::brighttext, Type::colortext,
    Type::mixtext, Type::spectrum, Type::specfile, Type::specfunc, Type::specdata, Type::specpict,
    Type::plasfunc, Type::metfunc, Type::transfunc, Type::BRTDfunc, Type::plasdata, Type::metdata, Type::transdata,
    Type::plastic2, Type::metal2, Type::trans2, Type::ashik2, Type::WGMDfunc,
    Type::BSDF, Type::aBSDF,
    Type::dielectric, Type::interface, Type::mist,
    Type::antimatter, Type::prism1, Type::prism2,
};

// The colour in real arguments first .. first + 2.
rad::Color colorOf(const parser::Object& o, std::size_t first = 0) {
  return {static_cast<float>(o.reals[first]), static_cast<float>(o.reals[first + 1]),
          static_cast<float>(o.reals[first + 2])};
}

[[noreturn]] void fail(const parser::Scene& scene, const parser::Object& o, const std::string& what) {
  throw parser::SceneError(scene.place(o), std::string(parser::typeName(o.type)) + " '" +
                                               std::string(o.name) + "': " + what);
}

// The material an illum or mirror string argument names: Radiance looks the
// name up as a modifier; "void" means "no material" (pass the ray through).
std::int32_t alternateOf(const parser::Scene& scene, const parser::Object& o) {
  if (o.strings.empty()) return kNoAlternate;
  if (o.strings[0] == "void") return kVoidAlternate;
  const std::int32_t m = scene.findModifier(o.strings[0]);
  if (m == parser::kVoid) fail(scene, o, "undefined alternate material '" + std::string(o.strings[0]) + "'");
  const std::int32_t material = scene.objects()[static_cast<std::size_t>(m)].material;
  return material == parser::kVoid ? kVoidAlternate : material;
}

// plasfunc, metfunc, transfunc: 2+ brdf funcfile [transform], 0, 4+ (6+ for
// transfunc) red green blue rspec [trans tspec] A..; the data kinds' strings
// are 3+n+ brdf datafile funcfile x1 .. xn [transform] (m_brdf2's checks).
FunctionMaterial decodeFunction(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions) {
  FunctionMaterial m;
  m.kind = o.type == Type::metfunc || o.type == Type::metdata       ? FunctionMaterial::Kind::metal
           : o.type == Type::transfunc || o.type == Type::transdata ? FunctionMaterial::Kind::trans
                                                                     : FunctionMaterial::Kind::plastic;
  const bool trans = m.kind == FunctionMaterial::Kind::trans;
  const bool data = parser::typeInfo(o.type).flags & parser::kData;
  if (o.strings.size() < (data ? 4u : 2u) || o.reals.size() < (trans ? 6u : 4u)) fail(scene, o, "bad # arguments");
  m.color = colorOf(o);
  m.specularity = o.reals[3];
  if (trans) {
    m.transmissivity = o.reals[4] * (1.0 - m.specularity);
    m.trans_specular = m.transmissivity * o.reals[5];
  }
  m.args = o.reals;
  const std::size_t file_arg = data ? 2 : 1;
  const std::string context = functions.functionFile(o, file_arg);
  m.transform = functions.transform(o, file_arg);
  if (data) {
    m.data = functions.dataFile(o, 1);
    const auto dimensions = static_cast<std::size_t>(m.data->dimensions());
    if (o.strings.size() < 3 + dimensions)
      fail(scene, o, "bad # arguments: a coordinate function for each of the data file's " +
                         std::to_string(dimensions) + " dimensions");
    for (std::size_t i = 0; i < dimensions; ++i) m.coordinates[i] = functions.function(o, 3 + i, context, 4);
  }
  m.brdf = functions.function(o, 0, context, data ? 5 : 4);
  return m;
}

// BSDF: 6+ thick BSDFfile ux uy uz funcfile [transform]; aBSDF: 5+ BSDFfile
// ux uy uz funcfile [transform]; both 0, then 0, 3, 6 or 9 reals: front,
// back and transmitted diffuse colours (m_bsdf()'s checks). Each file is
// read once however many materials name it; its errors name the material.
BsdfMaterial decodeBsdf(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions,
                        std::map<std::string, std::shared_ptr<const bsdf::Bsdf>>& files) {
  BsdfMaterial m;
  m.aperture = o.type == Type::aBSDF;
  const std::size_t first = m.aperture ? 0 : 1;  // the file's argument
  if (o.strings.size() < first + 5 || o.reals.size() > 9 || o.reals.size() % 3 != 0) fail(scene, o, "bad # arguments");
  const std::string context = functions.functionFile(o, first + 4);
  m.transform = functions.transform(o, first + 4);
  m.thickness_given = !m.aperture;
  if (m.thickness_given) m.thickness = functions.expression(o, 0, context);
  // Radiance compares the text, not the value: "0.0" makes a proxy too.
  m.proxy = m.thickness_given && o.strings[0] != "0";
  for (std::size_t i = 0; i < 3; ++i) m.up[i] = functions.expression(o, first + 1 + i, context);
  if (o.reals.size() >= 3) m.front_diffuse = colorOf(o, 0);
  if (o.reals.size() >= 6) m.back_diffuse = colorOf(o, 3);
  if (o.reals.size() >= 9) m.transmitted_diffuse = colorOf(o, 6);
  m.args = o.reals;
  const std::string path = functions.findFile(o, first, "BSDF file");
  auto& slot = files[path];
  if (!slot) {
    try {
      slot = std::make_shared<const bsdf::Bsdf>(bsdf::readBsdfFile(path));
    } catch (const rad::Error& e) {
      fail(scene, o, e.what());
    }
  }
  m.data = slot;
  return m;
}

// BRTDfunc: 10+ rrefl grefl brefl rtrns gtrns btrns rbrtd gbrtd bbrtd funcfile
// [transform], 0, 9+ front, back and transmitted diffuse colours, A10..
BrtdfMaterial decodeBrtdf(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions) {
  if (o.strings.size() < 10 || o.reals.size() < 9) fail(scene, o, "bad # arguments");
  BrtdfMaterial m;
  m.front_diffuse = colorOf(o, 0);
  m.back_diffuse = colorOf(o, 3);
  m.transmitted_diffuse = colorOf(o, 6);
  m.args = o.reals;
  const std::string context = functions.functionFile(o, 9);
  m.transform = functions.transform(o, 9);
  for (std::size_t i = 0; i < 3; ++i) {
    m.reflection[i] = functions.expression(o, i, context);
    m.transmission[i] = functions.expression(o, 3 + i, context);
    m.transparent |= o.strings[3 + i] != "0";
    const std::string_view name = o.strings[6 + i];
    m.zero[i] = name == "0";
    for (std::size_t j = 0; j < i && !m.zero[i] && m.same[i] < 0; ++j)
      if (o.strings[6 + j] == name) m.same[i] = static_cast<std::int8_t>(j);
    if (!m.zero[i] && m.same[i] < 0) m.directional[i] = functions.function(o, 6 + i, context, 4);
  }
  m.directional_given = !o.strings[6].empty() && o.strings[6].front() != '0';
  return m;
}

// mist: N source names, 0, 0 or 3 ext_r ext_g ext_b [albedo_r albedo_g
// albedo_b [g]] (m_mist.c). Radiance takes any numbers; values that make no
// physical sense (they would brighten or blacken pictures by accident) are
// refused here, naming the object.
MistMaterial decodeMist(const parser::Scene& scene, const parser::Object& o) {
  const std::size_t n = o.reals.size();
  if (n != 0 && n != 3 && n != 6 && n != 7) fail(scene, o, "bad number of arguments (0, 3, 6 or 7 reals)");
  if (o.strings.size() > static_cast<std::size_t>(kMaxScatterSources))
    fail(scene, o, "too many light sources (at most " + std::to_string(kMaxScatterSources) + ")");
  MistMaterial m;
  m.source_names = o.strings;
  if (n >= 3) {
    m.has_extinction = true;
    m.extinction = colorOf(o);
    for (int i = 0; i < 3; ++i)
      if (!(o.reals[static_cast<std::size_t>(i)] >= 0)) fail(scene, o, "negative extinction coefficient");
  }
  if (n >= 6) {
    m.has_albedo = true;
    m.albedo = colorOf(o, 3);
    for (std::size_t i = 3; i < 6; ++i)
      if (!(o.reals[i] >= 0 && o.reals[i] <= 1)) fail(scene, o, "scattering albedo outside 0..1");
  }
  if (n == 7) {
    m.has_eccentricity = true;
    m.eccentricity = o.reals[6];
    if (!(m.eccentricity > -1 && m.eccentricity <= 1)) fail(scene, o, "scattering eccentricity outside (-1, 1]");
  }
  return m;
}

// dielectric: 0, 0, 5 red green blue n hartmann; interface: 0, 0, 8 red1
// green1 blue1 n1 red2 green2 blue2 n2 (medium 1 inside). Radiance accepts
// any index and renders nonsense for one <= 0 (rays bent backwards, an
// infinite Fresnel ratio): refused here.
DielectricMaterial decodeDielectric(const parser::Scene& scene, const parser::Object& o) {
  const bool interface = o.type == Type::interface;
  if (!o.strings.empty() || o.reals.size() != (interface ? 8u : 5u))
    fail(scene, o, "bad number of arguments");
  DielectricMaterial m;
  m.interface = interface;
  m.inside = colorOf(o);
  const auto positive = [&](double n, const char* what) {
    if (!(n > 0) || !std::isfinite(n)) fail(scene, o, std::string(what) + " must be positive, not " + std::to_string(n));
  };
  positive(o.reals[3], interface ? "the inside refractive index" : "the refractive index");
  if (interface) {
    m.outside = colorOf(o, 4);
    positive(o.reals[7], "the outside refractive index");
    m.index = o.reals[3] / o.reals[7];
  } else {
    m.index = o.reals[3] + o.reals[4] / 500.0;
    positive(m.index, "the refractive index with the Hartmann constant (n + h/500)");
  }
  return m;
}

// prism1: 5+ coef dx dy dz funcfile [transform]; prism2: 9+ coef1 dx1 dy1
// dz1 coef2 dx2 dy2 dz2 funcfile [transform]; 0; n A1 .. An.
PrismMaterial decodePrism(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions) {
  PrismMaterial m;
  m.count = o.type == Type::prism2 ? 2 : 1;
  const std::size_t file_arg = 4 * static_cast<std::size_t>(m.count);
  if (o.strings.size() < file_arg + 1) fail(scene, o, "bad # arguments");
  m.args = o.reals;
  const std::string context = functions.functionFile(o, file_arg);
  m.transform = functions.transform(o, file_arg);
  for (std::size_t k = 0; k < static_cast<std::size_t>(m.count); ++k)
    for (std::size_t i = 0; i < 4; ++i) m.redirections[k][i] = functions.expression(o, 4 * k + i, context);
  return m;
}

MaterialParams decode(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions,
                      std::map<std::string, std::shared_ptr<const bsdf::Bsdf>>& bsdf_files) {
  switch (o.type) {
    case Type::mist:
      return decodeMist(scene, o);
    case Type::prism1:
    case Type::prism2:
      return decodePrism(scene, o, functions);
    case Type::plasfunc:
    case Type::metfunc:
    case Type::transfunc:
    case Type::plasdata:
    case Type::metdata:
    case Type::transdata:
      return decodeFunction(scene, o, functions);
    case Type::BRTDfunc:
      return decodeBrtdf(scene, o, functions);
    case Type::plastic2:
    case Type::metal2:
    case Type::trans2:
      return decodeAniso(scene, o, functions);
    case Type::ashik2:
      return decodeAshik(scene, o, functions);
    case Type::WGMDfunc:
      return decodeWgmd(scene, o, functions);
    case Type::BSDF:
    case Type::aBSDF:
      return decodeBsdf(scene, o, functions, bsdf_files);
    case Type::plastic:
    case Type::metal:
    case Type::trans: {
      const bool trans = o.type == Type::trans;
      if (o.reals.size() != (trans ? 7u : 5u)) fail(scene, o, "bad number of arguments");
      NormalMaterial m;
      m.color = colorOf(o);
      m.specularity = o.reals[3];
      m.roughness2 = o.reals[4] * o.reals[4];
      m.metal = o.type == Type::metal;
      m.has_transmission = trans;
      if (trans) m.transmissivity = o.reals[5], m.trans_specular = o.reals[6];
      return m;
    }
    case Type::glass: {
      if (o.reals.size() != 3 && o.reals.size() != 4) fail(scene, o, "bad number of arguments");
      GlassMaterial m;
      m.transmissivity = colorOf(o);
      if (o.reals.size() == 4) m.refractive_index = o.reals[3];
      const float peak = std::max({m.transmissivity[0], m.transmissivity[1], m.transmissivity[2]});
      m.opaque = !(peak > 1e-15f);
      if (!m.opaque)
        for (int i = 0; i < 3; ++i) m.transmissivity[i] = std::max(m.transmissivity[i], 1e-15f);
      return m;
    }
    case Type::dielectric:
    case Type::interface:
      return decodeDielectric(scene, o);
    case Type::mirror: {
      if (o.reals.size() != 3) fail(scene, o, "bad number of arguments");
      return MirrorMaterial{colorOf(o), alternateOf(scene, o)};
    }
    case Type::light:
    case Type::illum:
    case Type::glow:
    case Type::spotlight: {
      EmitterMaterial m;
      m.radiance = colorOf(o);
      switch (o.type) {
        case Type::illum:
          m.kind = EmitterKind::illum;
          m.alternate = alternateOf(scene, o);
          break;
        case Type::glow:
          m.kind = EmitterKind::glow;
          m.glow_radius = o.reals[3];
          break;
        case Type::spotlight: {
          m.kind = EmitterKind::spotlight;
          if (o.reals[3] <= kTiny) fail(scene, o, "zero angle");
          m.spot_solid_angle = 2 * kPi * (1 - std::cos(kPi / 180 / 2 * o.reals[3]));
          const Vec3 aim(o.reals[4], o.reals[5], o.reals[6]);
          m.spot_focal_length = aim.norm();
          if (m.spot_focal_length == 0) fail(scene, o, "zero focus vector");
          m.spot_aim_world = aim / m.spot_focal_length;
          break;
        }
        default:
          break;
      }
      return m;
    }
    default:
      return std::monostate{};
  }
}

}  // namespace

const MaterialParams MaterialTable::kNone{};

MaterialTable buildMaterials(const parser::Scene& scene, FunctionCompiler& functions) {
  if (auto message = scene.firstUnsupported(kSupported)) throw parser::SceneError(*message);
  const auto& objects = scene.objects();
  MaterialTable table;
  std::int32_t mist_count = 0;
  table.slot_.assign(objects.size(), -1);
  std::map<std::string, std::shared_ptr<const bsdf::Bsdf>> bsdf_files;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const parser::Object& o = objects[i];
    if (!parser::isMaterial(o.type)) continue;
    MaterialParams params = o.type == Type::antimatter ? MaterialParams{decodeAntimatter(scene, i, table.clip_slot_)}
                                                       : decode(scene, o, functions, bsdf_files);
    if (std::holds_alternative<std::monostate>(params)) continue;
    if (auto* mist = std::get_if<MistMaterial>(&params)) mist->sources = mist_count++;
    table.slot_[i] = static_cast<std::int32_t>(table.params_.size());
    table.params_.push_back(std::move(params));
  }
  return table;
}

bool isTransparent(const MaterialParams& m) {
  if (std::holds_alternative<GlassMaterial>(m) || std::holds_alternative<DielectricMaterial>(m) ||
      std::holds_alternative<MistMaterial>(m))
    return true;
  if (const auto* n = std::get_if<NormalMaterial>(&m)) return n->has_transmission;
  if (const auto* b = std::get_if<BrtdfMaterial>(&m)) return b->transparent;
  if (const auto* a = std::get_if<AnisoMaterial>(&m)) return a->kind == AnisoMaterial::Kind::trans;
  if (const auto* w = std::get_if<WgmdMaterial>(&m)) return w->transparent;
  if (const auto* b = std::get_if<BsdfMaterial>(&m)) return b->aperture;  // Radiance's T_TRANSP
  return false;
}

bool isBsdfProxy(const MaterialParams& m) {
  const auto* b = std::get_if<BsdfMaterial>(&m);
  return b && b->proxy;
}

}  // namespace engine
