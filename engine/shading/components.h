#pragma once
// The material components of the paper's component-based sampling, in one
// table: what the tracer splits a primary ray's radiance into, which buffer
// capict renders each into, whether it is breakable (sampled in its own pass
// on its incoming light, with its own spacing and threshold) or computed with
// the direct pass, and the defaults and options of each pass. Everything that
// names a component or a buffer (the tracer's split, the component sampler,
// capict's options, -defaults, --help, the -oc/-oe/-om outputs, the README's
// table, which a test checks against this one) reads it from here.
#include <array>
#include <cstdint>
#include <string_view>

#include "rad/color.h"

namespace engine {

// The tracer's components, in the order a primary ray's radiance is summed.
// Emission and light seen through mirrors or glass are part of the
// non-breakable ones. Function materials split as their closest kin:
// plasfunc, metfunc, transfunc and their data kinds as plastic's diffuse
// part (their brdf is evaluated towards light sources only, in `direct`; no
// specular rays), and BRTDfunc, the coated glazing of Radiance's glaze, as
// glass: what it lets through is glass_transmission and its reflection
// glass_reflection. dielectric and interface split as glass too: the
// refracted ray is glass_transmission (in the direct pass: what a curved
// solid shows through it changes too fast to interpolate), the reflected
// ray glass_reflection (breakable).
// The anisotropic materials split as their isotropic
// relatives: plastic2, metal2 and trans2 as plastic, metal and trans, ashik2
// as plastic (their ambient parts indirect_diffuse, their sampled specular
// rays, which are always rough, indirect_glossy, their parts towards light
// sources direct); none has pure specular rays.
// The participating medium (mist, -me -ma) along a primary ray before its
// first hit is part of `direct`, non-breakable: the light it scatters in
// has no material coefficient at the hit to factor out; its extinction
// multiplies every component and every coefficient.
// BSDF and aBSDF (Klems data) split as windows: their part
// towards light sources is direct, their Lambertian and unsampled parts
// indirect_diffuse, their sampled reflection indirect_glossy, and what is
// seen through them (sampled transmission, aBSDF's through component)
// glass_transmission.
// antimatter adds none: it only changes what a ray goes on to see (the
// surfaces behind a hole it cuts split as their own materials do, a cut face
// as its first modifier's material does).
// prism1 and prism2 add none either: the light they redirect from sources
// (their virtual sources) and what a ray sees through them is `direct`, as
// mirrors' virtual sources are.
enum class ComponentId : std::uint8_t {
  direct,              // light sources (virtual ones included) and emission; function materials' brdf; prisms
  mirror,              // mirror reflection
  glass_transmission,  // light through glass, BRTDfunc's transmission ray, dielectric's refracted ray
  indirect_diffuse,    // ambient light reflected and transmitted (the -av term at -ab 0), function materials' too
  indirect_specular,   // pure specular reflection and transmission rays of plastic, metal, trans
  indirect_glossy,     // rough specular rays (the anisotropic materials' too)
  glass_reflection,    // light reflected by glass, BRTDfunc's and dielectric's reflection ray
  count,
};
inline constexpr int kComponentCount = static_cast<int>(ComponentId::count);

// capict's buffers: the direct pass (every non-breakable component) and one
// for each breakable component, in compositing order.
enum class BufferId : std::uint8_t { direct, indirect_diffuse, indirect_specular, indirect_glossy, glass_reflection, count };
inline constexpr int kBufferCount = static_cast<int>(BufferId::count);

struct ComponentInfo {
  ComponentId id;
  // The tracer's name, and, for the breakable ones, their buffer's in
  // capict's outputs.
  const char* name;
  BufferId buffer;
  bool breakable;
  // The buffer's pass: grid cells between traced corners, and the relative
  // difference between corners that forces sampling (rpict's -ps/-pt sense),
  // with the options that set them.
  int default_spacing;
  double default_threshold;
  const char* spacing_option;
  const char* threshold_option;
  const char* description;
};

// Indexed by ComponentId. The direct pass keeps rpict's -ps 4 -pt .05;
// indirect diffuse light is smooth and sampled twice as sparsely; glossy
// reflections of sharp detail twice as densely.
inline constexpr std::array<ComponentInfo, kComponentCount> kComponentTable{{
    {ComponentId::direct, "direct", BufferId::direct, false, 4, 0.05, "-ps", "-pt", "direct light and emission"},
    {ComponentId::mirror, "mirror", BufferId::direct, false, 4, 0.05, "-ps", "-pt", "mirror reflection"},
    {ComponentId::glass_transmission, "glass_transmission", BufferId::direct, false, 4, 0.05, "-ps", "-pt",
     "glass transmission"},
    {ComponentId::indirect_diffuse, "indirect_diffuse", BufferId::indirect_diffuse, true, 8, 0.05, "-psa", "-pta",
     "indirect diffuse"},
    {ComponentId::indirect_specular, "indirect_specular", BufferId::indirect_specular, true, 4, 0.05, "-pss", "-pts",
     "indirect specular"},
    {ComponentId::indirect_glossy, "indirect_glossy", BufferId::indirect_glossy, true, 2, 0.05, "-psg", "-ptg",
     "indirect glossy"},
    {ComponentId::glass_reflection, "glass_reflection", BufferId::glass_reflection, true, 4, 0.05, "-psr", "-ptr",
     "glass reflection"},
}};
static_assert([] {
  for (std::size_t i = 0; i < kComponentTable.size(); ++i)
    if (static_cast<std::size_t>(kComponentTable[i].id) != i) return false;
  return true;
}(), "the table's rows are in ComponentId order");
// The direct pass takes the non-breakable components with rpict's -ps/-pt.
static_assert([] {
  for (const ComponentInfo& c : kComponentTable)
    if (!c.breakable && (c.buffer != BufferId::direct || c.default_spacing != kComponentTable[0].default_spacing ||
                         c.default_threshold != kComponentTable[0].default_threshold))
      return false;
  return true;
}(), "every non-breakable component is in the direct pass, with its settings");

constexpr const ComponentInfo& componentInfo(ComponentId id) { return kComponentTable[static_cast<std::size_t>(id)]; }
constexpr std::size_t index(ComponentId id) { return static_cast<std::size_t>(id); }
constexpr std::size_t index(BufferId id) { return static_cast<std::size_t>(id); }

constexpr std::string_view componentName(ComponentId id) { return componentInfo(id).name; }

// The breakable components, in buffer order.
inline constexpr int kBreakableCount = [] {
  int n = 0;
  for (const ComponentInfo& c : kComponentTable) n += c.breakable;
  return n;
}();
inline constexpr std::array<ComponentId, kBreakableCount> kBreakableComponents = [] {
  std::array<ComponentId, kBreakableCount> out{};
  std::size_t n = 0;
  for (const ComponentInfo& c : kComponentTable)
    if (c.breakable) out[n++] = c.id;
  return out;
}();
static_assert(kBreakableCount + 1 == kBufferCount, "a buffer for the direct pass and one per breakable component");

// The component a buffer holds: the breakable one, or direct for the direct pass.
constexpr ComponentId bufferComponent(BufferId b) {
  for (const ComponentInfo& c : kComponentTable)
    if (c.buffer == b && (c.breakable || b == BufferId::direct)) return c.id;
  return ComponentId::count;
}
// The buffer's name in capict's outputs (-oc files, -oe layers, -om maps).
constexpr std::string_view bufferName(BufferId b) { return componentName(bufferComponent(b)); }
static_assert(bufferName(BufferId::glass_reflection) == "glass_reflection");

// Which components to compute: bit (1 << ComponentId).
using ComponentMask = std::uint32_t;
inline constexpr ComponentMask kAllComponents = (1u << kComponentCount) - 1;
inline constexpr ComponentMask componentBit(ComponentId c) { return 1u << static_cast<int>(c); }
// The components of a buffer's pass (the non-breakable ones for the direct pass).
constexpr ComponentMask bufferMask(BufferId b) {
  ComponentMask m = 0;
  for (const ComponentInfo& c : kComponentTable)
    if (c.buffer == b) m |= componentBit(c.id);
  return m;
}

// A primary ray's radiance split by component.
struct Components {
  std::array<rad::Color, kComponentCount> radiance{};
  rad::Color total() const {
    rad::Color sum;
    for (const auto& c : radiance) sum += c;
    return sum;
  }
};

}  // namespace engine
