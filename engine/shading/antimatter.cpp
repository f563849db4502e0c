// antimatter (Radiance's m_clip): decoding its modifier list and shading a
// ray that reaches one of its surfaces. clip_set.h has the rules; the ray
// tree applies the ray's set at every hit (ray_tree.cpp, direct.cpp).
#include <string>

#include "engine/shading/shade_internal.h"
#include "parser/error.h"

namespace engine {

using namespace shade_detail;

namespace {

[[noreturn]] void fail(const parser::Scene& scene, const parser::Object& o, const std::string& what) {
  throw parser::SceneError(scene.place(o), "antimatter '" + std::string(o.name) + "': " + what);
}

// lastmod(): the definition of `name` in force where object `before` is
// read (the latest one if it came earlier, else the last before it).
std::int32_t modifierBefore(const parser::Scene& scene, std::size_t before, std::string_view name) {
  const std::int32_t latest = scene.findModifier(name);
  if (latest != parser::kVoid && static_cast<std::size_t>(latest) < before) return latest;
  const auto& objects = scene.objects();
  for (std::size_t i = before; i-- > 0;)
    if (parser::isModifier(objects[i].type) && objects[i].name == name) return static_cast<std::int32_t>(i);
  return parser::kVoid;
}

}  // namespace

AntimatterMaterial decodeAntimatter(const parser::Scene& scene, std::size_t object,
                                    std::vector<std::int8_t>& clip_slots) {
  const auto& objects = scene.objects();
  const parser::Object& o = objects[object];
  if (o.strings.empty()) fail(scene, o, "bad # arguments (it needs the modifiers it cuts)");
  // One slot per object, and after them the number of slots given.
  if (clip_slots.empty()) {
    clip_slots.assign(objects.size() + 1, -1);
    clip_slots.back() = 0;
  }
  AntimatterMaterial m;
  int used = clip_slots.back();
  for (std::size_t i = 0; i < o.strings.size(); ++i) {
    const std::string_view name = o.strings[i];
    if (name == "void") continue;
    const std::int32_t mod = modifierBefore(scene, object, name);
    // rpict only warns and ignores the name; a typo would silently leave a
    // wall uncut, so it is an error here.
    if (mod == parser::kVoid) fail(scene, o, "undefined modifier '" + std::string(name) + "'");
    std::int8_t& slot = clip_slots[static_cast<std::size_t>(mod)];
    if (slot < 0) {
      if (used >= kMaxClippedModifiers)
        fail(scene, o, "more than " + std::to_string(kMaxClippedModifiers) +
                           " modifiers cut by antimatter in the scene");
      slot = static_cast<std::int8_t>(used++);
    }
    clip_slots.back() = static_cast<std::int8_t>(used);
    m.clipped |= clipBit(slot);
    if (i == 0) m.inside_modifier = mod;
  }
  // The first modifier may be antimatter too (the surface then crosses that
  // one): being defined earlier, a chain of them cannot loop.
  return m;
}

// m_clip(): the ray continues with the cut modifiers added to its set
// (entering) or taken from it (leaving), unless it comes from inside what
// the antimatter cuts and the antimatter names a material for its surface:
// then the surface is shaded with it, turned to face the ray, its children
// starting with the set the crossing leaves.
RayEngine::Result RayEngine::shadeAntimatter(const AntimatterMaterial& m, const Texturing& tx, const Ray& ray,
                                             const SurfaceHit& hit, const Path& path, Sampler& sampler,
                                             const Split* split) const {
  Path crossing = path;
  crossing.clip.next = path.clip.crossed(m.clipped, hit.rod(ray) > 0);
  if (m.inside_modifier != parser::kVoid && path.clip.inside(m.clipped) > 0) {
    // tracePrimary(): resumed from here, so that the same crossing is made.
    if (capture(split, ray, hit, path)) return {};
    SurfaceHit flipped = hit;
    flipped.normal_world = -hit.normal_world;
    flipped.perturbation = -hit.perturbation;
    PatternState state = tx.before;
    state.perturbation = -state.perturbation;
    crossing.clip.pending_sign = static_cast<std::int8_t>(-crossing.clip.pending_sign);
    return shadeMaterial(m.inside_modifier, ray, flipped, crossing, sampler, split, state);
  }
  return passThrough(ray, hit, crossing, sampler, split);
}

}  // namespace engine
