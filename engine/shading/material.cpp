#include "engine/shading/material.h"

#include <array>
#include <cmath>
#include <string>

#include "parser/error.h"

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

MaterialParams decode(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions) {
  switch (o.type) {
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
  table.slot_.assign(objects.size(), -1);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const parser::Object& o = objects[i];
    if (!parser::isMaterial(o.type)) continue;
    MaterialParams params = decode(scene, o, functions);
    if (std::holds_alternative<std::monostate>(params)) continue;
    table.slot_[i] = static_cast<std::int32_t>(table.params_.size());
    table.params_.push_back(std::move(params));
  }
  return table;
}

bool isTransparent(const MaterialParams& m) {
  if (std::holds_alternative<GlassMaterial>(m)) return true;
  if (const auto* n = std::get_if<NormalMaterial>(&m)) return n->has_transmission;
  if (const auto* b = std::get_if<BrtdfMaterial>(&m)) return b->transparent;
  if (const auto* a = std::get_if<AnisoMaterial>(&m)) return a->kind == AnisoMaterial::Kind::trans;
  if (const auto* w = std::get_if<WgmdMaterial>(&m)) return w->transparent;
  return false;
}

}  // namespace engine
