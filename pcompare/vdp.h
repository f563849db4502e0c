#pragma once
// Daly's Visible Differences Predictor (1993): the probability, at each pixel,
// that an observer sees a difference between two pictures.
//   1. amplitude non-linearity (nonlinearity.h)
//   2. contrast sensitivity function (csf.h)
//   3. cortex transform into 31 channels (cortex.h)
//   4. mutual masking with a learning slope (masking.h)
//   5. psychometric function per channel, then probability summation over
//      channels: P = 1 - prod(1 - P_channel)
#include "pcompare/csf.h"
#include "pcompare/nonlinearity.h"
#include "pcompare/plane.h"

namespace pcompare {

struct VdpParams {
  double pixels_per_degree = 30;  // about a 96-dpi monitor seen from half a metre
  double distance_m = 0.5;
  double learning_slope = 0.7;    // see thresholdElevation()
  double psychometric_slope = 3.5;
  double visible_probability = 0.75;  // a pixel "has a visible difference" at this probability
  Adaptation adaptation = Adaptation::kLocal;
};

struct VdpResult {
  Plane<float> probability;      // detection probability, 0..1, same size as the inputs
  double visible_percent = 0;    // % of pixels with probability >= visible_probability
  double adapt_cd_m2 = 0;        // the adaptation luminance used
};

// `a` and `b` are luminance in cd/m^2, the same size (throws std::invalid_argument
// otherwise). Symmetric by construction except for float rounding: swapping
// a and b gives the same map.
VdpResult runVdp(const Plane<float>& a_cd_m2, const Plane<float>& b_cd_m2, const VdpParams& params);

// How far the picture is extended (by mirroring) on each side before the
// frequency-domain filtering, so that the FFT's wrap-around does not join
// opposite edges; the padded size is then rounded up to a 5-smooth number.
constexpr int kPaddingPx = 32;

}  // namespace pcompare
