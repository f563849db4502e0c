#include "pcompare/cortex.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pcompare/csf.h"

namespace pcompare {
namespace {

double mesa(int k, double rho) {
  const double peak = std::ldexp(1.0, -k), tw = peak * 2.0 / 3.0;
  if (rho <= peak - tw / 2) return 1;
  if (rho >= peak + tw / 2) return 0;
  return 0.5 * (1 + std::cos(std::numbers::pi * (rho - peak + tw / 2) / tw));
}

double baseBand(double rho) {
  const double peak = std::ldexp(1.0, -(kRadialBands - 1)), tw = peak * 2.0 / 3.0;
  const double cutoff = peak + tw / 2, sigma = cutoff / 3;
  return rho < cutoff ? std::exp(-rho * rho / (2 * sigma * sigma)) : 0.0;
}

}  // namespace

double domFilter(int band, double rho_cpp) {
  if (band == kRadialBands) return baseBand(rho_cpp);
  const double lower = band == kRadialBands - 1 ? baseBand(rho_cpp) : mesa(band, rho_cpp);
  // The mesa/base difference can dip a hair below 0 where the Gaussian and the
  // raised cosine cross; a filter gain is never negative.
  return std::max(0.0, mesa(band - 1, rho_cpp) - lower);
}

double fanFilter(int orientation, double theta_rad) {
  constexpr double kWidth = std::numbers::pi / kOrientations;
  const double centre = orientation * kWidth - std::numbers::pi / 2;
  // Orientation is an angle mod pi: f and -f are the same grating.
  double d = std::fmod(std::abs(theta_rad - centre), std::numbers::pi);
  if (d > std::numbers::pi / 2) d = std::numbers::pi - d;
  return d < kWidth ? 0.5 * (1 + std::cos(std::numbers::pi * d / kWidth)) : 0.0;
}

CortexBank makeCortexBank(int width, int height) {
  CortexBank bank;
  bank.width = width, bank.height = height;
  const size_t n = size_t(width) * height;
  bank.dom.assign(kRadialBands, std::vector<float>(n));
  bank.fan.assign(kOrientations, std::vector<float>(n));
  for (int v = 0; v < height; ++v) {
    const double fy = fftFrequency(v, height);
    for (int u = 0; u < width; ++u) {
      const double fx = fftFrequency(u, width);
      const size_t i = size_t(v) * width + u;
      const double rho = std::hypot(fx, fy), theta = std::atan2(fy, fx);
      for (int b = 1; b <= kRadialBands; ++b) bank.dom[b - 1][i] = float(domFilter(b, rho));
      for (int o = 0; o < kOrientations; ++o)
        bank.fan[o][i] = (u == 0 && v == 0) ? 0.f : float(fanFilter(o, theta));
    }
  }
  return bank;
}

}  // namespace pcompare
