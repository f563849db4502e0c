// apict: classic adaptive sampling over the -x -y grid (the paper's §2.1):
// trace the corners of squares -ps cells apart, subdivide where corners differ
// by more than -pt, interpolate elsewhere. With -ps 1 every cell is traced and
// the picture equals tpict's for the same seed.
// Usage: apict [rpict options] scene.rad ... > picture.hdr
#include <unistd.h>

#include <cstring>
#include <functional>

#include "engine/sampling/adaptive_grid.h"
#include "engine/sampling/image_render.h"
#include "engine/shell/interrupts.h"
#include "engine/shell/render_session.h"
#include "rad/options.h"

namespace {
constexpr const char* kUsage =
    "apict: classic adaptive sampling over the -x -y grid.\n"
    "usage: apict [rpict options] scene.rad ... > picture.hdr\n"
    "Corners of squares -ps cells apart are traced; squares whose corners differ by\n"
    "more than -pt are split down to single cells, the others interpolated.\n"
    "-ps 1 traces every cell (the same picture as tpict). apict -defaults lists\n"
    "every option; -n N sets the thread count.\n";

// SIGINT, SIGTERM, SIGHUP: the handler only records the signal; the render
// polls it (engine/sampling/cancel.h). A second signal ends the process at once.
engine::CancelFlag interrupted{0};  // the one global: a signal handler has no other way out
void onInterrupt(int signal_number) {
  if (interrupted.exchange(signal_number) != 0) _exit(engine::kExitSignal);
}
}  // namespace

int main(int argc, char** argv) {
  engine::installInterruptHandler(onInterrupt);
  // The process environment is read here only, and passed down.
  return engine::runRenderer(argc, argv, rad::environmentLookup(environ), {kUsage, {}, {}, [](engine::RenderSession& session) {
    const engine::ImageSetup& image = session.image();
    const engine::Tracer& tracer = session.tracer();
    // The whole grid is sampled first (squares need their neighbours), then
    // streamed out.
    engine::AdaptiveTest test;
    test.spacing = session.command().picture.sample_spacing;
    test.threshold = session.command().picture.sample_threshold;
    // The tiles go through the tracer, whose irradiance cache then fills in
    // an order fixed by the grid (with -ps 1 tpict's order).
    test.runner = [&tracer, &session](std::size_t count, const std::function<void(std::size_t)>& task) {
      engine::runCancellable([&tracer](std::size_t n, const std::function<void(std::size_t)>& t) { tracer.runTasks(n, t); },
                             session.cancel(), count, task);
    };
    const engine::AdaptiveResult grid = engine::adaptiveSample(
        image.xres, image.yres, [&](int x, int row) -> engine::CellSample {
          engine::Sampler sampler = engine::cellSampler(image, x, row);
          auto ray = engine::cellRay(image, x, row, sampler);
          // Components summed in their order, as tpict and capict sum them.
          return ray ? tracer.traceComponents(*ray, sampler).total() : rad::Color{};
        }, test);
    // The grid is whole before any row is written: apict interrupted while
    // sampling leaves no picture (while writing, the rows written so far),
    // and -r/-ro sample the whole grid again, writing the rows still missing.
    session.writePicture([&](int begin, int end, rad::Color* out, float* depth) {
      std::memcpy(out, grid.value.data() + static_cast<size_t>(begin) * image.xres,
                  sizeof(rad::Color) * static_cast<size_t>(end - begin) * image.xres);
      if (depth) engine::primaryDepthRows(tracer, image, begin, end, depth);
    });
  }}, &interrupted);
}
