#pragma once
// Numeric comparison of two luminance images, with the definitions of the
// project's measuring stick /work/shared/tools/hdrcmp.py (TEST first, REF second).
#include <string>

#include "pcompare/plane.h"

namespace pcompare {

// hdrcmp.py's --reduce N: box-average into about N x N cells, each
// floor(height/N) x floor(width/N) pixels (at least 1), dropping the rows and
// columns that do not fill a cell. N <= 0 returns the image unchanged.
Plane<double> reduceToCells(const Plane<double>& image, int cells);

struct NumericFigures {
  int width = 0, height = 0;     // of the compared (possibly reduced) images
  double mean_test_cd_m2 = 0;    // mean luminance of the test picture (A)
  double mean_ref_cd_m2 = 0;     // and of the reference (B)
  double mean_ratio = 0;         // mean(test) / mean(ref)
  double rmse_cd_m2 = 0;         // sqrt(mean((test - ref)^2))
  double rel_rmse = 0;           // rmse / mean(ref)
  double max_diff_cd_m2 = 0;     // max |test - ref|
  // Per-pixel relative difference |test - ref| / max(ref, floor), where the
  // floor is 1% of mean(ref) so that near-black pixels do not dominate.
  double max_rel = 0;            // its maximum
  double p95_rel = 0;            // its 95th percentile (numpy's linear interpolation)
  double tolerance = 0;          // the tolerance `within` was counted with
  double within = 0;             // fraction of pixels whose relative difference <= tolerance
};

// Both images must have the same size (throws std::invalid_argument otherwise).
NumericFigures compareNumeric(const Plane<double>& test, const Plane<double>& ref, double tolerance);

// hdrcmp.py's line, digit for digit ("mean_ratio=... within0.05=... rel_rmse=...
// p95_rel=... size=WxH"), so that scripts written for one read the other.
std::string formatHdrcmpLine(const NumericFigures& f);
// The figures hdrcmp.py does not print, in cd/m^2.
std::string formatAbsoluteLine(const NumericFigures& f);

// numpy.percentile(values, q) with its default linear interpolation; sorts a copy.
double percentileLinear(std::vector<double> values, double q_percent);

}  // namespace pcompare
