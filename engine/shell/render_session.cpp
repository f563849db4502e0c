#include "engine/shell/render_session.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>

#include "engine/shell/depth_output.h"
#include "engine/shell/interrupts.h"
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
                             const rad::EnvironmentLookup& environment, const CancelFlag* cancel,
                             std::string library)
    : program_(programName(argv)), cmd_(parseRenderCommand(argv, extra, environment)), cancel_(cancel) {
  cmd_.library = std::move(library);
}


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
  if (!cmd_.files.recover_file.empty()) {
    SalvageResult salvage = salvagePicture(cmd_.files.recover_file, cmd_.view, cmd_.picture.output_xyz, program_);
    if (salvage.picture) {
      // rpict goes on with the old picture's view and resolution.
      salvaged_ = std::move(salvage.picture);
      cmd_.view = salvaged_->view;
      cmd_.picture.x_max_pixels = salvaged_->xres;
      cmd_.picture.y_max_pixels = salvaged_->yres;
      cmd_.picture.pixel_aspect = 0;
    } else if (cmd_.picture.warnings) {
      // -ro naming a file not there: rpict's "ghost file", a new output.
      if (cmd_.files.recover_in_place && ::access(cmd_.files.recover_file.c_str(), F_OK) != 0)
        salvage.warning = "new output file \"" + cmd_.files.recover_file + "\"";
      std::fprintf(stderr, "%s: warning - %s\n", program_.c_str(), salvage.warning.c_str());
    }
  }
  if (cmd_.picture.sequence_start > 0 && cmd_.scene_files.empty())
    throw rad::FormatError("-S: the views come from standard input, so the scene must be given as arguments");
  if ((cmd_.picture.sequence_start > 0 || !cmd_.output_spec.empty()) && !cmd_.files.recover_file.empty())
    throw rad::FormatError("-r and -ro with -S or -o: not supported yet");
  view_ = cmd_.view;
  // The view is checked before the scene is read.
  const rad::ViewFrame frame = rad::setupView(cmd_.view);
  const rad::FittedResolution res = rad::fitResolution(
      frame.aspect(), cmd_.picture.pixel_aspect, cmd_.picture.x_max_pixels, cmd_.picture.y_max_pixels);
  if (salvaged_ && (res.x_pixels != salvaged_->xres || res.y_pixels != salvaged_->yres))
    throw rad::FormatError(rad::FileLoc{cmd_.files.recover_file}, "resolution mismatch in recover file");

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
  seed_ = render.seed;
  if (cmd_.picture.sequence_start <= 0) setupFrame(std::nullopt);
}

void RenderSession::setupFrame(const std::optional<rad::ViewFrame>& previous) {
  const rad::ViewFrame frame = rad::setupView(view_);
  const rad::FittedResolution res = rad::fitResolution(
      frame.aspect(), cmd_.picture.pixel_aspect, cmd_.picture.x_max_pixels, cmd_.picture.y_max_pixels);
  pixel_aspect_ = res.pixel_aspect;
  // A view so narrow that one size rounds to no pixels: rpict writes an
  // empty picture (a 0 x 0 resolution line), with a warning, and succeeds.
  const bool empty = res.x_pixels <= 0 || res.y_pixels <= 0;
  setup_ = ImageSetup{frame, empty ? 0 : res.x_pixels, empty ? 0 : res.y_pixels, cmd_.picture.pixel_jitter,
                      seed_, cmd_.picture.pixel_dof};
  if (empty && cmd_.picture.warnings) std::fprintf(stderr, "%s: warning - empty output picture\n", program_.c_str());
  // -pm: rays blur towards the previous frame's; a frame whose view did
  // not move has nothing to blur.
  if (previous && cmd_.picture.pixel_motion > 1e-6 && !(previous->view == frame.view)) {
    setup_.previous = previous;
    setup_.motion = cmd_.picture.pixel_motion;
  }
}

RenderSession::Frame RenderSession::nextFrame() {
  closeOutput();
  const PictureOptions& pic = cmd_.picture;
  if (pic.sequence_start <= 0) {
    if (frames_started_++ > 0) return Frame::kEnd;
  } else {
    // rpict's nextview(): the next line that is a view line and sets a view option.
    // The frame before; for the first, the command line's view unless the
    // sequence starts at 1 (rpict keeps it as its last view then too).
    std::optional<rad::ViewFrame> previous;
    if (frames_started_ > 0) previous = setup_.frame;
    else if (pic.sequence_start > 1) previous = rad::setupView(cmd_.view);
    const rad::View before = view_;
    bool found = false;
    char line[4096];
    while (!found && std::fgets(line, sizeof line, stdin) != nullptr) {
      rad::View v = view_;
      if (rad::isViewLine(line, program_) && rad::scanViewOptions(v, line) > 0) {
        view_ = v;
        found = true;
      }
    }
    if (!found) return Frame::kEnd;
    frame_ = pic.sequence_start + frames_started_++;
    try {
      setupFrame(previous);
    } catch (const rad::FormatError& e) {
      view_ = before;
      throw rad::FormatError("frame " + std::to_string(frame_) + ": " + e.what());
    }
  }
  if (cmd_.output_spec.empty()) return Frame::kRender;
  char name[4096];
  std::snprintf(name, sizeof name, cmd_.output_spec.c_str(), frame_);  // validOutputSpec(): one %d at most
  const int fd = ::open(name, O_WRONLY | O_CREAT | O_EXCL, 0666);
  if (fd < 0) {
    if (errno == EEXIST && pic.sequence_start > 0) return Frame::kSkip;  // not clobbered
    throw rad::IoError(rad::FileLoc{name}, std::string("cannot open output file: ") + std::strerror(errno));
  }
  output_ = ::fdopen(fd, "wb");
  if (output_ == nullptr) {
    ::close(fd);
    output_ = stdout;
    throw rad::IoError(rad::FileLoc{name}, std::string("cannot open output file: ") + std::strerror(errno));
  }
  output_name_ = name;
  return Frame::kRender;
}

void RenderSession::closeOutput() {
  if (output_ == stdout) return;
  const bool failed = std::fclose(output_) != 0;
  output_ = stdout;
  const std::string name = output_name_;
  output_name_ = "<stdout>";
  if (failed) throw rad::IoError(rad::FileLoc{name}, std::string("write error: ") + std::strerror(errno));
}

RenderSession::~RenderSession() {
  if (output_ != stdout) std::fclose(output_);
}

rad::Header RenderSession::outputHeader() const {
  rad::Header h = rendererHeader(cmd_.header_words, view_, pixel_aspect_, cmd_.picture.output_xyz);
  if (cmd_.picture.sequence_start > 0) {
    // rpict's FRAME= line, just before the view.
    auto at = h.lines.begin();
    while (at != h.lines.end() && !at->starts_with("VIEW=")) ++at;
    h.lines.insert(at, "FRAME=" + std::to_string(frame_));
  }
  if (octree_header_.empty()) return h;
  // rpict copies the octree's header (its "#?RADIANCE" line first) before
  // its own lines.
  std::vector<std::string> lines = octree_header_;
  lines.insert(lines.end(), h.lines.begin() + 1, h.lines.end());
  h.lines = std::move(lines);
  return h;
}

namespace {

// -ro: the output goes to the recover file's own name. The old file is
// renamed aside first (rpict's RFTEMPLATE in the same directory), the new
// one created exclusively there and made standard output; returns the
// name the old file now has, to remove once its rows are copied ("" when
// there was no old file: a new output, as rpict's "ghost file").
std::string openRecoverOutput(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  std::string aside = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + "rfXXXXXX";
  const int tmp = ::mkstemp(aside.data());
  if (tmp < 0) throw rad::IoError(rad::FileLoc{path}, std::string("cannot make a temporary file: ") + std::strerror(errno));
  ::close(tmp);
  if (std::rename(path.c_str(), aside.c_str()) != 0) {
    const int e = errno;
    std::remove(aside.c_str());
    if (e != ENOENT) throw rad::IoError(rad::FileLoc{path}, "cannot rename to \"" + aside + "\": " + std::strerror(e));
    aside.clear();
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
  if (fd < 0) {
    const int e = errno;
    if (!aside.empty()) std::rename(aside.c_str(), path.c_str());
    throw rad::IoError(rad::FileLoc{path}, std::string("cannot open output file: ") + std::strerror(e));
  }
  std::fflush(stdout);
  if (::dup2(fd, STDOUT_FILENO) < 0) {
    const int e = errno;
    ::close(fd);
    throw rad::IoError(rad::FileLoc{path}, std::string("cannot make the output standard output: ") + std::strerror(e));
  }
  ::close(fd);
  return aside;
}

}  // namespace

void RenderSession::writePicture(const RowProducer& produce, int band_rows) {
  const int start = salvaged_ ? salvaged_->rows : 0;
  // The z file first: one too short to go on from is refused before the
  // old picture is touched.
  std::optional<DepthWriter> depth_out;
  if (wantsDepth()) depth_out.emplace(cmd_.files.depth_file, setup_.xres, start);
  std::string old_file;
  if (cmd_.files.recover_in_place) {
    old_file = openRecoverOutput(cmd_.files.recover_file);
    struct stat st {};
    if (!salvaged_ && !old_file.empty() && ::stat(old_file.c_str(), &st) == 0 && st.st_size > 0) {
      // Not a picture to go on from: kept, as rpict keeps it, under its new name.
      if (cmd_.picture.warnings)
        std::fprintf(stderr, "%s: warning - old \"%s\" kept as \"%s\"\n", program_.c_str(),
                     cmd_.files.recover_file.c_str(), old_file.c_str());
      old_file.clear();
    }
  } else if (salvaged_) {
    old_file = cmd_.files.recover_file;
  }
  rad::ByteOutput out(output_, output_name_);  // stdout unless -o
  ScanlineWriter writer(out, outputHeader(), setup_.xres, setup_.yres, cmd_.picture.output_xyz);
  if (salvaged_) writer.writeRgbeRows(salvaged_->pixels.data(), start);
  // The rows are safe in the new output: the old picture can go (rpict
  // removes it, for -r too).
  if (!old_file.empty()) std::remove(old_file.c_str());
  salvaged_.reset();
  ProgressReporter progress(program_, cmd_.picture.report_interval_s, isatty(STDERR_FILENO) != 0);
  progress.start(tracer_->rayCount());
  // Bands of rows: enough work per band for every thread, small enough that
  // scanlines stream out steadily.
  const int band = std::max(1, std::min(setup_.yres, band_rows > 0 ? band_rows : 8 * threads_));
  std::vector<rad::Color> rows(static_cast<size_t>(band) * setup_.xres);
  std::vector<float> depth(depth_out ? rows.size() : 0);
  for (int row = start >= setup_.yres ? start : start / band * band; row < setup_.yres; row += band) {
    throwIfCancelled(cancel_);
    const int end = std::min(setup_.yres, row + band);
    produce(row, end, rows.data(), depth_out ? depth.data() : nullptr);
    // Only the rows not recovered; the z file's first, so that it never
    // holds fewer rows than the picture.
    const int first = std::max(row, start);
    const std::size_t skip = static_cast<std::size_t>(first - row) * setup_.xres;
    if (depth_out) depth_out->writeRows(depth.data() + skip, end - first);
    writer.writeRows(rows.data() + skip, end - first);
    progress.update(end, setup_.yres, tracer_->rayCount());
  }
  if (depth_out) depth_out->close();
  progress.finish(tracer_->rayCount());
  out.flush();
  ++pictures_;
  // With -t, what the irradiance cache holds at the end (rpict says nothing
  // of it; bench/ambient_bench.sh reads this line).
  if (const Tracer::AmbientStats cache = tracer_->ambientStats(); cmd_.picture.report_interval_s > 0 && cache.records)
    std::fprintf(stderr, "%s: ambient cache %zu records, %zu bytes\n", program_.c_str(), cache.records, cache.bytes);
}

int runRenderer(int argc, char** argv, const rad::EnvironmentLookup& environment, const RendererProgram& program,
                const CancelFlag* cancel) {
  const std::vector<std::string> args(argv, argv + argc);
  const std::string name = programName(args);
  if (args.size() == 2 && args[1] == "--help") {
    std::fputs(program.usage.c_str(), stdout);
    return 0;
  }
  return rad::runProgram(name, [&] {
    int cancelled = 0;
    {
      // The installed program's library is beside its bin/ (rad/raypath.h).
      RenderSession session(args, program.options, environment, cancel,
                            rad::toolchainLibrary(rad::executablePath()));
      if (session.answerInfoRequest()) return 0;
      if (const std::string& errors = session.command().files.error_file; !errors.empty()) {
        // rpict's -e: messages from here on are appended to the file, after
        // a line naming the process and its command.
        if (std::freopen(errors.c_str(), "a", stderr) == nullptr) return rad::kExitSystemError;
        std::fprintf(stderr, "**************\n*** PID %5d: %s\n", static_cast<int>(::getpid()),
                     rad::formatCommandLine(args).c_str());
        std::fflush(stderr);
      }
      if (program.validate) program.validate(session.command());
      try {
        session.prepare();
        for (RenderSession::Frame f; (f = session.nextFrame()) != RenderSession::Frame::kEnd;) {
          if (f == RenderSession::Frame::kSkip) continue;
          if (session.image().xres == 0)
            session.writePicture([](int, int, rad::Color*, float*) {});  // the header and a 0 x 0 picture
          else
            program.render(session);
        }
        if (session.picturesWritten() == 0 && session.command().picture.warnings)
          std::fprintf(stderr, "%s: warning - no output produced\n", name.c_str());
      } catch (const RenderCancelled& c) {
        cancelled = c.reason();
      }
    }  // the tracer is gone: its ambient file is synced, whole records
    if (cancelled != 0) {
      std::fprintf(stderr, "%s: signal - %s\n", name.c_str(), interruptName(cancelled).c_str());
      return kExitSignal;
    }
    return 0;
  });
}

}  // namespace engine
