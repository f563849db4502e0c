// tpict: stratified supersampling, the paper's baseline renderer. One jittered
// sample per grid cell at the -x -y given (reduce afterwards, e.g. with
// pfilt -x /3 -y /3 -r .6); rpict's options, header and output.
// Usage: tpict [rpict options] scene.rad ... > picture.hdr
#include <unistd.h>

#include "engine/sampling/image_render.h"
#include "engine/shell/interrupts.h"
#include "engine/shell/render_session.h"
#include "rad/options.h"

namespace {
constexpr const char* kUsage =
    "tpict: stratified supersampling: one jittered sample (-pj) per grid cell.\n"
    "usage: tpict [rpict options] scene.rad ... > picture.hdr\n"
    "Reduce the grid afterwards, e.g. pfilt -x /3 -y /3 -r .6. rpict's options apply\n"
    "(tpict -defaults lists them with their values); -n N sets the thread count\n"
    "(default: all cores); the picture is the same whatever the thread count.\n";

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
    // Bands of whole tile rows, the same for any thread count (tile_order.h).
    session.writePicture(
        [&](int begin, int end, rad::Color* out, float* depth) {
          engine::renderStratifiedRows(session.tracer(), session.image(), begin, end, out, depth, session.cancel());
        },
        engine::kBandTiles * engine::kTileCells);
  }}, &interrupted);
}
