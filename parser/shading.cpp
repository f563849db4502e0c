#include "parser/shading.h"

#include <array>

namespace parser {
namespace {

using C = Component;
// Plastic and metal reflect only; trans adds the transmitted ones.
constexpr std::array<ComponentMark, 4> kReflecting{{{C::direct, false},
                                                    {C::indirect_diffuse_reflected, true},
                                                    {C::indirect_specular_reflected, true},
                                                    {C::indirect_glossy_reflected, true}}};
constexpr std::array<ComponentMark, 7> kTranslucent{{{C::direct, false},
                                                     {C::indirect_diffuse_reflected, true},
                                                     {C::indirect_specular_reflected, true},
                                                     {C::indirect_glossy_reflected, true},
                                                     {C::indirect_diffuse_transmitted, true},
                                                     {C::indirect_specular_transmitted, true},
                                                     {C::indirect_glossy_transmitted, true}}};
// Glass: the paper breaks out the reflection only; transmission is cheap and
// coherent, so it rides with the direct pass.
constexpr std::array<ComponentMark, 2> kGlass{{{C::glass_reflection, true}, {C::glass_transmission, false}}};
// A mirror is one coherent ray: nothing to gain from its own threshold.
constexpr std::array<ComponentMark, 1> kMirror{{{C::mirror_reflection, false}}};
constexpr std::array<ComponentMark, 1> kEmitter{{{C::emission, false}}};

}  // namespace

ShaderKind shader_kind(Type t) {
  switch (t) {
    case Type::plastic:
    case Type::metal:
    case Type::trans:
    case Type::plastic2:
    case Type::metal2:
    case Type::trans2:
      return ShaderKind::normal;
    case Type::glass:
      return ShaderKind::glass;
    case Type::mirror:
      return ShaderKind::mirror;
    case Type::light:
    case Type::illum:
    case Type::glow:
    case Type::spotlight:
      return ShaderKind::emitter;
    case Type::mixfunc:
    case Type::mixdata:
    case Type::mixpict:
    case Type::mixtext:
      return ShaderKind::mixture;
    default:
      return ShaderKind::unsupported;
  }
}

std::span<const ComponentMark> components(Type t) {
  switch (t) {
    case Type::plastic:
    case Type::metal:
    case Type::plastic2:
    case Type::metal2:
      return kReflecting;
    case Type::trans:
    case Type::trans2:
      return kTranslucent;
    case Type::glass:
      return kGlass;
    case Type::mirror:
      return kMirror;
    case Type::light:
    case Type::illum:
    case Type::glow:
    case Type::spotlight:
      return kEmitter;
    default:
      return {};
  }
}

}  // namespace parser
