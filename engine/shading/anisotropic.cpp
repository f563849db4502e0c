#include "engine/shading/anisotropic.h"

#include <array>
#include <cmath>
#include <string>

#include "parser/error.h"

namespace engine {
namespace {

using parser::Type;

[[noreturn]] void fail(const parser::Scene& scene, const parser::Object& o, const std::string& what) {
  throw parser::SceneError(scene.place(o), std::string(parser::typeName(o.type)) + " '" + std::string(o.name) +
                                               "': " + what);
}

rad::Color colorOf(const parser::Object& o, std::size_t first) {
  return {static_cast<float>(o.reals[first]), static_cast<float>(o.reals[first + 1]),
          static_cast<float>(o.reals[first + 2])};
}

// 4+ ux uy uz funcfile [transform]: getfunc(m, 3, 0x7, 1), the three
// expressions compiled in the file's context (an undefined name there fails
// when the program is linked, naming the object).
Orientation orientationOf(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions) {
  if (o.strings.size() < 4) fail(scene, o, "too few string arguments");
  Orientation r;
  const std::string context = functions.functionFile(o, 3);
  r.transform = functions.transform(o, 3);
  for (std::size_t i = 0; i < 3; ++i) r.u[i] = functions.expression(o, i, context);
  r.args = o.reals;
  return r;
}

}  // namespace

AnisoMaterial decodeAniso(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions) {
  AnisoMaterial m;
  m.kind = o.type == Type::metal2   ? AnisoMaterial::Kind::metal
           : o.type == Type::trans2 ? AnisoMaterial::Kind::trans
                                    : AnisoMaterial::Kind::plastic;
  const bool trans = m.kind == AnisoMaterial::Kind::trans;
  if (o.reals.size() != (trans ? 8u : 6u)) fail(scene, o, "bad number of real arguments");
  m.color = colorOf(o, 0);
  m.specularity = o.reals[3];
  m.u_roughness = o.reals[4];
  m.v_roughness = o.reals[5];
  // aniso.c refuses a zero roughness (it has no mirror case); rpict at the
  // first hit, we at load.
  if (m.u_roughness <= kTiny || m.v_roughness <= kTiny) fail(scene, o, "roughness too small");
  if (trans) m.transmissivity = o.reals[6], m.trans_specular = o.reals[7];
  m.orientation = orientationOf(scene, o, functions);
  return m;
}

AshikMaterial decodeAshik(const parser::Scene& scene, const parser::Object& o, FunctionCompiler& functions) {
  if (o.reals.size() != 8) fail(scene, o, "bad number of real arguments");
  AshikMaterial m;
  m.diffuse = colorOf(o, 0);
  m.specular = colorOf(o, 3);
  m.u_power = o.reals[6];
  m.v_power = o.reals[7];
  // The sampling and the lobe's normalisation take square roots of
  // power + 1: below -1 rpict computes no number (it does not check).
  if (m.u_power < -1 || m.v_power < -1) fail(scene, o, "specular power below -1");
  m.orientation = orientationOf(scene, o, functions);
  return m;
}

Vec3 orientationAt(const Orientation& o, Patterns::MaterialScope& scope) {
  std::array<double, 3> u{};
  for (std::size_t i = 0; i < 3; ++i) {
    u[i] = scope.value(o.u[i]);
    if (std::isnan(u[i])) return Vec3::Zero();  // errno EDOM or ERANGE
  }
  if (!o.transform.identity) u = o.transform.forward.vector(u.data());
  return {u[0], u[1], u[2]};
}

AnisoFrame anisoFrame(const Vec3& orientation_world, const Vec3& normal) {
  AnisoFrame f;
  f.v = normal.cross(orientation_world);
  const double length = f.v.norm();
  if (length > 0) {
    f.v /= length;
    f.u = f.v.cross(normal);
    return f;
  }
  // getperpendicular(u, normal, 0): the last axis the normal is not close
  // to (|component| < .6), crossed with the normal.
  f.degenerate = true;
  int axis = 2;
  while (axis > 0 && !(std::abs(normal[axis]) < 0.6)) --axis;
  Vec3 e = Vec3::Zero();
  e[axis] = 1;
  f.u = e.cross(normal).normalized();
  f.v = normal.cross(f.u);
  return f;
}

}  // namespace engine
