#include "engine/shading/wgmd.h"

#include <cstdlib>
#include <string>

#include "parser/error.h"

namespace engine {
namespace {

[[noreturn]] void fail(const parser::Scene& scene, const parser::Object& o, const std::string& what) {
  throw parser::SceneError(scene.place(o), std::string(parser::typeName(o.type)) + " '" + std::string(o.name) +
                                               "': " + what);
}

rad::Color colorOf(const parser::Object& o, std::size_t first) {
  return {static_cast<float>(o.reals[first]), static_cast<float>(o.reals[first + 1]),
          static_cast<float>(o.reals[first + 2])};
}

// Whether an expression string is a number no greater than FTINY
// (m_wgmdf.c's "constant zero check").
bool constantZero(std::string_view e) {
  const std::string s(e);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && v <= 1e-6;
}

// fill_modval()'s names: "inherit" or the material's own modifier's name is
// the main chain, "void" none, any other the pattern or texture defined last
// before the material under that name. `used`: whether rpict would look it
// up (a component that is not black); an unknown name is an error then.
WgmdModifier modifierOf(const parser::Scene& scene, const parser::Object& o, std::string_view name, bool used,
                        const char* role, FunctionCompiler& functions) {
  WgmdModifier m;
  const auto& objects = scene.objects();
  const std::string_view main = o.modifier == parser::kVoid ? std::string_view("void")
                                                            : objects[static_cast<std::size_t>(o.modifier)].name;
  if (name == "inherit" || name == main) return m;
  if (name == "void") {
    m.kind = WgmdModifier::Kind::none;
    return m;
  }
  if (!used) return m;
  const auto self = static_cast<std::int32_t>(&o - objects.data());
  std::int32_t found = parser::kVoid;
  for (std::int32_t i = self - 1; i >= 0 && found == parser::kVoid; --i)
    if (objects[static_cast<std::size_t>(i)].name == name && parser::isModifier(objects[static_cast<std::size_t>(i)].type))
      found = i;
  if (found == parser::kVoid) fail(scene, o, std::string("unknown ") + role + " modifier '" + std::string(name) + "'");
  // raytexture() takes patterns and textures only.
  for (std::int32_t k = found; k != parser::kVoid; k = objects[static_cast<std::size_t>(k)].modifier) {
    const auto flags = parser::typeInfo(objects[static_cast<std::size_t>(k)].type).flags;
    if (!(flags & (parser::kPattern | parser::kTexture)))
      fail(scene, o, std::string(role) + " modifier '" + std::string(name) + "': '" +
                         std::string(objects[static_cast<std::size_t>(k)].name) + "' is not a pattern or texture");
  }
  m.kind = WgmdModifier::Kind::chain;
  m.object = found;
  functions.walkChain(found);
  return m;
}

}  // namespace

WgmdMaterial decodeWgmd(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions) {
  if (o.strings.size() < 13 || o.reals.size() < 9) fail(scene, o, "bad number of arguments");
  WgmdMaterial m;
  m.front_diffuse = colorOf(o, 0);
  m.back_diffuse = colorOf(o, 3);
  m.transmitted_diffuse = colorOf(o, 6);
  m.args = o.reals;
  m.transparent = o.strings[5] != "0";
  const std::string context = functions.functionFile(o, 12);
  m.transform = functions.transform(o, 12);
  for (std::size_t i = 0; i < 3; ++i) {
    m.reflection.e[i] = functions.expression(o, 1 + i, context);
    m.transmission.e[i] = functions.expression(o, 5 + i, context);
    m.u[i] = functions.expression(o, 9 + i, context);
  }
  m.reflection.zero = constantZero(o.strings[1]);
  m.transmission.zero = constantZero(o.strings[5]);
  m.reflection.modifier = modifierOf(scene, o, o.strings[0], !m.reflection.zero, "specular reflection", functions);
  m.transmission.modifier = modifierOf(scene, o, o.strings[4], !m.transmission.zero, "specular transmission", functions);
  const bool td = std::max({m.transmitted_diffuse[0], m.transmitted_diffuse[1], m.transmitted_diffuse[2]}) > 1e-6f;
  m.diffuse_transmission = modifierOf(scene, o, o.strings[8], td, "diffuse transmission", functions);
  return m;
}

}  // namespace engine
