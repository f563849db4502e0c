#pragma once
// VDP stage 1: the amplitude non-linearity of the retina (Daly 1993), which turns
// luminance into a compressive response that stands for luminance adaptation.
#include "pcompare/plane.h"

namespace pcompare {

// Daly's constants: R = L / (L + (c1 * La)^b), La the adaptation luminance.
constexpr double kDalyC1 = 12.6;
constexpr double kDalyB = 0.63;

// Response (0..1) to `luminance_cd_m2` for an eye adapted to `adapt_cd_m2`.
double amplitudeResponse(double luminance_cd_m2, double adapt_cd_m2);

// d ln R / d ln L at L = La = `adapt_cd_m2` with local adaptation (La follows L):
// how much a small luminance contrast is compressed at that level.
double localResponseGain(double adapt_cd_m2);

// The one adaptation level used for the whole comparison: the log-average
// luminance of both pictures together (floored at 1e-3 cd/m^2 per pixel), so
// that a few light sources do not set it and A,B and B,A get the same value.
double adaptationLuminance(const Plane<float>& a_cd_m2, const Plane<float>& b_cd_m2);

enum class Adaptation {
  kLocal,   // each pixel adapted to itself (Daly's conservative default)
  kGlobal,  // every pixel adapted to the adaptation luminance
};

// Response image scaled so that, at the adaptation level, a small luminance
// contrast c becomes a response contrast c: value = R / (R(La) * gain(La)).
// The CSF's absolute sensitivities then apply unchanged at the adaptation
// level, and brighter or darker regions are seen with less contrast, as the
// compressive response predicts.
Plane<float> normalisedResponse(const Plane<float>& luminance_cd_m2, double adapt_cd_m2,
                                Adaptation adaptation);

}  // namespace pcompare
