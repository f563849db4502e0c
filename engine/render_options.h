#pragma once
// The rpict options that govern the ray calculation, as one immutable struct
// filled by the program's option parser. Names say what and in which unit;
// comments give the rpict option and its default.
#include <cstdint>
#include <string>
#include <vector>

#include "rad/color.h"
#include "rad/raypath.h"

namespace engine {

struct RenderOptions {
  // Direct lighting.
  double source_jitter = 0.0;          // -dj: fraction of a source part's size
  double source_subdivision = 0.25;    // -ds: part size / distance ratio (0: one sample)
  double shadow_threshold = 0.05;      // -dt: relative potential below which tests stop
  double shadow_certainty = 0.5;       // -dc
  int virtual_relays = 1;              // -dr: mirror reflections of sources
  int virtual_pretest_per_sr = 512;    // -dp
  bool sources_visible = true;         // -dv
  // Specular.
  double specular_sampling = 1.0;      // -ss
  double specular_threshold = 0.15;    // -st
  bool back_faces_visible = true;      // -bv
  // Ambient.
  rad::Color ambient_value{0.f, 0.f, 0.f};  // -av, W/sr/m^2
  int ambient_value_weight = 0;             // -aw
  int ambient_bounces = 0;                  // -ab
  double ambient_accuracy = 0.2;            // -aa (0: no cache)
  int ambient_resolution = 64;              // -ar
  int ambient_divisions = 512;              // -ad
  int ambient_supersamples = 128;           // -as
  std::string ambient_file;                 // -af
  // -ao (on by default, not rpict's): the irradiance cache fills in a fixed
  // order of tasks and waves (AmbientCalculator::runTasks), so that the
  // picture is the same whatever the thread count; off, records are
  // published as threads make them (faster to fill, order-dependent).
  bool ambient_ordered_fill = true;
  // -ae/-ai, -aE/-aI: rpict's one set of modifier names, either excluded
  // from the ambient calculation (they take -av) or the only ones included.
  enum class AmbientSet : std::uint8_t { none, exclude, include };
  AmbientSet ambient_set = AmbientSet::none;
  std::vector<std::string> ambient_set_names;
  // Where function files, data files, pictures and fonts (and rayinit.cal)
  // are found: RAYPATH, then the toolchain's own library.
  std::string function_path = rad::withToolchainLibrary(rad::kDefaultRaypath, rad::toolchainLibrary({}));
  // The global participating medium (m_mist.c, rayparticipate()).
  rad::Color medium_extinction{0.f, 0.f, 0.f};  // -me: per unit length
  rad::Color medium_albedo{0.f, 0.f, 0.f};      // -ma: 0..1
  double medium_eccentricity = 0.0;             // -mg: Henyey-Greenstein g
  double medium_sampling = 0.0;                 // -ms: distance between in-scattering samples (0: one)
  // Limits.
  int max_reflections = 7;     // -lr (<= 0: Russian roulette, see rpict-options.md §5)
  double min_weight = 1e-4;    // -lw
  // Misc.
  bool irradiance = false;     // -i
  bool uncorrelated = false;   // -u: seed from the clock instead of 0
  std::uint64_t seed = 0;      // the random seed all pixel streams derive from
};

}  // namespace engine
