#pragma once
// How the engine shades each material: its shader kind and the components it
// renders, each marked breakable (rendered into its own buffer with its own
// adaptive threshold, the paper's "broken" components) or non-breakable
// (computed with the direct pass). This is the table the engine uses:
//
//   material                 kind       component                     breakable
//   -----------------------  ---------  ----------------------------  ---------
//   plastic, metal, trans    normal     direct                        no
//   (and plastic2, metal2,              indirect diffuse reflected    yes
//    trans2: same model,                indirect specular reflected   yes
//    anisotropic)                       indirect glossy reflected     yes
//                                       indirect diffuse transmitted  yes  (trans*)
//                                       indirect specular transmitted yes  (trans*)
//                                       indirect glossy transmitted   yes  (trans*)
//   glass                    glass      reflection                    yes
//                                       transmission                  no   (with the direct pass)
//   mirror                   mirror     reflection                    no   (with the direct pass)
//   light, illum, glow,      emitter    emission                      no
//   spotlight
//   mixfunc, mixdata, ...    mixture    (those of the mixed materials)
//   anything else            unsupported: reported when rendering starts
#include <cstdint>
#include <span>

#include "parser/types.h"

namespace parser {

enum class ShaderKind : std::uint8_t { normal, glass, mirror, emitter, mixture, unsupported };

enum class Component : std::uint8_t {
  direct,
  indirect_diffuse_reflected,
  indirect_specular_reflected,
  indirect_glossy_reflected,
  indirect_diffuse_transmitted,
  indirect_specular_transmitted,
  indirect_glossy_transmitted,
  glass_reflection,
  glass_transmission,
  mirror_reflection,
  emission,
};

struct ComponentMark {
  Component component;
  bool breakable;
};

ShaderKind shader_kind(Type material);
// The components of a material type, in the order of the table above.
std::span<const ComponentMark> components(Type material);

}  // namespace parser
