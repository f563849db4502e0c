#pragma once
// What every renderer program does around its sampling strategy: parse the
// command line, set up the view and resolution, read the scene and build the
// tracer (all the validation, before any output), then stream the picture
// with rpict's header and progress reports.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/sampling/image_render.h"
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
  // `library` is the toolchain's own library (rad::toolchainLibrary of the
  // program's path), searched after RAYPATH.
  RenderSession(const std::vector<std::string>& argv, const ExtraOptions& extra,
                const rad::EnvironmentLookup& environment, std::string library = rad::toolchainLibrary({}));
  ~RenderSession();

  // Prints -defaults or -version when asked for; true if it did (then exit 0).
  bool answerInfoRequest() const;

  // View, resolution, scene and tracer. Throws on bad input (scene errors carry
  // file:line). Nothing has been written when it throws.
  void prepare();

  const RenderCommand& command() const { return cmd_; }
  const ImageSetup& image() const { return setup_; }
  const Tracer& tracer() const { return *tracer_; }
  int threads() const { return threads_; }
  // The picture header (rpict's lines) this session writes.
  rad::Header outputHeader() const;

  // Computes rows [begin, end) of the picture into `out` (xres per row).
  using RowProducer = std::function<void(int row_begin, int row_end, rad::Color* out)>;
  // Writes the header and then the rows, band by band as `produce` makes them,
  // with progress reports; stdout is flushed after every band. `band_rows`
  // > 0 fixes the band (tpict's tiles need bands that do not depend on the
  // thread count); 0: a few rows per thread.
  void writePicture(const RowProducer& produce, int band_rows = 0);

 private:
  std::string program_;
  RenderCommand cmd_;
  std::unique_ptr<parser::Scene> scene_;
  std::vector<std::string> octree_header_;  // an octree's header lines, when the scene is one
  std::unique_ptr<Tracer> tracer_;
  ImageSetup setup_;
  double pixel_aspect_ = 1.0;
  int threads_ = 1;
  std::unique_ptr<class ParallelismLimit> limit_;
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
int runRenderer(int argc, char** argv, const rad::EnvironmentLookup& environment, const RendererProgram& program);

}  // namespace engine
