#include "pcompare/csf.h"

#include <algorithm>
#include <cmath>

namespace pcompare {
namespace {

double dalyS1(double rho, double a, double b, double image_area_deg2) {
  constexpr double kEps = 0.9;
  const double be = b * kEps * rho;
  if (rho <= 0 || be > 50) return 0;  // exp overflow guard: sensitivity is nil there anyway
  const double size_term = std::pow(std::pow(3.23 * std::pow(rho * rho * image_area_deg2, -0.3), 5.0) + 1.0, -0.2);
  return size_term * a * kEps * rho * std::exp(-be) * std::sqrt(1.0 + 0.06 * std::exp(be));
}

}  // namespace

double dalyCsf(double rho_cpd, double theta_rad, const ViewingConditions& view) {
  const double l = std::max(view.adapt_cd_m2, 1e-4);
  const double a = 0.801 * std::pow(1.0 + 0.7 / l, -0.2);
  const double b = 0.3 * std::pow(1.0 + 100.0 / l, 0.15);
  const double r_a = 0.856 * std::pow(std::max(view.distance_m, 1e-3), 0.14);
  const double r_e = 1.0;  // eccentricity 0: the observer looks at every point
  constexpr double kOb = 0.78;
  const double r_theta = (1 - kOb) / 2 * std::cos(4 * theta_rad) + (1 + kOb) / 2;
  const double s = std::min(dalyS1(rho_cpd / (r_a * r_e * r_theta), a, b, view.image_area_deg2),
                            dalyS1(rho_cpd, a, b, view.image_area_deg2));
  return kDalyCsfPeak * s;
}

std::vector<float> csfGrid(int width, int height, const ViewingConditions& view) {
  std::vector<float> grid(size_t(width) * height);
  for (int v = 0; v < height; ++v) {
    const double fy = fftFrequency(v, height);
    for (int u = 0; u < width; ++u) {
      const double fx = fftFrequency(u, width);
      const double rho_cpd = std::hypot(fx, fy) * view.pixels_per_degree;
      grid[size_t(v) * width + u] = float(dalyCsf(rho_cpd, std::atan2(fy, fx), view));
    }
  }
  return grid;
}

}  // namespace pcompare
