#pragma once
// VDP stages 4 and 5: masking (threshold elevation by the picture's own content
// in each channel) and the psychometric function, as in Daly (1993).
#include "pcompare/plane.h"

namespace pcompare {

// Daly's threshold elevation for a mask of `mask_contrast` (in threshold units,
// i.e. already weighted by the CSF):
//   Te = (1 + (k1 (k2 |m|)^s)^b)^(1/b),  k1 = W^(1 - 1/(1-Q)), k2 = W^(1/(1-Q)),
// with W = 6, Q = 0.7, b = 4. `learning_slope` s is Daly's learning effect:
// 1 for a naive observer (masking sets in at 1/W of threshold), down to 0.65 for
// one who knows the mask well. At s = Q = 0.7 masking starts at threshold and
// grows as m^0.7, the classic masking slope.
double thresholdElevation(double mask_contrast, double learning_slope);

// Mutual masking: a difference is masked only by what both pictures hold, so
// a difference cannot mask itself (Daly's recommended mode).
double mutualThresholdElevation(double contrast_a, double contrast_b, double learning_slope);

// Phase uncertainty: masking depends on how much contrast there is near a point
// in a channel, not on where the mask's oscillation happens to cross zero.
// Without this a band-pass mask is 0 at every zero crossing, thresholds drop
// back to 1 there, and a strong edge that moved by a pixel is "seen" in the
// ringing of the low bands far away. The mask is replaced by its local RMS:
// sqrt of the squared band values averaged by three passes of a box of
// 2r+1 pixels (about a Gaussian of sigma sqrt(r(r+1))), r = `radius_px`,
// clamped at the picture's edges. Daly's patent smooths the elevation with a
// mesa filter for the same reason; this is the spatial-domain equivalent.
Plane<float> maskEnvelope(const Plane<float>& band, int radius_px);

// Smoothing radius for radial band 1..6: about half the band's period, which
// is 1.5 px for band 1 and doubles with each band.
int envelopeRadiusPx(int radial_band);

// Weibull psychometric function: probability of detecting a difference of
// `difference` threshold units when the threshold is elevated by `elevation`:
//   P = 1 - exp(-(|d| / Te)^beta), beta = 3.5 in Daly's model.
double detectionProbability(double difference, double elevation, double beta);

}  // namespace pcompare
