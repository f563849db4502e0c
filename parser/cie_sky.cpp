#include "parser/cie_sky.h"

#include <array>
#include <cmath>

#include "rad/maths.h"

namespace parser::cie {
namespace {

using rad::kPi;

// c0 + c1 x + ... + c4 x^4 with x = (altitude - pi/4) / (pi/4), by Horner.
double fit(const std::array<double, 5>& c, double altitude) {
  const double x = (altitude - kPi / 4.0) / (kPi / 4.0);
  double sum = c[4];
  for (int i = 3; i >= 0; --i) sum = sum * x + c[static_cast<std::size_t>(i)];
  return sum;
}

}  // namespace

double clearZenithFactor(double solar_altitude) {
  const double sin_altitude = std::sin(solar_altitude);
  return 0.274 * (0.91 + 10.0 * std::exp(-3.0 * (kPi / 2.0 - solar_altitude)) + 0.45 * sin_altitude * sin_altitude);
}

double intermediateZenithFactor(double solar_altitude) {
  return (2.739 + .9891 * std::sin(.3119 + 2.6 * solar_altitude)) *
         std::exp(-(kPi / 2.0 - solar_altitude) * (.4441 + 1.48 * solar_altitude));
}

double clearIrradianceFactor(double solar_altitude) {
  return fit({2.766521, 0.547665, -0.369832, 0.009237, 0.059229}, solar_altitude);
}

double intermediateIrradianceFactor(double solar_altitude) {
  return fit({3.5556, -2.7152, -1.3081, 1.0660, 0.60227}, solar_altitude);
}

}  // namespace parser::cie
