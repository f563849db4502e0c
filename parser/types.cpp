#include "parser/types.h"

#include <array>
#include <limits>
#include <unordered_map>

namespace parser {
namespace {

constexpr std::uint32_t kMany = std::numeric_limits<std::uint32_t>::max();

constexpr CountRule exact(std::uint32_t n) { return {n, n, 1, 0}; }
constexpr CountRule at_least(std::uint32_t n) { return {n, kMany, 1, 0}; }
constexpr CountRule any() { return at_least(0); }
constexpr CountRule one_of(std::initializer_list<std::uint32_t> values) {
  std::uint32_t bits = 0;
  for (auto v : values) bits |= 1u << v;
  return {0, 0, 1, bits};
}

using enum Type;
using X = XformKind;
constexpr std::uint16_t S = kSurface, M = kMaterial, P = kPattern, T = kTexture,
                        MX = kMixture, V = kVolume, L = kLight, LV = kVirtualLight,
                        F = kFunction, D = kData, I = kPicture, E = kText;

// Argument schemas from ray.1 (strings, reals); the integer count must be 0.
// "n+" data types (brightdata 3+n) can only be checked for their minimum.
// clang-format off
constexpr std::array<TypeInfo, kTypeCount> kTable{{
  {"polygon",    S,       exact(0),    {9, kMany, 3, 0}, X::face,          polygon},
  {"cone",       S,       exact(0),    exact(8),     X::cone,          cup},
  {"sphere",     S,       exact(0),    exact(4),     X::sphere,        bubble},
  {"texfunc",    T|F,     at_least(4), any(),        X::add_transform, texfunc},
  {"ring",       S,       exact(0),    exact(8),     X::ring,          ring},
  {"cylinder",   S,       exact(0),    exact(7),     X::cylinder,      tube},
  {"instance",   V,       at_least(1), exact(0),     X::add_transform, instance},
  {"cup",        S,       exact(0),    exact(8),     X::cone,          cone},
  {"bubble",     S,       exact(0),    exact(4),     X::sphere,        sphere},
  {"tube",       S,       exact(0),    exact(7),     X::cylinder,      cylinder},
  {"mesh",       V,       at_least(1), exact(0),     X::add_transform, mesh},
  {"alias",      0,       exact(0),    exact(0),     X::alias,         alias},
  {"plastic",    M,       exact(0),    exact(5),     X::copy,          plastic},
  {"metal",      M,       exact(0),    exact(5),     X::copy,          metal},
  {"glass",      M,       exact(0),    one_of({3, 4}), X::copy,        glass},
  {"trans",      M,       exact(0),    exact(7),     X::copy,          trans},
  {"dielectric", M,       exact(0),    exact(5),     X::dielectric,    dielectric},
  {"plastic2",   M|F,     at_least(4), exact(6),     X::add_transform, plastic2},
  {"metal2",     M|F,     at_least(4), exact(6),     X::add_transform, metal2},
  {"trans2",     M|F,     at_least(4), exact(8),     X::add_transform, trans2},
  {"interface",  M,       exact(0),    exact(8),     X::interface,     interface},
  {"plasfunc",   M|F,     at_least(2), at_least(4),  X::add_transform, plasfunc},
  {"metfunc",    M|F,     at_least(2), at_least(4),  X::add_transform, metfunc},
  {"brightfunc", P|F,     at_least(2), any(),        X::add_transform, brightfunc},
  {"brightdata", P|D|F,   at_least(3), any(),        X::add_transform, brightdata},
  {"brighttext", P|E,     at_least(2), at_least(11), X::text,          brighttext},
  {"colorpict",  P|I|F,   at_least(7), any(),        X::add_transform, colorpict},
  {"glow",       M|L,     exact(0),    exact(4),     X::glow,          glow},
  {"source",     S,       exact(0),    exact(4),     X::source,        source},
  {"light",      M|L,     exact(0),    exact(3),     X::copy,          light},
  {"illum",      M|L,     one_of({0, 1}), exact(3),  X::copy,          illum},
  {"spotlight",  M|L,     exact(0),    exact(7),     X::spotlight,     spotlight},
  {"mist",       M,       any(),       one_of({0, 3, 6, 7}), X::mist,  mist},
  {"mirror",     M|LV,    one_of({0, 1}), exact(3),  X::copy,          mirror},
  {"transfunc",  M|F,     at_least(2), at_least(6),  X::add_transform, transfunc},
  {"BRTDfunc",   M|F,     at_least(10), at_least(9), X::add_transform, BRTDfunc},
  {"BSDF",       M|D|F,   at_least(6), one_of({0, 3, 6, 9}), X::add_transform, BSDF},
  {"aBSDF",      M|D|F,   at_least(5), one_of({0, 3, 6, 9}), X::add_transform, aBSDF},
  {"WGMDfunc",   M|F,     at_least(13), at_least(9), X::add_transform, WGMDfunc},
  {"plasdata",   M|D|F,   at_least(3), at_least(4),  X::add_transform, plasdata},
  {"metdata",    M|D|F,   at_least(3), at_least(4),  X::add_transform, metdata},
  {"transdata",  M|D|F,   at_least(3), at_least(6),  X::add_transform, transdata},
  {"colorfunc",  P|F,     at_least(4), any(),        X::add_transform, colorfunc},
  {"antimatter", M,       any(),       exact(0),     X::copy,          antimatter},
  {"colordata",  P|D|F,   at_least(7), any(),        X::add_transform, colordata},
  {"colortext",  P|E,     at_least(2), at_least(15), X::text,          colortext},
  {"texdata",    T|D|F,   at_least(8), any(),        X::add_transform, texdata},
  {"mixfunc",    MX|F,    at_least(4), any(),        X::add_transform, mixfunc},
  {"mixdata",    MX|D|F,  at_least(5), any(),        X::add_transform, mixdata},
  {"mixtext",    MX|E,    at_least(4), at_least(9),  X::text,          mixtext},
  {"mixpict",    MX|I|F,  at_least(7), any(),        X::add_transform, mixpict},
  {"prism1",     M|F|LV,  at_least(5), any(),        X::add_transform, prism1},
  {"prism2",     M|F|LV,  at_least(9), any(),        X::add_transform, prism2},
  {"ashik2",     M|F,     at_least(4), exact(8),     X::add_transform, ashik2},
  {"spectrum",   P,       exact(0),    at_least(5),  X::copy,          spectrum},
  {"specfile",   P|D,     exact(1),    exact(0),     X::copy,          specfile},
  {"specfunc",   P|F,     at_least(2), at_least(2),  X::add_transform, specfunc},
  {"specdata",   P|D|F,   at_least(3), any(),        X::add_transform, specdata},
  {"specpict",   P|I|F,   at_least(5), any(),        X::add_transform, specpict},
}};
// clang-format on

}  // namespace

bool CountRule::allows(std::uint64_t n) const {
  if (set != 0) return n < 32 && ((set >> n) & 1u);
  return n >= min && n <= max && (n - min) % step == 0;
}

std::string CountRule::describe() const {
  if (set != 0) {
    std::string out;
    int total = 0;
    for (int v = 0; v < 32; ++v) total += (set >> v) & 1u;
    int seen = 0;
    for (int v = 0; v < 32; ++v) {
      if (!((set >> v) & 1u)) continue;
      ++seen;
      if (seen > 1) out += seen == total ? " or " : ", ";
      out += std::to_string(v);
    }
    return out;
  }
  if (min == max) return std::to_string(min);
  if (step != 1) return "a multiple of " + std::to_string(step) + " (at least " + std::to_string(min) + ")";
  return "at least " + std::to_string(min);
}

const TypeInfo& type_info(Type t) { return kTable[static_cast<std::size_t>(t)]; }

std::optional<Type> find_type(std::string_view name) {
  // Built once, read-only afterwards.
  static const std::unordered_map<std::string_view, Type> index = [] {
    std::unordered_map<std::string_view, Type> m;
    for (int i = 0; i < kTypeCount; ++i) m.emplace(kTable[i].name, static_cast<Type>(i));
    return m;
  }();
  auto it = index.find(name);
  if (it == index.end()) return std::nullopt;
  return it->second;
}

}  // namespace parser
