#include "pcompare/numeric.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pcompare {

Plane<double> reduceToCells(const Plane<double>& image, int cells) {
  if (cells <= 0) return image;
  const int fy = std::max(1, image.height / cells), fx = std::max(1, image.width / cells);
  Plane<double> out(image.width / fx, image.height / fy);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      double sum = 0;
      for (int j = 0; j < fy; ++j)
        for (int i = 0; i < fx; ++i) sum += image.at(x * fx + i, y * fy + j);
      out.at(x, y) = sum / (double(fx) * fy);
    }
  return out;
}

double percentileLinear(std::vector<double> values, double q_percent) {
  if (values.empty()) return 0;
  const double pos = q_percent / 100.0 * double(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  std::nth_element(values.begin(), values.begin() + lo, values.end());
  const double v_lo = values[lo];
  const double v_hi = hi == lo ? v_lo : *std::min_element(values.begin() + lo + 1, values.end());
  return v_lo + (pos - double(lo)) * (v_hi - v_lo);
}

NumericFigures compareNumeric(const Plane<double>& test, const Plane<double>& ref, double tolerance) {
  if (test.width != ref.width || test.height != ref.height)
    throw std::invalid_argument("images differ in size");
  NumericFigures f;
  f.width = test.width, f.height = test.height, f.tolerance = tolerance;
  const size_t n = test.size();
  if (n == 0) return f;
  double sum_t = 0, sum_r = 0, sum_sq = 0;
  for (size_t i = 0; i < n; ++i) {
    sum_t += test.values[i], sum_r += ref.values[i];
    const double d = test.values[i] - ref.values[i];
    sum_sq += d * d;
    f.max_diff_cd_m2 = std::max(f.max_diff_cd_m2, std::abs(d));
  }
  f.mean_test_cd_m2 = sum_t / double(n);
  f.mean_ref_cd_m2 = sum_r / double(n);
  f.mean_ratio = f.mean_test_cd_m2 / f.mean_ref_cd_m2;  // inf/nan for a black reference, as hdrcmp
  f.rmse_cd_m2 = std::sqrt(sum_sq / double(n));
  f.rel_rmse = f.rmse_cd_m2 / f.mean_ref_cd_m2;
  const double floor = 0.01 * f.mean_ref_cd_m2;
  std::vector<double> rel(n);
  size_t within = 0;
  for (size_t i = 0; i < n; ++i) {
    rel[i] = std::abs(test.values[i] - ref.values[i]) / std::max(ref.values[i], floor);
    if (rel[i] <= tolerance) ++within;
    f.max_rel = std::max(f.max_rel, rel[i]);
  }
  f.within = double(within) / double(n);
  f.p95_rel = percentileLinear(std::move(rel), 95.0);
  return f;
}

std::string formatHdrcmpLine(const NumericFigures& f) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "mean_ratio=%.4f within%g=%.4f rel_rmse=%.4f p95_rel=%.4f size=%dx%d",
                f.mean_ratio, f.tolerance, f.within, f.rel_rmse, f.p95_rel, f.width, f.height);
  return buf;
}

std::string formatAbsoluteLine(const NumericFigures& f) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "mean_a=%.6g mean_b=%.6g rmse=%.6g max_diff=%.6g max_rel=%.4f (cd/m2)",
                f.mean_test_cd_m2, f.mean_ref_cd_m2, f.rmse_cd_m2, f.max_diff_cd_m2, f.max_rel);
  return buf;
}

}  // namespace pcompare
