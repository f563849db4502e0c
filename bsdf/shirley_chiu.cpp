#include "bsdf/shirley_chiu.h"

#include <cmath>

namespace bsdf {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kQuarter = kPi / 4.0;
// Keeps the square's edge strictly inside the disk (Radiance's factor).
constexpr double kShrink = 0.9999999999999;
}  // namespace

std::array<double, 2> squareToDisk(double sx, double sy) {
  const double a = 2.0 * sx - 1.0, b = 2.0 * sy - 1.0;
  double r = 0, phi = 0;
  // The four triangles between the square's diagonals: right, top, left, bottom.
  if (a > -b) {
    if (a > b) {
      r = a, phi = kQuarter * (b / a);
    } else {
      r = b, phi = kQuarter * (2.0 - a / b);
    }
  } else if (a < b) {
    r = -a, phi = kQuarter * (4.0 + b / a);
  } else {
    r = -b, phi = b != 0 ? kQuarter * (6.0 - a / b) : 0.0;
  }
  r *= kShrink;
  return {r * std::cos(phi), r * std::sin(phi)};
}

std::array<double, 2> diskToSquare(double dx, double dy) {
  const double r = std::sqrt(dx * dx + dy * dy);
  double phi = std::atan2(dy, dx);
  if (phi < -kQuarter) phi += 2.0 * kPi;  // in [-pi/4, 7pi/4)
  double a = 0, b = 0;
  if (phi < kQuarter) {
    a = r, b = phi * a / kQuarter;
  } else if (phi < 3 * kQuarter) {
    b = r, a = -(phi - kPi / 2) * b / kQuarter;
  } else if (phi < 5 * kQuarter) {
    a = -r, b = (phi - kPi) * a / kQuarter;
  } else {
    b = -r, a = -(phi - 3 * kPi / 2) * b / kQuarter;
  }
  return {a * (0.5 / kShrink) + 0.5, b * (0.5 / kShrink) + 0.5};
}

}  // namespace bsdf
