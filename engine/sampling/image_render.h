#pragma once
// Turning grid cells into primary rays, and tpict's stratified supersampling:
// one jittered sample per cell, computed in parallel, identical whatever the
// thread count (each cell's random stream depends on the cell alone).
#include <cstdint>
#include <optional>

#include "engine/ray.h"
#include "engine/sampler.h"
#include "engine/sampling/cancel.h"
#include "engine/sampling/tile_order.h"
#include "engine/tracer.h"
#include "rad/color.h"
#include "rad/view.h"

namespace engine {

struct ImageSetup {
  rad::ViewFrame frame;
  int xres = 0, yres = 0;       // grid cells (pixels for tpict)
  double jitter = 0.67;         // -pj
  std::uint64_t seed = 0;
};

// The sampler for cell (x, row), row 0 at the top: its stream is fixed by the
// seed and the cell index only.
inline Sampler cellSampler(const ImageSetup& s, int x, int row, std::uint32_t sample = 0) {
  return Sampler(s.seed, static_cast<std::uint64_t>(row) * static_cast<std::uint64_t>(s.xres) + x, sample);
}

// rpict's sample position for cell (x, y), y = 0 at the bottom: ((x + j)/X, (y + j)/Y)
// with j = 0.5 + pj (0.5 - rand) drawn per coordinate. No ray when the
// position lies outside a fisheye view's circle.
std::optional<Ray> cellRay(const ImageSetup& s, int x, int row_from_top, Sampler& sampler);

// Radiance of one jittered sample in each cell of rows [row_begin, row_end),
// written row-major into `out` (xres values per row). The cells go to the
// threads in tiles through tracer.runTasks (tile_order.h): with the
// irradiance cache, the picture is the same whatever the thread count when
// the rows come in bands of kBandTiles tile rows (RenderSession's
// writePicture with that band), and then the same as apict -ps 1's.
//
// `depth`, when given, receives each cell's rpict -z value the same way:
// the effective distance of its ray (Tracer::trace's, kHuge when it hits
// nothing), 0 for a cell without a ray. `cancel`: see cancel.h (tiles stop,
// RenderCancelled is thrown).
void renderStratifiedRows(const Tracer& tracer, const ImageSetup& s, int row_begin, int row_end,
                          rad::Color* out, float* depth = nullptr, const CancelFlag* cancel = nullptr);

// The -z values of rows [row_begin, row_end) for the adaptive renderers,
// whose interpolated cells have no ray of their own: the distance from the
// view origin to the first surface along each cell's primary ray (the same
// jittered ray as its sample), kHuge when it hits nothing, 0 without a ray.
void primaryDepthRows(const ComponentTracer& tracer, const ImageSetup& s, int row_begin, int row_end, float* depth);

}  // namespace engine
