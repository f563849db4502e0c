#pragma once
// The participating medium a ray travels in (Radiance's cext, albedo, gecc
// and slights): the global one of rpict's -me/-ma/-mg, and what mist
// volumes add to it between their boundaries. The closed forms here are
// rayparticipate()'s and srcscatter()'s: extinction along a segment, the
// ambient light scattered into it, the Henyey-Greenstein phase function.
#include <array>
#include <cmath>
#include <cstdint>

#include "rad/color.h"
#include "rad/maths.h"

namespace engine {

// Most light sources a ray can scatter at once (Radiance's MAXSLIST), and
// most sample points along one ray per source (MAXSSAMP).
inline constexpr int kMaxScatterSources = 32;
inline constexpr int kMaxScatterSamples = 16;

// The light sources whose light scatters into a ray (indices into
// LightSources::sources), in the order mist volumes added them.
struct ScatterSources {
  int count = 0;
  std::array<std::int32_t, kMaxScatterSources> index{};
  bool contains(std::int32_t s) const {
    for (int i = 0; i < count; ++i)
      if (index[static_cast<std::size_t>(i)] == s) return true;
    return false;
  }
};

struct Medium {
  rad::Color extinction{0.f, 0.f, 0.f};  // per unit length: absorption plus scattering
  rad::Color albedo{0.f, 0.f, 0.f};      // scattering / extinction
  double eccentricity = 0;               // Henyey-Greenstein g (0: isotropic)
  // Null or empty: no source scatters into the ray. Points at a list that
  // outlives the ray (a mist shader's frame, a recorded first hit).
  const ScatterSources* sources = nullptr;

  static double maxOf(const rad::Color& c) { return std::fmax(std::fmax(c[0], c[1]), c[2]); }
  // rayparticipate()'s test: a medium that does anything at all.
  bool present() const { return maxOf(extinction) > 1.0 / rad::kHuge; }
  bool scatters() const { return maxOf(albedo) > rad::kTiny; }
};

// The fraction of light left after `length` of the medium; shadow rays
// (towards light sources) lose only the absorbed part, as in Radiance.
inline rad::Color transmittance(const Medium& m, double length, bool shadow) {
  rad::Color out;
  for (int i = 0; i < 3; ++i) {
    double x = length * m.extinction[i];
    if (shadow) x *= 1.0 - m.albedo[i];
    out[i] = x <= rad::kTiny ? 1.f : x > 92.0 ? 0.f : static_cast<float>(std::exp(-x));
  }
  return out;
}

// rayorigin()'s estimate of what the medium a parent ray crossed takes from
// its child's weight: on the least extinguished channel, ignored below 0.1.
inline double weightAfter(const Medium& m, double length) {
  if (!m.present()) return 1.0;
  const double re = std::fmin(std::fmin(m.extinction[0], m.extinction[1]), m.extinction[2]) * length;
  if (re <= 0.1) return 1.0;
  return re > 92.0 ? 0.0 : std::exp(-re);
}

// The ambient light (-av) a segment of transmittance `t` scatters towards
// its origin: albedo x ambient x (1 - t).
inline rad::Color ambientInscatter(const Medium& m, const rad::Color& ambient, const rad::Color& t) {
  rad::Color out;
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(double{m.albedo[i]} * ambient[i] * (1.0 - t[i]));
  return out;
}

// The Henyey-Greenstein phase function times 4 pi (1 for g = 0), for light
// going along `cos_angle` (the cosine between the ray and the direction to
// the source).
inline double henyeyGreenstein4Pi(double g, double cos_angle) {
  if (g <= rad::kTiny) return 1.0;
  const double d = 1.0 + g * g - 2.0 * g * cos_angle;
  return (1.0 - g * g) / (d * std::sqrt(d));
}

// How many sample points srcscatter() takes along a segment of `length`
// with -ms `spacing`.
inline int scatterSampleCount(double length, double spacing) {
  if (spacing <= rad::kTiny) return 1;
  const double n = length / spacing + 0.5;
  if (n < 1) return 1;
  return n > kMaxScatterSamples ? kMaxScatterSamples : static_cast<int>(n);
}

// What the segments a primary ray crossed before its first hit do to the
// light from it: radiance x transmittance + inscatter, composed segment by
// segment from the first hit back to the eye, the same way whether the
// tracer shades the first hit at once (tpict) or later (capict's passes).
struct PrimaryMedium {
  rad::Color transmittance{1.f, 1.f, 1.f};
  rad::Color inscatter{0.f, 0.f, 0.f};
  std::uint32_t segments = 0;  // segments composed so far (each draws its own stream)
  // The segment of the first shaded hit (the innermost) has been seen: it
  // changes the split in place, the others compose here.
  bool first_done = false;
};

}  // namespace engine
