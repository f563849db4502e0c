#include "engine/shell/render_session.h"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "engine/shell/octree_loader.h"
#include "engine/shell/picture_output.h"
#include "engine/shell/progress.h"
#include "rad/error.h"
#include "rad/program.h"
#include "rad/raypath.h"

namespace engine {

class ParallelismLimit {
 public:
  explicit ParallelismLimit(int threads)
      : control_(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads)) {}

 private:
  tbb::global_control control_;
};

RenderSession::RenderSession(const std::vector<std::string>& argv, const ExtraOptions& extra,
                             const rad::EnvironmentLookup& environment)
    : program_(programName(argv)), cmd_(parseRenderCommand(argv, extra, environment)) {}

RenderSession::~RenderSession() = default;

bool RenderSession::answerInfoRequest() const {
  using Request = rad::ParsedCommandLine::Request;
  if (cmd_.request == Request::kShowDefaults) {
    std::fputs(cmd_.defaults_text.c_str(), stdout);
    return true;
  }
  if (cmd_.request == Request::kShowVersion) {
    std::printf("%s\n", rad::kSoftwareVersion);
    return true;
  }
  return false;
}

void RenderSession::prepare() {
  if (cmd_.scene_files.empty())
    throw rad::FormatError("no scene files given (usage: " + program_ + " [options] scene.rad ...)");
  const rad::ViewFrame frame = rad::setupView(cmd_.view);
  const rad::FittedResolution res = rad::fitResolution(
      frame.aspect(), cmd_.picture.pixel_aspect, cmd_.picture.x_max_pixels, cmd_.picture.y_max_pixels);
  pixel_aspect_ = res.pixel_aspect;

  parser::ParseOptions scene_options;
  scene_options.commands.raypath = cmd_.raypath;
  scene_ = std::make_unique<parser::Scene>(parser::parseFiles(cmd_.scene_files, scene_options));
  RenderOptions render = cmd_.render;
  render.function_path = rad::withToolchainLibrary(cmd_.raypath);
  if (render.uncorrelated)
    render.seed = static_cast<std::uint64_t>(
        std::chrono::system_clock::now().time_since_epoch().count());
  tracer_ = std::make_unique<Tracer>(*scene_, render, octreeLoader(cmd_.raypath, scene_options));
  // Radiance's warning form; -w turns them off.
  if (cmd_.picture.warnings)
    for (const std::string& w : tracer_->warnings()) std::fprintf(stderr, "%s: warning - %s\n", program_.c_str(), w.c_str());

  threads_ = cmd_.picture.threads > 0 ? cmd_.picture.threads : tbb::info::default_concurrency();
  limit_ = std::make_unique<ParallelismLimit>(threads_);
  setup_ = ImageSetup{frame, res.x_pixels, res.y_pixels, cmd_.picture.pixel_jitter, render.seed};
}

rad::Header RenderSession::outputHeader() const {
  return rendererHeader(cmd_.header_words, cmd_.view, pixel_aspect_, cmd_.picture.output_xyz);
}

void RenderSession::writePicture(const RowProducer& produce) {
  rad::ByteOutput out(stdout, "<stdout>");
  ScanlineWriter writer(out, outputHeader(), setup_.xres, setup_.yres, cmd_.picture.output_xyz);
  ProgressReporter progress(program_, cmd_.picture.report_interval_s, isatty(STDERR_FILENO) != 0);
  progress.start(tracer_->rayCount());
  // Bands of rows: enough work per band for every thread, small enough that
  // scanlines stream out steadily.
  const int band = std::max(1, std::min(setup_.yres, 8 * threads_));
  std::vector<rad::Color> rows(static_cast<size_t>(band) * setup_.xres);
  for (int row = 0; row < setup_.yres; row += band) {
    const int end = std::min(setup_.yres, row + band);
    produce(row, end, rows.data());
    writer.writeRows(rows.data(), end - row);
    progress.update(end, setup_.yres, tracer_->rayCount());
  }
  progress.finish(tracer_->rayCount());
  // With -t, what the irradiance cache holds at the end (rpict says nothing
  // of it; bench/ambient_bench.sh reads this line).
  if (const Tracer::AmbientStats cache = tracer_->ambientStats(); cmd_.picture.report_interval_s > 0 && cache.records)
    std::fprintf(stderr, "%s: ambient cache %zu records, %zu bytes\n", program_.c_str(), cache.records, cache.bytes);
}

int runRenderer(int argc, char** argv, const rad::EnvironmentLookup& environment, const RendererProgram& program) {
  const std::vector<std::string> args(argv, argv + argc);
  const std::string name = programName(args);
  if (args.size() == 2 && args[1] == "--help") {
    std::fputs(program.usage.c_str(), stdout);
    return 0;
  }
  return rad::runProgram(name, [&] {
    RenderSession session(args, program.options, environment);
    if (session.answerInfoRequest()) return 0;
    if (program.validate) program.validate(session.command());
    session.prepare();
    program.render(session);
    return 0;
  });
}

}  // namespace engine
