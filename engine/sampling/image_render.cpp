#include "engine/sampling/image_render.h"

#include <functional>

namespace engine {

std::optional<Ray> cellRay(const ImageSetup& s, int x, int row_from_top, Sampler& sampler) {
  const int y = s.yres - 1 - row_from_top;
  const double jx = 0.5 + s.jitter * (0.5 - sampler.next1D());
  const double jy = 0.5 + s.jitter * (0.5 - sampler.next1D());
  const auto vr = rad::viewRay(s.frame, (x + jx) / s.xres, (y + jy) / s.yres);
  if (!vr) return std::nullopt;
  Ray ray;
  ray.origin_world = vr->origin_world;
  ray.dir_world = vr->direction_unit;
  if (vr->max_distance_world > 0) ray.tmax = vr->max_distance_world;
  return ray;
}

void renderStratifiedRows(const Tracer& tracer, const ImageSetup& s, int row_begin, int row_end,
                          rad::Color* out) {
  const TaskRunner run = [&tracer](std::size_t count, const std::function<void(std::size_t)>& task) {
    tracer.runTasks(count, task);
  };
  forEachInTiles(run, s.xres, row_begin, row_end, kTileCells, [&](int x, int row) {
    Sampler sampler = cellSampler(s, x, row);
    rad::Color c;
    // The sum of the components in ComponentId order, as capict
    // composites its buffers (Tracer::trace() gives the same).
    if (auto ray = cellRay(s, x, row, sampler)) c = tracer.traceComponents(*ray, sampler).total();
    out[static_cast<size_t>(row - row_begin) * s.xres + x] = c;
  });
}

}  // namespace engine
