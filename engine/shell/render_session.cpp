#include "engine/shell/render_session.h"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>

#include "engine/shell/picture_output.h"
#include "engine/shell/progress.h"
#include "parser/octree_loader.h"
#include "parser/scene_arguments.h"
#include "rad/byte_io.h"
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
                             const rad::EnvironmentLookup& environment, std::string library)
    : program_(programName(argv)), cmd_(parseRenderCommand(argv, extra, environment)) {
  cmd_.library = std::move(library);
}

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
  const rad::ViewFrame frame = rad::setupView(cmd_.view);
  const rad::FittedResolution res = rad::fitResolution(
      frame.aspect(), cmd_.picture.pixel_aspect, cmd_.picture.x_max_pixels, cmd_.picture.y_max_pixels);
  pixel_aspect_ = res.pixel_aspect;

  parser::ParseOptions scene_options;
  scene_options.commands.raypath = cmd_.raypath;
  scene_options.commands.library = cmd_.library;
  // .rad files, '!' commands, or one octree (its cube and header kept, as rpict's).
  parser::SceneInput input;
  if (!cmd_.scene_files.empty()) {
    input = parser::readSceneArguments(cmd_.scene_files, scene_options);
  } else {
    // As rpict given no octree: one octree on standard input (a pipe or a
    // file, `oconv x.rad | tpict ...`), never a terminal's typing.
    if (isatty(STDIN_FILENO) != 0)
      throw rad::FormatError("no scene given, and standard input is a terminal (usage: " + program_ +
                             " [options] scene.rad ... or " + program_ + " [options] < scene.oct)");
    const std::vector<std::uint8_t> bytes = rad::ByteInput::open("-").readRest();
    input = parser::readOctreeStream(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                                     "standard input", scene_options);
  }
  scene_ = std::make_unique<parser::Scene>(std::move(input.scene));
  octree_header_ = std::move(input.octree_header);
  std::optional<SceneCube> cube;
  if (input.cube) cube = SceneCube{Vec3(input.cube->origin[0], input.cube->origin[1], input.cube->origin[2]), input.cube->size};
  RenderOptions render = cmd_.render;
  render.function_path = rad::withToolchainLibrary(cmd_.raypath, cmd_.library);
  if (render.uncorrelated)
    render.seed = static_cast<std::uint64_t>(
        std::chrono::system_clock::now().time_since_epoch().count());
  tracer_ = std::make_unique<Tracer>(*scene_, render, 
                                     [scene_options](const std::string& file, const parser::Place& where) {
                                       return parser::loadInstanceOctree(file, where, scene_options);
                                     }, cube);
  // Radiance's warning form; -w turns them off.
  if (cmd_.picture.warnings)
    for (const std::string& w : tracer_->warnings()) std::fprintf(stderr, "%s: warning - %s\n", program_.c_str(), w.c_str());

  threads_ = cmd_.picture.threads > 0 ? cmd_.picture.threads : tbb::info::default_concurrency();
  limit_ = std::make_unique<ParallelismLimit>(threads_);
  setup_ = ImageSetup{frame, res.x_pixels, res.y_pixels, cmd_.picture.pixel_jitter, render.seed};
}

rad::Header RenderSession::outputHeader() const {
  rad::Header h = rendererHeader(cmd_.header_words, cmd_.view, pixel_aspect_, cmd_.picture.output_xyz);
  if (octree_header_.empty()) return h;
  // rpict copies the octree's header (its "#?RADIANCE" line first) before
  // its own lines.
  std::vector<std::string> lines = octree_header_;
  lines.insert(lines.end(), h.lines.begin() + 1, h.lines.end());
  h.lines = std::move(lines);
  return h;
}

void RenderSession::writePicture(const RowProducer& produce, int band_rows) {
  rad::ByteOutput out(stdout, "<stdout>");
  ScanlineWriter writer(out, outputHeader(), setup_.xres, setup_.yres, cmd_.picture.output_xyz);
  ProgressReporter progress(program_, cmd_.picture.report_interval_s, isatty(STDERR_FILENO) != 0);
  progress.start(tracer_->rayCount());
  // Bands of rows: enough work per band for every thread, small enough that
  // scanlines stream out steadily.
  const int band = std::max(1, std::min(setup_.yres, band_rows > 0 ? band_rows : 8 * threads_));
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
    // The installed program's library is beside its bin/ (rad/raypath.h).
    RenderSession session(args, program.options, environment, rad::toolchainLibrary(rad::executablePath()));
    if (session.answerInfoRequest()) return 0;
    if (program.validate) program.validate(session.command());
    session.prepare();
    program.render(session);
    return 0;
  });
}

}  // namespace engine
