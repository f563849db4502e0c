#pragma once
// The clipping state a ray carries for antimatter (Radiance's m_clip.c and
// the clipset/newcset of raytrace.c's rayorigin()): which modifiers the ray
// ignores, what its transmitted children will ignore, and how many times its
// ancestry went in and out through surfaces of each clipped modifier.
//
// Every modifier that some antimatter names gets a slot (at most
// kMaxClippedModifiers in a scene), so that a set is a bit mask and copying
// a ray's state is a few bytes, never an allocation.
//
// The rules, as rpict applies them:
// - A ray ignores (passes straight through) every surface whose own modifier
//   is in its set.
// - Hitting an antimatter surface from the front (entering what it cuts)
//   adds the antimatter's modifiers to the set of the ray that continues;
//   from the back (leaving) removes them. An antimatter surface whose own
//   modifier is in the set is ignored like any other surface.
// - Reflected children (reflection, reflected shadow, ambient and specular
//   rays) inherit the arriving ray's set; transmitted ones (passing through,
//   transmitted shadow, ambient and specular rays) the set as the hit left
//   it. A primary ray starts with an empty set, whatever it starts inside.
// - An antimatter whose first modifier is not "void" shows that material on
//   its own surface where a ray reaches it from inside what it cuts: where,
//   counted along every transmitted link of the ray's ancestry (reflections
//   included in the walk, not counted), the ray went in through the front of
//   surfaces with the antimatter's modifiers more often than out through
//   their back. The surface is then shaded turned round, facing the ray.
#include <array>
#include <cstdint>

namespace engine {

inline constexpr int kMaxClippedModifiers = 32;
using ClipMask = std::uint32_t;

constexpr ClipMask clipBit(int slot) { return ClipMask{1} << slot; }

struct ClipState {
  ClipMask set = 0;   // clipset: the modifiers this ray ignores
  ClipMask next = 0;  // newcset: the set its transmitted children start with
  // The crossing a transmitted child adds to its count: the slot of the
  // modifier of the surface this ray hit (-1: not a clipped one) and the
  // side it arrived at (+1 front, -1 back).
  std::int8_t pending_slot = -1;
  std::int8_t pending_sign = 0;
  // Per slot: fronts minus backs crossed along the transmitted links of the
  // ancestry (saturating, far beyond any real scene's depth).
  std::array<std::int8_t, kMaxClippedModifiers> crossings{};

  bool ignores(int slot) const { return slot >= 0 && (set & clipBit(slot)) != 0; }

  // The ray hit a surface whose modifier has `slot` (-1 none) on its front
  // (`front`) or back: what a transmitted child would count.
  void noteHit(int slot, bool front) {
    pending_slot = static_cast<std::int8_t>(slot);
    pending_sign = static_cast<std::int8_t>(front ? 1 : -1);
  }

  // m_clip(): the set the continuing ray gets when this ray crosses an
  // antimatter cutting `mask`, entering (front) or leaving (back).
  ClipMask crossed(ClipMask mask, bool entering) const { return entering ? set | mask : set & ~mask; }

  // The penetration count of an antimatter cutting `mask`: > 0 when the ray
  // is inside what it cuts.
  int inside(ClipMask mask) const {
    int n = 0;
    for (int s = 0; s < kMaxClippedModifiers; ++s)
      if (mask & clipBit(s)) n += crossings[static_cast<std::size_t>(s)];
    return n;
  }

  // rayorigin(): a child ray's state; rayclear() makes its next set its own.
  ClipState child(bool transmitted) const {
    ClipState c = *this;
    c.set = transmitted ? next : set;
    c.next = c.set;
    c.pending_slot = -1;
    c.pending_sign = 0;
    if (transmitted && pending_slot >= 0) {
      std::int8_t& n = c.crossings[static_cast<std::size_t>(pending_slot)];
      if ((pending_sign > 0 && n < 127) || (pending_sign < 0 && n > -127)) n = static_cast<std::int8_t>(n + pending_sign);
    }
    return c;
  }
};

}  // namespace engine
