#include "engine/sampling/image_render.h"

#include <tbb/parallel_for.h>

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
                          rad::Color* out, float* depth, const CancelFlag* cancel) {
  const TaskRunner run = [&tracer, cancel](std::size_t count, const std::function<void(std::size_t)>& task) {
    runCancellable([&tracer](std::size_t n, const std::function<void(std::size_t)>& t) { tracer.runTasks(n, t); },
                   cancel, count, task);
  };
  forEachInTiles(run, s.xres, row_begin, row_end, kTileCells, [&](int x, int row) {
    Sampler sampler = cellSampler(s, x, row);
    rad::Color c;
    double distance = 0;
    // The sum of the components in ComponentId order, as capict
    // composites its buffers (Tracer::trace() gives the same, and with it
    // the ray's effective distance for -z).
    if (auto ray = cellRay(s, x, row, sampler)) {
      if (depth) {
        const TraceResult r = tracer.trace(*ray, RayState{}, sampler);
        c = r.radiance;
        distance = r.distance;
      } else {
        c = tracer.traceComponents(*ray, sampler).total();
      }
    }
    const std::size_t i = static_cast<size_t>(row - row_begin) * s.xres + x;
    out[i] = c;
    if (depth) depth[i] = static_cast<float>(distance);
  });
}

void primaryDepthRows(const ComponentTracer& tracer, const ImageSetup& s, int row_begin, int row_end, float* depth) {
  tbb::parallel_for(row_begin, row_end, [&](int row) {
    for (int x = 0; x < s.xres; ++x) {
      Sampler sampler = cellSampler(s, x, row);
      double distance = 0;
      if (auto ray = cellRay(s, x, row, sampler)) {
        const std::optional<PrimaryHit> hit = tracer.tracePrimary(*ray, sampler);
        distance = hit ? hit->travelled + hit->hit.t : kHuge;
      }
      depth[static_cast<size_t>(row - row_begin) * s.xres + x] = static_cast<float>(distance);
    }
  });
}

}  // namespace engine
