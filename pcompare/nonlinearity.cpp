#include "pcompare/nonlinearity.h"

#include <algorithm>
#include <cmath>

namespace pcompare {

double amplitudeResponse(double luminance_cd_m2, double adapt_cd_m2) {
  const double l = std::max(luminance_cd_m2, 0.0);
  return l / (l + std::pow(kDalyC1 * std::max(adapt_cd_m2, 1e-12), kDalyB));
}

double localResponseGain(double adapt_cd_m2) {
  // R = u / (u + k) with u = L^(1-b), k = c1^b, so d ln R / d ln L = (1-b) k / (u + k).
  const double u = std::pow(adapt_cd_m2, 1.0 - kDalyB), k = std::pow(kDalyC1, kDalyB);
  return (1.0 - kDalyB) * k / (u + k);
}

double adaptationLuminance(const Plane<float>& a_cd_m2, const Plane<float>& b_cd_m2) {
  double sum_log = 0;
  for (const Plane<float>* p : {&a_cd_m2, &b_cd_m2})
    for (float v : p->values) sum_log += std::log(std::max(double(v), 1e-3));
  const size_t n = a_cd_m2.size() + b_cd_m2.size();
  return n ? std::exp(sum_log / double(n)) : 1.0;
}

Plane<float> normalisedResponse(const Plane<float>& luminance_cd_m2, double adapt_cd_m2,
                                Adaptation adaptation) {
  // For global adaptation d ln R / d ln L = 1 - R; for local it is localResponseGain.
  const double r_adapt = amplitudeResponse(adapt_cd_m2, adapt_cd_m2);
  const double gain = adaptation == Adaptation::kLocal ? localResponseGain(adapt_cd_m2) : 1.0 - r_adapt;
  const double scale = 1.0 / (r_adapt * gain);
  Plane<float> out(luminance_cd_m2.width, luminance_cd_m2.height);
  for (size_t i = 0; i < out.size(); ++i) {
    const double l = luminance_cd_m2.values[i];
    const double la = adaptation == Adaptation::kLocal ? l : adapt_cd_m2;
    out.values[i] = float(amplitudeResponse(l, la) * scale);
  }
  return out;
}

}  // namespace pcompare
