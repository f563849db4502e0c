#include "pfilt/pfilt.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "pfilt/filter.h"
#include "pfilt/lamps.h"
#include "pfilt/stars.h"
#include "rad/error.h"
#include "rad/picture.h"
#include "rad/scanline.h"

namespace pfilt {
namespace {

constexpr double kTargetBrightness = 0.5;  // mean brightness after auto exposure

double rgbBrightness(const rad::Color& c) { return rad::brightness(c); }
double xyzBrightness(const rad::Color& c) { return c[1]; }

// rad::decodeRgbe's arithmetic, inlined for the per-pixel loops (the exponent
// scales are exact powers of two, so the results are identical).
class FastDecoder {
 public:
  FastDecoder() {
    for (int e = 1; e < 256; ++e) scale_[e] = std::ldexp(1.0f, e - 136);
  }
  rad::Color operator()(const rad::Rgbe& p) const {
    const float x = scale_[p.m[3]];
    return rad::Color((p.m[0] + 0.5f) * x, (p.m[1] + 0.5f) * x, (p.m[2] + 0.5f) * x);
  }

 private:
  std::array<float, 256> scale_{};  // 0 for e == 0: black
};

// Pass 1, one scanline at a time: the brightness sum of the pixels counted in
// the average, and the hot pixels for stars (with their random slopes drawn
// in file order, as real pfilt draws them).
struct Survey {
  double sum = 0.0;
  long count = 0;
  std::vector<HotPixel> hot;

  // Templated on the brightness so that it inlines.
  template <typename Bright>
  void scan(const rad::Rgbe* pixels, int xres, int y, const Options& o, double hot_level,
            Bright bright) {
    for (int x = 0; x < xres; ++x) {
      if (pixels[x].m[3] == 0) continue;  // black
      const rad::Color p = decode_(pixels[x]);
      const double b = bright(p);
      if (b <= 0) continue;
      if (o.average_hot || b < hot_level) sum += b, ++count;
      if (o.star_lines > 0 && b >= hot_level) hot.push_back({p, x, y, starSlope(rng_, o.star_lines)});
    }
  }

 private:
  FastDecoder decode_;
  Lrand48 rng_;
};

bool nearlyEqual(double a, double b) { return a >= .98 * b && a <= 1.02 * b; }

struct Geometry {
  int xres = 0, yres = 0;  // input scanline length and count
  int ncols = 0, nrows = 0;
  double x_c = 1, y_r = 1;
};

Geometry outputGeometry(const Options& o, const rad::Header& header, const rad::Resolution& res) {
  Geometry g;
  g.xres = res.scanLength();
  g.yres = res.numScans();
  double in_aspect = header.pixelAspect();
  if (!res.yMajor()) in_aspect = 1.0 / in_aspect;
  g.ncols = o.x.count > 0 ? o.x.count : static_cast<int>(o.x.ratio * g.xres + .5);
  g.nrows = o.y.count > 0 ? o.y.count : static_cast<int>(o.y.ratio * g.yres + .5);
  if (o.output_aspect > .01) {
    const double d = in_aspect * g.yres / g.xres / o.output_aspect;
    if (d * g.ncols > g.nrows)
      g.ncols = static_cast<int>(g.nrows / d);
    else
      g.nrows = static_cast<int>(g.ncols * d);
  }
  if (g.ncols <= 0 || g.nrows <= 0 ||
      static_cast<long>(g.ncols) * g.nrows > rad::kMaxPicturePixels)
    throw rad::FormatError("bad output size " + std::to_string(g.ncols) + "x" +
                           std::to_string(g.nrows));
  g.x_c = static_cast<double>(g.ncols) / g.xres;
  g.y_r = static_cast<double>(g.nrows) / g.yres;
  return g;
}

std::array<float, 3> lampBalance(const Options& o, const Environment& env,
                                 std::array<float, 3> exposure) {
  if (!o.lamp_type) return exposure;
  const LampTable table = LampTable::load(o.lamp_table, env.raypath);
  const auto color = table.match(*o.lamp_type);
  if (!color) throw rad::FormatError(*o.lamp_type + ": unknown lamp type");
  for (int i = 0; i < 3; ++i)
    if ((*color)[i] > 1e-4) exposure[i] = static_cast<float>(exposure[i] / (*color)[i]);
  return exposure;
}

// Pass 2's input: scanlines decoded on demand into a ring of rows, with star
// lines added and the exposure applied, so that only the window the filter
// needs is ever held as floats. The raw rows come from memory (two passes) or
// straight from the input stream (one pass), as real pfilt reads them.
class ExposedScanlines : public ScanlineSource {
 public:
  ExposedScanlines(int width, int height, const std::array<float, 3>& exposure,
                   const std::vector<HotPixel>& hot, double spread_factor)
      : width_(width), height_(height), exposure_(exposure), hot_(hot),
        spread_factor_(spread_factor) {}

  void readFrom(const rad::LargeBuffer<rad::Rgbe>& raw) { raw_ = &raw; }
  void streamFrom(rad::ByteInput& in) {
    stream_ = &in;
    line_.resize(static_cast<size_t>(width_));
  }

  int width() const override { return width_; }
  int height() const override { return height_; }
  void reserveWindow(int rows) override {
    slots_ = std::max(rows, 1);
    ring_.assign(static_cast<size_t>(slots_) * width_, rad::Color{});
    held_.assign(static_cast<size_t>(slots_), -1);
  }
  const rad::Color* row(int y) override {
    if (stream_) {
      for (; next_ <= y; ++next_) {
        rad::readScanline(*stream_, line_.data(), width_, next_);
        load(next_, line_.data());
      }
    } else if (held_[y % slots_] != y) {
      load(y, raw_->data() + static_cast<size_t>(y) * width_);
    }
    if (held_[y % slots_] != y)
      throw std::logic_error("pfilt: scanline " + std::to_string(y) + " left the filter window");
    return slot(y);
  }

 private:
  rad::Color* slot(int y) { return ring_.data() + static_cast<size_t>(y % slots_) * width_; }

  void load(int y, const rad::Rgbe* in) {
    rad::Color* scan = slot(y);
    for (int x = 0; x < width_; ++x) scan[x] = decode_(in[x]);
    if (!hot_.empty()) addStars(scan, width_, y, hot_, spread_factor_);
    for (int x = 0; x < width_; ++x)
      for (int i = 0; i < 3; ++i) scan[x].c[i] *= exposure_[i];
    held_[y % slots_] = y;
  }

  FastDecoder decode_;
  int width_, height_;
  std::array<float, 3> exposure_;
  const std::vector<HotPixel>& hot_;
  double spread_factor_;
  const rad::LargeBuffer<rad::Rgbe>* raw_ = nullptr;
  rad::ByteInput* stream_ = nullptr;
  std::vector<rad::Rgbe> line_;
  int next_ = 0;  // next scanline of the stream
  int slots_ = 0;
  std::vector<rad::Color> ring_;
  std::vector<int> held_;  // which scanline each slot holds
};

// All scanlines in file order (rad grows the buffer with the data read).
rad::LargeBuffer<rad::Rgbe> readRaw(rad::ByteInput& in, const rad::Resolution& res) {
  return rad::readScanlines(in, res);
}

rad::Resolution outputResolution(const rad::Resolution& in, const Geometry& g) {
  rad::Resolution r = in;
  r.xres = in.yMajor() ? g.ncols : g.nrows;
  r.yres = in.yMajor() ? g.nrows : g.ncols;
  return r;
}

}  // namespace

bool isFullCylinder(const rad::Header& header) {
  char type = 'v';
  double horiz = 45;
  bool any = false;
  for (const std::string& view : header.viewStrings()) {
    std::istringstream words(view);
    std::string w;
    while (words >> w) {
      if (w.size() == 4 && w.compare(0, 3, "-vt") == 0) {
        type = w[3];
        any = true;
      } else if (w == "-vh") {
        std::string v;
        if (!(words >> v)) break;
        char* end = nullptr;
        const double d = std::strtod(v.c_str(), &end);
        if (end != v.c_str()) horiz = d, any = true;
      }
    }
  }
  return any && type == 'c' && horiz >= 360. - 1e-6;
}

std::vector<uint8_t> runPfilt(const Options& o, rad::ByteInput& in, const Environment& env,
                              const Reopen& reopen) {
  std::array<float, 3> exposure = lampBalance(o, env, o.exposure);

  const rad::PictureStart start = rad::readPictureStart(in);
  const rad::Header& header = start.header;
  const rad::Resolution& res = start.resolution;
  const BrightnessFunction bright = header.isXyze() ? xyzBrightness : rgbBrightness;
  const double hot_level = o.hot_level * header.exposure();
  const Geometry g = outputGeometry(o, header, res);

  // One pass streams the input. Two passes read a file twice, as real pfilt
  // does (cheaper than holding the raw pixels); only a stream is kept in memory.
  const bool keep_raw = !o.single_pass && !reopen;
  const rad::LargeBuffer<rad::Rgbe> raw = keep_raw ? readRaw(in, res) : rad::LargeBuffer<rad::Rgbe>{};

  double average = kTargetBrightness;
  Survey survey;
  if (!o.single_pass) {
    const bool xyz = header.isXyze();
    std::vector<rad::Rgbe> line(keep_raw ? 0 : static_cast<size_t>(g.xres));
    for (int y = 0; y < g.yres; ++y) {
      // Without the raw copy raw.data() is null, and no offset may be added to it.
      const rad::Rgbe* scan = line.data();
      if (keep_raw)
        scan = raw.data() + static_cast<size_t>(y) * g.xres;
      else
        rad::readScanline(in, line.data(), g.xres, y);
      if (xyz)
        survey.scan(scan, g.xres, y, o, hot_level, xyzBrightness);
      else
        survey.scan(scan, g.xres, y, o, hot_level, rgbBrightness);
    }
    if (survey.count == 0) throw rad::FormatError("picture too dark or too bright");
    average = survey.sum / static_cast<double>(survey.count);
  }
  const std::vector<HotPixel>& hot = survey.hot;
  for (float& e : exposure) e = static_cast<float>(e * (kTargetBrightness / average));

  const rad::Color exposure_color(exposure[0], exposure[1], exposure[2]);
  const double spread_factor = o.star_spread / (hot_level * rad::brightness(exposure_color)) *
                               (static_cast<double>(g.xres) * g.xres +
                                static_cast<double>(g.yres) * g.yres) / 4.0;
  ExposedScanlines source(g.xres, g.yres, exposure, hot, spread_factor);
  std::optional<rad::ByteInput> second;
  if (o.single_pass) {
    source.streamFrom(in);
  } else if (keep_raw) {
    source.readFrom(raw);
  } else {
    second.emplace(reopen());
    const rad::PictureStart again = rad::readPictureStart(*second);
    if (!(again.resolution == res)) throw rad::FormatError(second->name() + ": changed between passes");
    source.streamFrom(*second);
  }

  FilterSettings fs;
  fs.ncols = g.ncols, fs.nrows = g.nrows;
  fs.radius = o.radius, fs.threshold = o.threshold;
  fs.wrap = isFullCylinder(header) && res.yMajor();
  fs.brightness = bright;
  const Image out = filterImage(source, fs);

  rad::Header out_header = header;
  out_header.add(rad::formatCommandLine(o.command_line));
  if (!o.correct_aspect) {
    const double d = res.yMajor() ? g.x_c / g.y_r : g.y_r / g.x_c;
    if (d < 0.995 || d > 1.005) out_header.add(rad::pixelAspectLine(d));
  }
  const double d = rad::brightness(exposure_color);
  if (!nearlyEqual(d, 1.0)) out_header.add(rad::exposureLine(d));
  const double inv = 1.0 / d;
  const rad::Color corr(static_cast<float>(exposure[0] * inv), static_cast<float>(exposure[1] * inv),
                        static_cast<float>(exposure[2] * inv));
  if (!nearlyEqual(corr[0], corr[1]) || !nearlyEqual(corr[1], corr[2]))
    out_header.add(rad::colorCorrLine(corr));

  rad::LargeBuffer<rad::Rgbe> encoded(out.pixels.size());
  for (size_t i = 0; i < encoded.size(); ++i) encoded[i] = rad::encodeRgbe(out.pixels[i]);
  return rad::encodePicture(out_header, outputResolution(res, g), encoded);
}

}  // namespace pfilt
