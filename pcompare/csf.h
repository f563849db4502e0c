#pragma once
// VDP stage 2: Daly's (1993) contrast sensitivity function, which weights each
// spatial frequency by the eye's sensitivity for the stated viewing conditions.
#include <vector>

namespace pcompare {

struct ViewingConditions {
  double pixels_per_degree = 30;   // picture pixels per degree of visual angle
  double distance_m = 0.5;         // viewing distance (the CSF's accommodation term)
  double adapt_cd_m2 = 50;         // adaptation luminance
  double image_area_deg2 = 100;    // picture area in square degrees (Daly's i^2)
};

// Daly's peak-sensitivity calibration constant P.
constexpr double kDalyCsfPeak = 250.0;

// Absolute sensitivity (1 / threshold contrast) at `rho_cpd` cycles per degree,
// orientation `theta_rad` (0 = horizontal frequency), on the optical axis:
//   S = P min(S1(rho / (ra re rtheta)), S1(rho)),
//   S1(rho) = ((3.23 (rho^2 i^2)^-0.3)^5 + 1)^-0.2 A eps rho exp(-B eps rho) sqrt(1 + 0.06 exp(B eps rho)),
//   A = 0.801 (1 + 0.7/L)^-0.2, B = 0.3 (1 + 100/L)^0.15, eps = 0.9,
//   ra = 0.856 d^0.14, re = 1 (eccentricity 0), rtheta = 0.11 cos(4 theta) + 0.89.
// rtheta is the oblique effect: diagonal frequencies are seen less well.
// Zero at rho = 0: the model sees no uniform offset (see pcompare --help).
double dalyCsf(double rho_cpd, double theta_rad, const ViewingConditions& view);

// The CSF sampled on the frequency grid of a width x height FFT (row-major,
// index u -> u/width cycles per pixel, wrapping to negative above width/2).
std::vector<float> csfGrid(int width, int height, const ViewingConditions& view);

// Frequency in cycles per pixel of FFT index `u` of an `n`-point transform.
inline double fftFrequency(int u, int n) { return (u <= n / 2 ? u : u - n) / double(n); }

}  // namespace pcompare
