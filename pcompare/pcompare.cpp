#include "pcompare/pcompare.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pcompare/luminance.h"
#include "rad/byte_io.h"
#include "rad/error.h"
#include "rad/png.h"

namespace pcompare {

const char* const kUsage =
    "usage: pcompare [options] A.hdr B.hdr\n"
    "Compare two Radiance pictures of the same size: A is the test, B the reference.\n"
    "Luminance is 179*(0.265R+0.670G+0.065B) cd/m2 after undoing EXPOSURE (Y for XYZE).\n"
    "\n"
    "Numeric figures (the definitions of the project's hdrcmp.py, same first line):\n"
    "  mean_ratio  mean(A)/mean(B)       rel_rmse  RMSE/mean(B)\n"
    "  withinT     fraction of pixels with |A-B|/max(B, 0.01 mean(B)) <= T\n"
    "  p95_rel     95th percentile of that relative difference, max_rel its maximum\n"
    "  rmse, max_diff in cd/m2\n"
    "  -tol T       tolerance for withinT (default 0.05)\n"
    "  -reduce N    box-reduce both pictures to about N x N cells first (numeric only)\n"
    "\n"
    "Pass/fail (exit 0 pass, 1 fail, 2 error; one result= line says which):\n"
    "  -rel E       fail if |mean_ratio - 1| > E\n"
    "  -rms E       fail if rel_rmse > E\n"
    "  -max E       fail if max_rel > E\n"
    "  -within F    fail if withinT < F\n"
    "  -vdp P       fail if more than P% of the pixels are visibly different\n"
    "\n"
    "Visible Differences Predictor (Daly 1993), printed as vdp_visible=P%: the\n"
    "percentage of pixels whose detection probability is >= 0.75.\n"
    "  -ppd N       picture pixels per degree of visual angle (default 30, about a\n"
    "               96-dpi screen at 0.5 m)\n"
    "  -dist M      viewing distance in metres, for the CSF (default 0.5)\n"
    "  -mslope S    masking learning slope, 0.65 (trained) .. 1 (naive), default 0.7\n"
    "  -pslope B    psychometric function slope (default 3.5)\n"
    "  -adapt local|global  amplitude non-linearity adapted to each pixel (default)\n"
    "               or to the pictures' log-mean luminance\n"
    "  -o map.hdr   write the probability map as a grey picture (value = probability)\n"
    "  -png map.png write it as a grey PNG (255 = certain to be seen)\n"
    "  -novdp       numeric figures only\n"
    "Stages: amplitude non-linearity R = L/(L + (12.6 La)^0.63); Daly's CSF at one\n"
    "adaptation level (the log-mean luminance of both pictures), with the oblique\n"
    "effect; cortex transform, 5 radial x 6 orientation bands + the base band;\n"
    "mutual masking (W=6, Q=0.7, b=4); Weibull psychometric function; probability\n"
    "summation over the 31 channels.\n"
    "What the model leaves out: the eye's optics (no MTF/glare, so bright sources\n"
    "do not veil their surroundings); local adaptation of the CSF (one CSF for the\n"
    "picture, so very dark or very bright regions are judged only through the\n"
    "non-linearity); phase uncertainty; colour (luminance only); eccentricity\n"
    "(the observer looks at every point); temporal effects. The CSF is zero at\n"
    "zero frequency, so a uniform change of the whole picture (an exposure\n"
    "difference) is seen only at its edges: use the numeric figures for that.\n"
    "HDR-FLIP is not implemented.\n";

namespace {

// CLI11 (2.1) takes only "--name" for long options; Radiance users type "-name".
std::vector<std::string> withDoubleDashes(const std::vector<std::string>& argv) {
  static constexpr const char* kLong[] = {"tol", "reduce", "rel", "rms", "max", "within", "vdp", "ppd",
                                          "dist", "mslope", "pslope", "adapt", "png", "novdp", "help"};
  std::vector<std::string> out;
  for (size_t i = 1; i < argv.size(); ++i) {
    std::string a = argv[i];
    for (const char* name : kLong)
      if (a == std::string("-") + name) a = "-" + a;
    out.push_back(a);
  }
  return out;
}

}  // namespace

Options parseOptions(const std::vector<std::string>& argv) {
  Options o;
  CLI::App app{"pcompare"};
  app.set_help_flag();  // our own --help text
  app.add_flag("-h,--help", o.help);
  app.add_option("--tol", o.tolerance)->check(CLI::NonNegativeNumber);
  app.add_option("--reduce", o.reduce_cells)->check(CLI::PositiveNumber);
  app.add_option("--rel", o.max_mean_error)->check(CLI::NonNegativeNumber);
  app.add_option("--rms", o.max_rel_rmse)->check(CLI::NonNegativeNumber);
  app.add_option("--max", o.max_rel_diff)->check(CLI::NonNegativeNumber);
  app.add_option("--within", o.min_within)->check(CLI::Range(0.0, 1.0));
  app.add_option("--vdp", o.max_vdp_percent)->check(CLI::Range(0.0, 100.0));
  app.add_option("--ppd", o.vdp.pixels_per_degree)->check(CLI::PositiveNumber);
  app.add_option("--dist", o.vdp.distance_m)->check(CLI::PositiveNumber);
  app.add_option("--mslope", o.vdp.learning_slope)->check(CLI::Range(0.3, 1.5));
  app.add_option("--pslope", o.vdp.psychometric_slope)->check(CLI::PositiveNumber);
  std::string adapt = "local";
  app.add_option("--adapt", adapt)->check(CLI::IsMember({"local", "global"}));
  app.add_option("-o", o.map_hdr);
  app.add_option("--png", o.map_png);
  bool no_vdp = false;
  app.add_flag("--novdp", no_vdp);
  std::vector<std::string> files;
  app.add_option("pictures", files);
  std::vector<std::string> args = withDoubleDashes(argv);
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw rad::FormatError(std::string(e.what()) + " (try --help)");
  }
  if (o.help) return o;
  if (files.size() != 2) throw rad::FormatError("expected two pictures, A and B (try --help)");
  o.path_a = files[0], o.path_b = files[1];
  if (o.path_a == "-" && o.path_b == "-") throw rad::FormatError("only one picture can come from standard input");
  o.vdp.adaptation = adapt == "global" ? Adaptation::kGlobal : Adaptation::kLocal;
  o.run_vdp = !no_vdp;
  if (no_vdp && (o.max_vdp_percent || !o.map_hdr.empty() || !o.map_png.empty()))
    throw rad::FormatError("-novdp conflicts with -vdp, -o and -png");
  return o;
}

namespace {

Plane<float> toFloat(const Plane<double>& p) {
  Plane<float> out(p.width, p.height);
  for (size_t i = 0; i < p.size(); ++i) out.values[i] = float(p.values[i]);
  return out;
}

std::string exceeded(const char* name, double value, const char* op, double limit) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s=%.6g %s %g", name, value, op, limit);
  return buf;
}

}  // namespace

Comparison compare(const rad::Picture& a, const rad::Picture& b, const Options& options) {
  if (a.width != b.width || a.height != b.height)
    throw rad::FormatError(options.path_a + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                           " but " + options.path_b + " is " + std::to_string(b.width) + "x" +
                           std::to_string(b.height) + ": pictures must have the same size");
  Comparison c;
  const Plane<double> lum_a = luminanceCdM2(a), lum_b = luminanceCdM2(b);
  c.numeric = compareNumeric(reduceToCells(lum_a, options.reduce_cells), reduceToCells(lum_b, options.reduce_cells),
                             options.tolerance);
  if (options.run_vdp) c.vdp = runVdp(toFloat(lum_a), toFloat(lum_b), options.vdp);

  const NumericFigures& f = c.numeric;
  // Written as !(x <= limit) so that a NaN figure (black reference) fails.
  if (options.max_mean_error && !(std::abs(f.mean_ratio - 1) <= *options.max_mean_error))
    c.failures.push_back(exceeded("|mean_ratio-1|", std::abs(f.mean_ratio - 1), ">", *options.max_mean_error));
  if (options.max_rel_rmse && !(f.rel_rmse <= *options.max_rel_rmse))
    c.failures.push_back(exceeded("rel_rmse", f.rel_rmse, ">", *options.max_rel_rmse));
  if (options.max_rel_diff && !(f.max_rel <= *options.max_rel_diff))
    c.failures.push_back(exceeded("max_rel", f.max_rel, ">", *options.max_rel_diff));
  if (options.min_within && !(f.within >= *options.min_within))
    c.failures.push_back(exceeded("within", f.within, "<", *options.min_within));
  if (options.max_vdp_percent && c.vdp && !(c.vdp->visible_percent <= *options.max_vdp_percent))
    c.failures.push_back(exceeded("vdp_visible%", c.vdp->visible_percent, ">", *options.max_vdp_percent));
  return c;
}

std::string formatReport(const Comparison& c, const Options& options) {
  std::string out = formatHdrcmpLine(c.numeric) + "\n" + formatAbsoluteLine(c.numeric) + "\n";
  if (c.vdp) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "vdp_visible=%.3f%% ppd=%g dist=%g adapt=%.4g cd/m2\n", c.vdp->visible_percent,
                  options.vdp.pixels_per_degree, options.vdp.distance_m, c.vdp->adapt_cd_m2);
    out += buf;
  }
  const bool tested = options.max_mean_error || options.max_rel_rmse || options.max_rel_diff || options.min_within ||
                      options.max_vdp_percent;
  if (tested) {
    if (c.failures.empty()) {
      out += "result=pass\n";
    } else {
      out += "result=fail";
      for (size_t i = 0; i < c.failures.size(); ++i) out += (i ? ", " : " ") + c.failures[i];
      out += "\n";
    }
  }
  return out;
}

std::vector<uint8_t> encodeMapPicture(const Plane<float>& probability, const std::vector<std::string>& argv) {
  rad::Picture pic;
  pic.width = probability.width, pic.height = probability.height;
  pic.file_resolution = {rad::kStandardOrientation, pic.width, pic.height};
  pic.pixels.resize(probability.size());
  for (size_t i = 0; i < probability.size(); ++i) {
    const float p = probability.values[i];
    pic.pixels[i] = rad::Color(p, p, p);
  }
  // A fresh header: the inputs' EXPOSURE must not rescale a probability.
  rad::Header input;
  input.add("#?RADIANCE");
  const rad::Header header = rad::outputHeader(input, argv, {}, rad::kFormatRgbe);
  return rad::encodePicture(pic, header);
}

std::vector<uint8_t> encodeMapPng(const Plane<float>& probability) {
  // encodePng applies the sRGB curve; undo it first so that the grey code is
  // linear in probability (128 = 0.5), as in Daly's figures.
  rad::Picture pic;
  pic.width = probability.width, pic.height = probability.height;
  pic.file_resolution = {rad::kStandardOrientation, pic.width, pic.height};
  pic.pixels.resize(probability.size());
  for (size_t i = 0; i < probability.size(); ++i) {
    const double code = std::clamp(double(probability.values[i]), 0.0, 1.0);
    const float lin = float(code <= 0.04045 ? code / 12.92 : std::pow((code + 0.055) / 1.055, 2.4));
    pic.pixels[i] = rad::Color(lin, lin, lin);
  }
  pic.header.add("#?RADIANCE");
  pic.header.add(rad::formatLine(rad::kFormatRgbe));
  return rad::encodePng(pic, 1.0);
}

int runPcompare(const std::vector<std::string>& argv, std::string& report) {
  const Options options = parseOptions(argv);
  if (options.help) {
    report = kUsage;
    return kExitPass;
  }
  const rad::Picture a = rad::readPictureFile(options.path_a);
  const rad::Picture b = rad::readPictureFile(options.path_b);
  const Comparison c = compare(a, b, options);
  if (c.vdp && !options.map_hdr.empty())
    rad::writeFileAtomically(options.map_hdr, encodeMapPicture(c.vdp->probability, argv));
  if (c.vdp && !options.map_png.empty()) rad::writeFileAtomically(options.map_png, encodeMapPng(c.vdp->probability));
  report = formatReport(c, options);
  return c.failures.empty() ? kExitPass : kExitFail;
}

}  // namespace pcompare
