#include "pcomb/pcomb.h"

#include <algorithm>
#include <barrier>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

#include "cal/builder.h"
#include "cal/error.h"
#include "cal/program.h"
#include "cal/syntax.h"
#include "pcomb/input.h"
#include "rad/error.h"
#include "rad/header.h"
#include "rad/raypath.h"
#include "rad/scanline.h"
#include "rad/view.h"

namespace pcomb {

namespace {

const char* const kUsage =
    "Usage: pcomb [-w][-h][-ff][-x xr][-y yr][-e expr][-f file] [ [-o][-s f][-c r g b] hdr ..]";

[[noreturn]] void usage() { throw rad::FormatError(kUsage); }

}  // namespace

Options parseOptions(const std::vector<std::string>& argv) {
  Options o;
  o.argv = argv;
  size_t a = 1;
  // The global options, up to the first input (pcomb's first pass).
  for (; a < argv.size(); ++a) {
    const std::string& w = argv[a];
    if (w.size() < 2 || w[0] != '-') break;
    const char c = w[1];
    if (c == 'x' || c == 'y' || c == 'e' || (c == 'f' && w.size() == 2)) {
      if (a + 1 >= argv.size()) usage();
      o.globals.push_back({c, argv[++a]});
    } else if (c == 'f') {
      o.float_out = w[2] == 'f';
    } else if (c == 'w') {
      o.no_warnings = !o.no_warnings;
    } else if (c == 'h') {
      o.echo_header = !o.echo_header;
    } else {
      break;
    }
  }
  // The inputs, each after its own -o, -s and -c.
  Options::Input next;
  for (; a < argv.size(); ++a) {
    const std::string& w = argv[a];
    if (!w.empty() && w[0] == '-' && w.size() > 1) {
      switch (w[1]) {
        case 'o': next.original = true; continue;
        case 's': {
          if (a + 1 >= argv.size()) usage();
          const double f = std::atof(argv[++a].c_str());
          for (float& c : next.coef) c = static_cast<float>(c * f);
          continue;
        }
        case 'c':
          if (a + 3 >= argv.size()) usage();
          for (float& c : next.coef) c = static_cast<float>(c * std::atof(argv[++a].c_str()));
          continue;
        default: usage();
      }
    }
    next.name = w;
    o.inputs.push_back(next);
    next = Options::Input{};
  }
  if (o.inputs.size() > 1024) throw rad::FormatError("too many picture files");
  return o;
}

namespace {

// Radiance's brightness of an RGB colour (bright(): its default primaries'
// luminance weights, computed as color.h defines them); Radiance's Linux
// build fuses its multiply-adds, as here.
constexpr double kXr = 0.640, kYr = 0.330, kXg = 0.290, kYg = 0.600, kXb = 0.150, kYb = 0.060;
constexpr double kXw = 1. / 3., kYw = 1. / 3.;
constexpr double kD = kXr * (kYg - kYb) + kXg * (kYb - kYr) + kXb * (kYr - kYg);
constexpr double kCrD = (1. / kYw) * (kXw * (kYg - kYb) - kYw * (kXg - kXb) + kXg * kYb - kXb * kYg);
constexpr double kCgD = (1. / kYw) * (kXw * (kYb - kYr) - kYw * (kXb - kXr) - kXr * kYb + kXb * kYr);
constexpr double kCbD = (1. / kYw) * (kXw * (kYr - kYg) - kYw * (kXr - kXg) + kXr * kYg - kXg * kYr);
constexpr double kRf = kYr * kCrD / kD;
constexpr double kGf = kYg * kCgD / kD;
constexpr double kBf = kYb * kCbD / kD;

double rgbBrightness(const rad::Color& c) { return std::fma(kBf, c[2], std::fma(kRf, c[0], kGf * c[1])); }

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw rad::IoError(rad::FileLoc{path}, "cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The global names a source defines (to leave x and y to it).
void collectDefinitions(const cal::Source& source, std::vector<std::string>& names) {
  for (const cal::Definition& d : cal::parseDefinitions(source.text, source.name)) {
    std::string n = d.name;
    if (!n.empty() && n.front() == '`') n.erase(0, 1);
    if (!n.empty() && n.back() == '`') n.pop_back();
    names.push_back(n);
  }
}

rad::FormatError toFormatError(const cal::CalError& e) { return rad::FormatError(e.what()); }

class Combiner;

// What a host function needs for the pixel being evaluated in one thread.
struct PixelState {
  const Combiner* combiner = nullptr;
  int xscan = 0;
  long pixel = 0;  // counts pixels, for the per-pixel ray cache
  struct Ray {
    long pixel = -1;
    double origin[3] = {0, 0, 0};
    double direction[3] = {0, 0, 0};
    double distance = -1;
    bool valid = false;
    long size_pixel = -1;
    double size = 0;
  };
  std::vector<Ray> rays;
  std::vector<std::pair<int, std::string>> warnings;  // (x, message) of this row
  int x = 0;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The PixelState a host function's data points to.
PixelState& stateOf(const void* data) { return *static_cast<PixelState*>(const_cast<void*>(data)); }

class Combiner {
 public:
  Combiner(const Options& options, const Environment& environment, std::FILE* in, std::FILE* out)
      : o_(options), env_(environment), in_(in), out_(out) {}

  void run() {
    std::string echo;
    FormatState format;
    const std::function<void(std::string_view)> warn = o_.no_warnings ? nullptr : env_.warn;
    for (const Options::Input& spec : o_.inputs) {
      inputs_.push_back(std::make_unique<InputPicture>(spec.name, spec.original, spec.coef, in_, format,
                                                       o_.echo_header, echo, warn));
      const InputPicture& p = *inputs_.back();
      if (inputs_.size() == 1) {
        xmax_ = p.scanLength();
        ymax_ = p.numScans();
      } else if (p.scanLength() != xmax_ || p.numScans() != ymax_) {
        throw rad::FormatError(rad::FileLoc{p.name()}, "resolution mismatch");
      }
      if (!common_view_ && p.viewOptions()) common_view_ = *p.viewOptions();
    }
    xyz_ = format.format == "32-bit_rle_xyze";
    for (auto& in : inputs_) in->allocateWindow(std::max(xmax_, 1));
    updateLines();
    build();
    writeHeader(echo);
    combine();
  }

  // The host functions' values (NaN: Radiance's domain error).
  double colour(const PixelState& s, std::span<const double> a, int channel) const;
  double exposure(std::span<const double> a, int channel) const;
  double aspect(std::span<const double> a) const;
  double ray(PixelState& s, std::span<const double> a, int which) const;
  double pixelSize(PixelState& s, std::span<const double> a) const;

 private:
  // The input number of a function's first argument: -1 out of range
  // (domain error), -2 for 0 (the number of inputs).
  int inputOf(double d) const {
    const auto n = static_cast<double>(inputs_.size());
    if (d <= -0.5 || d >= n + 0.5) return -1;
    if (d < 0.5) return -2;
    return static_cast<int>(d - 0.5);
  }

  void build() {
    // pcomb's predefined names, then -x, -y, -e and -f in order (each -x
    // and -y evaluated where it stands, with what is defined before it).
    std::vector<cal::Source> sources;
    char prelude[256];
    std::snprintf(prelude, sizeof prelude,
                  "PI : %.17g; nfiles : %zu; xmax : %d; ymax : %d; WE : %d; xres = xmax; yres = ymax;",
                  3.14159265358979323846, inputs_.size(), xmax_, ymax_, xyz_ ? 1 : 179);
    sources.push_back({"pcomb", prelude, ""});
    const std::string search_path = rad::withToolchainLibrary(env_.raypath, env_.library);
    for (const Options::Global& g : o_.globals) {
      if (g.kind == 'x' || g.kind == 'y') {
        const double v = evaluateNow(sources, g.text);
        char size[64];
        std::snprintf(size, sizeof size, "%cres : %.17g;", g.kind, v);
        sources.push_back({g.kind == 'x' ? "-x" : "-y", size, ""});
      } else if (g.kind == 'e') {
        sources.push_back({"-e", g.text, ""});
      } else {
        const std::optional<std::string> path = rad::findOnRaypath(g.text, search_path);
        if (!path) throw rad::FormatError("cannot find file '" + g.text + "'");
        sources.push_back({*path, readWholeFile(*path), ""});
      }
    }
    std::vector<std::string> defined;
    try {
      for (const cal::Source& s : sources) collectDefinitions(s, defined);
    } catch (const cal::CalError& e) {
      throw toFormatError(e);
    }
    cal::ProgramBuilder b;
    addHosts(b, defined);
    for (cal::Source& s : sources) b.addSource(std::move(s), false);
    for (int j = 0; j < 3; ++j) out_colour_[j] = b.addVariableIfDefined(std::string(1, "rgb"[j]) + "o", "");
    out_grey_ = b.addVariableIfDefined("lo", "");
    const cal::ExpressionId xres = b.addVariableIfDefined("xres", "");
    const cal::ExpressionId yres = b.addVariableIfDefined("yres", "");
    try {
      program_ = std::make_unique<cal::Program>(std::move(b).build());
    } catch (const cal::CalError& e) {
      throw toFormatError(e);
    }
    PixelState state;
    state.combiner = this;
    cal::Context context(*program_);
    supply(context, state);
    xres_ = static_cast<int>(value(context, xres) + .5);  // always defined (the prelude)
    yres_ = static_cast<int>(value(context, yres) + .5);
    if (xres_ <= 0 || yres_ <= 0) throw rad::FormatError("illegal output resolution");
    grey_ = program_->present(out_grey_);
    for (int j = 0; j < 3; ++j) has_colour_[j] = program_->present(out_colour_[j]);
    float_components_ = o_.float_out ? (grey_ ? 1 : 3) : 0;
  }

  double value(cal::Context& context, cal::ExpressionId e) const {
    try {
      return cal::evaluate(*program_, context, e);
    } catch (const cal::CalError& error) {
      throw toFormatError(error);
    }
  }

  // The value of -x's or -y's expression with the definitions before it.
  double evaluateNow(const std::vector<cal::Source>& sources, const std::string& text) const {
    std::vector<std::string> defined;
    cal::ProgramBuilder b;
    try {
      for (const cal::Source& s : sources) collectDefinitions(s, defined);
      addHosts(b, defined);
      for (const cal::Source& s : sources) b.addSource(s, false);
      const cal::ExpressionId e = b.addExpression(text, "", "-x/-y");
      const cal::Program p = std::move(b).build();
      cal::Context context(p);
      PixelState state;
      state.combiner = this;
      supplyTo(p, context, state);
      return cal::evaluate(p, context, e);
    } catch (const cal::CalError& e) {
      throw toFormatError(e);
    }
  }

  void addHosts(cal::ProgramBuilder& b, const std::vector<std::string>& defined) const {
    const auto is_defined = [&](const char* n) { return std::find(defined.begin(), defined.end(), n) != defined.end(); };
    if (!is_defined("x")) b.addHostVariable("x");
    if (!is_defined("y")) b.addHostVariable("y");
    for (const char* f : {"ri", "gi", "bi", "li"}) b.addHostFunction(f, -1);
    for (const char* f : {"re", "ge", "be", "le", "pa", "Ox", "Oy", "Oz", "Dx", "Dy", "Dz", "T", "S"}) {
      b.addHostFunction(f, 1);
    }
  }

  void supply(cal::Context& context, PixelState& state) const { supplyTo(*program_, context, state); }

  // The host functions of a program, for one thread's pixels.
  void supplyTo(const cal::Program& p, cal::Context& context, PixelState& state) const {
    state.rays.assign(inputs_.size(), PixelState::Ray{});
    using Fn = double (*)(const void*, std::span<const double>);
    const auto set = [&](const char* name, Fn f) {
      context.setHostFunction(p.hostFunction(name), {&state, f});
    };
    set("ri", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->colour(stateOf(d), a, 0); });
    set("gi", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->colour(stateOf(d), a, 1); });
    set("bi", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->colour(stateOf(d), a, 2); });
    set("li", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->colour(stateOf(d), a, 3); });
    set("re", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->exposure(a, 0); });
    set("ge", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->exposure(a, 1); });
    set("be", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->exposure(a, 2); });
    set("le", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->exposure(a, 3); });
    set("pa", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->aspect(a); });
    set("Ox", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->ray(stateOf(d), a, 0); });
    set("Oy", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->ray(stateOf(d), a, 1); });
    set("Oz", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->ray(stateOf(d), a, 2); });
    set("Dx", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->ray(stateOf(d), a, 3); });
    set("Dy", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->ray(stateOf(d), a, 4); });
    set("Dz", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->ray(stateOf(d), a, 5); });
    set("T", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->ray(stateOf(d), a, 6); });
    set("S", [](const void* d, std::span<const double> a) { return stateOf(d).combiner->pixelSize(stateOf(d), a); });
    context.setWarnings({&state, [](const void* d, std::string_view m) {
                           PixelState& s = stateOf(d);
                           s.warnings.emplace_back(s.x, std::string(m));
                         }});
  }

  void writeHeader(const std::string& echo) {
    std::string h = "#?RADIANCE\n";
    h += rad::dateLine("CAPDATE=", env_.local_time) + "\n";
    h += rad::dateLine("GMT=", env_.gmt) + "\n";
    h += echo;
    h += rad::formatCommandLine(o_.argv) + "\n";
    if (common_view_) h += rad::formatViewLine(*common_view_) + "\n";
    if (float_components_ != 0) {
      h += "NROWS=" + std::to_string(yres_) + "\nNCOLS=" + std::to_string(xres_) + "\n";
      h += "NCOMP=" + std::to_string(float_components_) + "\n";
      h += "BigEndian=0\n";
      h += rad::formatLine("float");
      // Radiance pads the line so that the data starts on a float boundary
      // of the file (for mmap), when the output is a file.
      const long at = std::ftell(out_);
      if (at >= 0) {
        const long rest = (at + static_cast<long>(h.size()) + 2) % static_cast<long>(sizeof(float));
        if (rest != 0) h.append(sizeof(float) - static_cast<size_t>(rest), ' ');
      }
      h += "\n";
    } else {
      h += rad::formatLine(xyz_ ? rad::kFormatXyze : rad::kFormatRgbe) + "\n";
    }
    h += "\n";
    if (float_components_ == 0) {
      rad::Resolution r;
      r.xres = xres_;
      r.yres = yres_;
      h += rad::formatResolution(r);
    }
    std::fwrite(h.data(), 1, h.size(), out_);
  }

  // One worker's slice of a row: pixels first..last-1.
  struct Worker {
    std::unique_ptr<cal::Context> context;
    PixelState state;
    std::vector<const rad::Color*> middle;
    std::exception_ptr error;
  };

  void evaluateSlice(Worker& w, int first, int last, int ypos) {
    try {
      // The current line of each input, for the channels without an
      // expression (their sum).
      std::vector<const rad::Color*>& middle = w.middle;
      middle.clear();
      for (const auto& in : inputs_) middle.push_back(in->line(kMiddle));
      const cal::HostId x_host{x_host_};
      const cal::HostId y_host{y_host_};
      if (has_y_) w.context->set(y_host, ypos);
      for (int xpos = first; xpos < last; ++xpos) {
        const int xscan = static_cast<int>((xpos + .5) * xmax_ / xres_);
        w.state.xscan = xscan;
        w.state.x = xpos;
        ++w.state.pixel;
        if (has_x_) {
          w.context->set(x_host, xpos);
        } else {
          w.context->newEpoch();
        }
        rad::Color& out = row_[static_cast<size_t>(xpos)];
        if (grey_) {
          double d = value(*w.context, out_grey_);
          d *= static_cast<double>((float_components_ > 0) | (d >= 0));
          out = rad::Color(static_cast<float>(d), static_cast<float>(d), static_cast<float>(d));
          continue;
        }
        for (int j = 0; j < 3; ++j) {
          double d = 0.0;
          if (has_colour_[j]) {
            d = value(*w.context, out_colour_[j]);
          } else {
            for (const rad::Color* line : middle) d += line[xscan][j];
          }
          d *= static_cast<double>((float_components_ > 0) | (d >= 0));
          out[j] = static_cast<float>(d);
        }
      }
    } catch (...) {
      w.error = std::current_exception();
    }
  }

  bool hasHost(const char* name) const {
    try {
      (void)program_->host(name);
      return true;
    } catch (const std::out_of_range&) {
      return false;
    }
  }

  void combine() {
    has_x_ = hasHost("x");
    has_y_ = hasHost("y");
    if (has_x_) x_host_ = program_->host("x").index;
    if (has_y_) y_host_ = program_->host("y").index;
    const int threads = std::max(1, std::min(env_.threads, xres_));
    std::vector<Worker> workers(static_cast<size_t>(threads));
    for (Worker& w : workers) {
      w.context = std::make_unique<cal::Context>(*program_);
      w.state.combiner = this;
      supply(*w.context, w.state);
    }
    row_.assign(static_cast<size_t>(xres_), rad::Color{});
    std::vector<uint8_t> encoded;
    std::vector<rad::Rgbe> rgbe(static_cast<size_t>(xres_));
    std::vector<float> floats;
    // Workers 1.. run in threads, each row between two barriers.
    int current_row = 0;
    bool done = false;
    std::barrier sync(threads);
    const auto slice = [&](int i) {
      const int first = static_cast<int>(static_cast<long>(xres_) * i / threads);
      const int last = static_cast<int>(static_cast<long>(xres_) * (i + 1) / threads);
      evaluateSlice(workers[static_cast<size_t>(i)], first, last, current_row);
    };
    std::vector<std::jthread> pool;
    for (int i = 1; i < threads; ++i) {
      pool.emplace_back([&, i] {
        while (true) {
          sync.arrive_and_wait();
          if (done) return;
          slice(i);
          sync.arrive_and_wait();
        }
      });
    }
    int yscan = ymax_ + kMiddle;
    try {
      for (int ypos = yres_ - 1; ypos >= 0; --ypos) {
        const int target = static_cast<int>((ypos + .5) * ymax_ / yres_);
        for (; yscan > target; --yscan) {
          for (auto& in : inputs_) in->advance(yscan > kMiddle);
        }
        yscan_ = yscan;
        current_row = ypos;
        updateLines();
        if (threads > 1) sync.arrive_and_wait();
        slice(0);
        if (threads > 1) sync.arrive_and_wait();
        // Warnings in pixel order, whatever the threads.
        std::vector<std::pair<int, std::string>> warnings;
        for (Worker& w : workers) {
          if (w.error) std::rethrow_exception(w.error);
          warnings.insert(warnings.end(), w.state.warnings.begin(), w.state.warnings.end());
          w.state.warnings.clear();
        }
        if (env_.warn && !o_.no_warnings) {
          std::stable_sort(warnings.begin(), warnings.end(),
                           [](const auto& a, const auto& b) { return a.first < b.first; });
          for (const auto& [x, m] : warnings) env_.warn(m);
        }
        writeRow(encoded, rgbe, floats);
      }
    } catch (...) {
      finishPool(sync, done, threads);
      throw;
    }
    finishPool(sync, done, threads);
  }

  // The window's lines of every input in order, for the host functions.
  void updateLines() {
    lines_.resize(inputs_.size() * kWindow);
    for (size_t i = 0; i < inputs_.size(); ++i) {
      for (int j = 0; j < kWindow; ++j) lines_[i * kWindow + j] = inputs_[i]->line(j);
    }
  }

  static void finishPool(std::barrier<>& sync, bool& done, int threads) {
    if (threads <= 1 || done) return;
    done = true;
    sync.arrive_and_wait();
  }

  void writeRow(std::vector<uint8_t>& encoded, std::vector<rad::Rgbe>& rgbe, std::vector<float>& floats) {
    size_t written = 0;
    size_t wanted = 0;
    if (float_components_ == 3) {
      wanted = static_cast<size_t>(xres_) * 3;
      floats.resize(wanted);
      for (int x = 0; x < xres_; ++x) {
        for (int c = 0; c < 3; ++c) floats[3 * static_cast<size_t>(x) + c] = row_[static_cast<size_t>(x)][c];
      }
      written = std::fwrite(floats.data(), sizeof(float), wanted, out_);
    } else if (float_components_ == 1) {
      wanted = static_cast<size_t>(xres_);
      floats.resize(wanted);
      for (int x = 0; x < xres_; ++x) floats[static_cast<size_t>(x)] = row_[static_cast<size_t>(x)][1];
      written = std::fwrite(floats.data(), sizeof(float), wanted, out_);
    } else {
      for (int x = 0; x < xres_; ++x) rgbe[static_cast<size_t>(x)] = rad::encodeRgbe(row_[static_cast<size_t>(x)]);
      encoded.clear();
      rad::encodeScanline(rgbe.data(), xres_, encoded);
      wanted = encoded.size();
      written = std::fwrite(encoded.data(), 1, wanted, out_);
    }
    if (written != wanted) throw rad::IoError(rad::FileLoc{"<stdout>"}, "write error");
  }

  const Options& o_;
  const Environment& env_;
  std::FILE* in_;
  std::FILE* out_;
  std::vector<std::unique_ptr<InputPicture>> inputs_;
  int xmax_ = 0;
  int ymax_ = 0;
  int xres_ = 0;
  int yres_ = 0;
  int yscan_ = 0;
  bool xyz_ = false;
  bool grey_ = false;
  bool has_colour_[3] = {false, false, false};
  int float_components_ = 0;
  std::optional<rad::View> common_view_;
  std::unique_ptr<cal::Program> program_;
  cal::ExpressionId out_colour_[3];
  cal::ExpressionId out_grey_;
  bool has_x_ = false;
  bool has_y_ = false;
  int32_t x_host_ = 0;
  int32_t y_host_ = 0;
  std::vector<rad::Color> row_;
  std::vector<const rad::Color*> lines_;  // input i's window line j at i * kWindow + j

 public:
  int yscan() const { return yscan_; }
  int xmax() const { return xmax_; }
  int ymax() const { return ymax_; }
  const InputPicture& input(int i) const { return *inputs_[static_cast<size_t>(i)]; }
  int inputOfArgument(double d) const { return inputOf(d); }
  bool xyz() const { return xyz_; }
};

double Combiner::colour(const PixelState& s, std::span<const double> a, int channel) const {
  if (a.empty()) throw rad::FormatError("ri(): too few arguments");
  const int fn = inputOf(a[0]);
  if (fn == -1) return kNaN;
  if (fn == -2) return static_cast<double>(inputs_.size());
  int xoff = 0;
  int yoff = 0;
  const int xscan = s.xscan;
  if (a.size() == 1) {
    const rad::Color& c = lines_[static_cast<size_t>(fn) * kWindow + kMiddle][xscan];
    if (channel == 3) return xyz_ ? c[1] : rgbBrightness(c);
    return c[channel];
  }
  if (a.size() >= 2) {
    const double d = a[1];
    if (d < 0.0) {
      xoff = static_cast<int>(d - .5);
      if (xscan + xoff < 0) xoff = -xscan;
    } else {
      xoff = static_cast<int>(d + .5);
      if (xscan + xoff >= xmax_) xoff = xmax_ - 1 - xscan;
    }
  }
  if (a.size() >= 3) {
    const double d = a[2];
    if (d < 0.0) {
      yoff = static_cast<int>(d - .5);
      if (yoff + kMiddle < 0) yoff = -kMiddle;
      if (yscan_ + yoff < 0) yoff = -yscan_;
    } else {
      yoff = static_cast<int>(d + .5);
      if (yoff + kMiddle >= kWindow) yoff = kWindow - 1 - kMiddle;
      if (yscan_ + yoff >= ymax_) yoff = ymax_ - 1 - yscan_;
    }
  }
  const rad::Color& c = lines_[static_cast<size_t>(fn) * kWindow + kMiddle + yoff][xscan + xoff];
  if (channel == 3) return xyz_ ? c[1] : rgbBrightness(c);
  return c[channel];
}

double Combiner::exposure(std::span<const double> a, int channel) const {
  const int fn = inputOf(a[0]);
  if (fn == -1) return kNaN;
  if (fn == -2) return static_cast<double>(inputs_.size());
  const rad::Color& e = inputs_[static_cast<size_t>(fn)]->exposure();
  if (channel == 3) return xyz_ ? e[1] : rgbBrightness(e);
  return e[channel];
}

double Combiner::aspect(std::span<const double> a) const {
  const int fn = inputOf(a[0]);
  if (fn == -1) return kNaN;
  if (fn == -2) return static_cast<double>(inputs_.size());
  return inputs_[static_cast<size_t>(fn)]->pixelAspect();
}

namespace {

// Radiance's pix2loc: the image position (0..1 from the left and bottom) of
// the centre of pixel px of scanline py (counted in file order from the
// bottom of the window's numbering).
void pixelLocation(const rad::Resolution& r, int px, int py, double& lx, double& ly) {
  int x = r.yMajor() ? px : py;
  int y = r.yMajor() ? py : px;
  if ((r.orientation & rad::kXDecr) != 0) x = r.xres - 1 - x;
  if ((r.orientation & rad::kYDecr) != 0) y = r.yres - 1 - y;
  lx = (x + .5) / r.xres;
  ly = (y + .5) / r.yres;
}

}  // namespace

double Combiner::ray(PixelState& s, std::span<const double> a, int which) const {
  const int fn = inputOf(a[0]);
  if (fn == -1) return kNaN;
  if (fn == -2) return static_cast<double>(inputs_.size());
  PixelState::Ray& r = s.rays[static_cast<size_t>(fn)];
  bool domain = false;
  if (r.pixel != s.pixel) {
    // Computed once per pixel; only that first call reports a domain error,
    // as pcomb's l_ray() does.
    r.pixel = s.pixel;
    const InputPicture& in = *inputs_[static_cast<size_t>(fn)];
    r.valid = false;
    std::fill(std::begin(r.origin), std::end(r.origin), 0.0);
    std::fill(std::begin(r.direction), std::end(r.direction), 0.0);
    r.distance = -1;
    if (!in.view()) {
      domain = true;
    } else {
      double lx = 0;
      double ly = 0;
      pixelLocation(in.resolution(), s.xscan, ymax_ - 1 - yscan_, lx, ly);
      if (const std::optional<rad::ViewRay> v = rad::viewRay(*in.view(), lx, ly)) {
        for (int i = 0; i < 3; ++i) {
          r.origin[i] = v->origin_world[i];
          r.direction[i] = v->direction_unit[i];
        }
        r.distance = v->max_distance_world;
        r.valid = true;
      } else {
        domain = true;
      }
    }
  }
  const double v = which == 6 ? r.distance : which < 3 ? r.origin[which] : r.direction[which - 3];
  return domain ? kNaN : v;
}

double Combiner::pixelSize(PixelState& s, std::span<const double> a) const {
  const int fn = inputOf(a[0]);
  if (fn == -1) return kNaN;
  if (fn == -2) return static_cast<double>(inputs_.size());
  PixelState::Ray& r = s.rays[static_cast<size_t>(fn)];
  if (r.size_pixel == s.pixel) return r.size;
  r.size_pixel = s.pixel;
  r.size = 0.0;
  const InputPicture& in = *inputs_[static_cast<size_t>(fn)];
  if (!in.view()) return kNaN;
  if (in.viewOptions()->type == rad::kViewParallel) return 0.0;
  (void)ray(s, a, 6);
  if (!r.valid) return kNaN;
  double dir0[3];
  for (int i = 0; i < 3; ++i) dir0[i] = r.direction[i];
  double lx = 0;
  double ly = 0;
  double mx = 0;
  double my = 0;
  pixelLocation(in.resolution(), s.xscan + 1, ymax_ - 1 - yscan_, lx, ly);
  pixelLocation(in.resolution(), s.xscan, ymax_ - yscan_, mx, my);
  const std::optional<rad::ViewRay> dx = rad::viewRay(*in.view(), lx, ly);
  const std::optional<rad::ViewRay> dy = rad::viewRay(*in.view(), mx, my);
  if (!dx || !dy) return 0.0;
  double u[3];
  double v[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = dx->direction_unit[i] - dir0[i];
    v[i] = dy->direction_unit[i] - dir0[i];
  }
  const double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  r.size = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  return r.size;
}

}  // namespace

void run(const Options& options, const Environment& environment, std::FILE* in, std::FILE* out) {
  Combiner combiner(options, environment, in, out);
  combiner.run();
}

}  // namespace pcomb
