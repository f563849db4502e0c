#pragma once
// The pcompare program without its main(): options, the comparison, the report
// and the pass/fail decision, so that tests can call it directly.
#include <optional>
#include <string>
#include <vector>

#include "pcompare/numeric.h"
#include "pcompare/vdp.h"
#include "rad/picture.h"

namespace pcompare {

// Exit statuses, as radcompare and diff use them.
constexpr int kExitPass = 0;
constexpr int kExitFail = 1;
constexpr int kExitError = 2;

struct Options {
  std::string path_a, path_b;  // A is the test picture, B the reference
  double tolerance = 0.05;     // -tol: relative difference counted as "within"
  int reduce_cells = 0;        // -reduce N
  // Pass/fail thresholds; unset ones are not tested.
  std::optional<double> max_mean_error;   // -rel: |mean_ratio - 1|
  std::optional<double> max_rel_rmse;     // -rms: rel_rmse
  std::optional<double> max_rel_diff;     // -max: max_rel
  std::optional<double> min_within;       // -within: fraction within -tol
  std::optional<double> max_vdp_percent;  // -vdp: % of pixels visibly different
  bool run_vdp = true;                    // -novdp turns it off
  VdpParams vdp;
  std::string map_hdr, map_png;  // -o, -png
  bool help = false;
};

extern const char* const kUsage;

// Parses argv (argv[0] is the program). Radiance-style single-dash long options
// (-tol 0.1) and GNU-style ones (--tol 0.1) are both accepted. Throws
// rad::FormatError for bad options.
Options parseOptions(const std::vector<std::string>& argv);

struct Comparison {
  NumericFigures numeric;
  std::optional<VdpResult> vdp;
  std::vector<std::string> failures;  // one per threshold exceeded
};

// Compares two pictures already read. Throws rad::FormatError if their sizes differ.
Comparison compare(const rad::Picture& a, const rad::Picture& b, const Options& options);

// The lines printed on standard output.
std::string formatReport(const Comparison& c, const Options& options);

// The probability map as a grey Radiance picture (value = probability) and as an
// 8-bit grey PNG (code = 255 * probability, linear, like Daly's figures).
std::vector<uint8_t> encodeMapPicture(const Plane<float>& probability, const std::vector<std::string>& argv);
std::vector<uint8_t> encodeMapPng(const Plane<float>& probability);

// The whole program: reads, compares, writes the maps, prints the report to
// `report` and returns kExitPass or kExitFail. Errors are thrown.
int runPcompare(const std::vector<std::string>& argv, std::string& report);

}  // namespace pcompare
