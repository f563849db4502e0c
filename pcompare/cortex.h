#pragma once
// VDP stage 3: Watson's cortex transform as Daly (1993) uses it: radial "dom"
// (difference of mesa) filters times orientation "fan" filters, in the
// frequency domain, splitting the picture into the bands the visual cortex
// is thought to analyse separately.
//   Radial: mesa_k(rho) = 1 below rho_k - tw_k/2, 0 above rho_k + tw_k/2, a
//   raised cosine between, rho_k = 2^-k cycles/pixel, tw_k = 2/3 rho_k.
//   dom_k = mesa_(k-1) - mesa_k for k = 1..4, dom_5 = mesa_4 - base, and the
//   base band is a Gaussian with sigma = (rho_5 + tw_5/2) / 3, cut at 3 sigma.
//   Fans: 6 orientations 30 degrees apart, each a raised cosine in angle,
//   1 at its centre and 0 at the neighbours' centres.
// So 5 oriented radial bands x 6 fans + the isotropic base band = 31 channels;
// over the frequencies a picture holds they sum to 1, so no energy is lost.
#include <vector>

namespace pcompare {

constexpr int kRadialBands = 6;  // 1..5 oriented, 6 = base band
constexpr int kOrientations = 6;
constexpr int kChannels = (kRadialBands - 1) * kOrientations + 1;

// The radial filter of band 1..6 at `rho_cpp` cycles per pixel.
double domFilter(int band, double rho_cpp);
// The fan filter of orientation 0..5 at frequency angle `theta_rad`;
// orientation l is centred on l*30 degrees - 90 degrees (mod 180).
double fanFilter(int orientation, double theta_rad);

// Filters sampled on a width x height FFT grid, kept once per comparison.
struct CortexBank {
  int width = 0, height = 0;
  std::vector<std::vector<float>> dom;  // [band-1][index]
  std::vector<std::vector<float>> fan;  // [orientation][index]
};
CortexBank makeCortexBank(int width, int height);

}  // namespace pcompare
