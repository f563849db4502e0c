#pragma once
// What every renderer program does around its sampling strategy: parse the
// command line, set up the view and resolution, read the scene and build the
// tracer (all the validation, before any output), then stream the picture
// with rpict's header and progress reports.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/sampling/cancel.h"
#include "engine/sampling/image_render.h"
#include "engine/shell/recover.h"
#include "engine/shell/render_command.h"
#include "engine/tracer.h"
#include "parser/scene.h"
#include "rad/header.h"
#include "rad/raypath.h"
#include "rad/view.h"

namespace engine {

class RenderSession {
 public:
  // Parses argv; throws rad::FormatError / rad::IoError on bad options.
  // `environment` is the process environment, which main() reads and passes
  // (rad::environmentLookup(environ)): $VAR words take their values from it,
  // and RAYPATH tells where the scene's inline xform commands find files.
  // `cancel` (may be null): the flag main()'s signal handler sets (cancel.h).
  // `library` is the toolchain's own library (rad::toolchainLibrary of the
  // program's path), searched after RAYPATH.
  RenderSession(const std::vector<std::string>& argv, const ExtraOptions& extra,
                const rad::EnvironmentLookup& environment, const CancelFlag* cancel = nullptr,
                std::string library = rad::toolchainLibrary({}));
  ~RenderSession();

  // Prints -defaults or -version when asked for; true if it did (then exit 0).
  bool answerInfoRequest() const;

  // View, resolution, scene and tracer. Throws on bad input (scene errors carry
  // file:line). Nothing has been written when it throws. With -r/-ro, the
  // old picture is read here and its view and resolution replace the
  // command's (as rpict takes them from it).
  void prepare();

  // The next picture to render (after prepare()). Without -S there is one,
  // the command line's view: the first call gives kRender, the next kEnd.
  // With -S every picture is a frame: the next view line on standard input
  // (rpict's: VIEW= or a renderer's command line) changes the view, frames
  // are numbered from -S, and kEnd comes at the input's end; with -pm each
  // frame after the first blurs from the previous frame's view. With -o the
  // picture goes to its own file (%d: the frame number), created new: in a
  // sequence a frame whose file exists is skipped (kSkip), as rpict does
  // not clobber it; a single picture's existing file is an error.
  enum class Frame : std::uint8_t { kRender, kSkip, kEnd };
  Frame nextFrame();
  // Pictures written so far.
  int picturesWritten() const { return pictures_; }

  const RenderCommand& command() const { return cmd_; }
  const ImageSetup& image() const { return setup_; }
  const Tracer& tracer() const { return *tracer_; }
  int threads() const { return threads_; }
  const CancelFlag* cancel() const { return cancel_; }
  // -z given: the producer must fill the depth rows.
  bool wantsDepth() const { return !cmd_.files.depth_file.empty(); }
  // The picture header (rpict's lines) this session writes.
  rad::Header outputHeader() const;

  // Computes rows [begin, end) of the picture into `out` (xres per row), and
  // their -z values into `depth` unless it is null.
  using RowProducer = std::function<void(int row_begin, int row_end, rad::Color* out, float* depth)>;
  // Writes the header and then the rows, band by band as `produce` makes them,
  // with progress reports; stdout is flushed after every band, and the -z
  // file's rows are written before the picture's. `band_rows` > 0 fixes the
  // band (tpict's tiles need bands that do not depend on the thread count);
  // 0: a few rows per thread. With -r/-ro the recovered scanlines come
  // first, and the bands start at the one holding the first missing row
  // (its earlier rows are computed again but not written), so that every
  // band is the one an uninterrupted run computes. Throws RenderCancelled
  // between bands once the flag is set. -ro writes to the recover file's
  // name: the old file is renamed aside until its rows are copied, as
  // rpict does; -r writes to stdout and removes the old file once copied.
  void writePicture(const RowProducer& produce, int band_rows = 0);

 private:
  std::string program_;
  RenderCommand cmd_;
  std::unique_ptr<parser::Scene> scene_;
  std::vector<std::string> octree_header_;  // an octree's header lines, when the scene is one
  std::unique_ptr<Tracer> tracer_;
  // The view of the picture being made, and the frame before it (-S).
  void setupFrame(const std::optional<rad::ViewFrame>& previous);
  rad::View view_;
  int frame_ = 0;        // the frame number (-S), 0 for a single picture
  int frames_started_ = 0;
  int pictures_ = 0;
  std::uint64_t seed_ = 0;
  std::FILE* output_ = stdout;
  std::string output_name_ = "<stdout>";
  void closeOutput();
  ImageSetup setup_;
  double pixel_aspect_ = 1.0;
  int threads_ = 1;
  std::unique_ptr<class ParallelismLimit> limit_;
  const CancelFlag* cancel_ = nullptr;
  std::optional<SalvagedPicture> salvaged_;  // -r / -ro
};

// What a renderer program adds to the shared shell: its --help text, its own
// options, a check of them before the scene is read, and its sampling.
struct RendererProgram {
  std::string usage;
  ExtraOptions options;                                   // may be empty
  // May be empty. Checks the program's options against the parsed command
  // (throws rad::FormatError) and completes them from it.
  std::function<void(const RenderCommand&)> validate;
  std::function<void(RenderSession&)> render;             // the session is prepared
};

// main() for the renderer programs: --help prints the usage; otherwise the
// command line is parsed, -defaults and -version answered, the program's
// options validated, the session prepared and the picture rendered, all
// through rad::runProgram, which turns exceptions into "program: message"
// and an exit status (1 for bad input, 2 for system and internal errors).
// `environment` is the process's, which main() reads (library code does not).
// `cancel`: the flag the program's signal handler sets (interrupts.h);
// a cancelled render reports "program: signal - Interrupt" and exits 3.
// -e: from the parsed command line on, messages are appended to that file
// (after rpict's "*** PID" line).
int runRenderer(int argc, char** argv, const rad::EnvironmentLookup& environment, const RendererProgram& program,
                const CancelFlag* cancel = nullptr);

}  // namespace engine
