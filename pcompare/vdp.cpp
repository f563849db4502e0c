#include "pcompare/vdp.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pcompare/cortex.h"
#include "pcompare/fft.h"
#include "pcompare/masking.h"

namespace pcompare {
namespace {

// Index into [0, n) of position i of the picture extended by mirroring
// (... 2 1 0 | 0 1 2 ... n-1 | n-1 n-2 ...), for any i.
int mirror(int i, int n) {
  const int period = 2 * n;
  i %= period;
  if (i < 0) i += period;
  return i < n ? i : period - 1 - i;
}

}  // namespace

VdpResult runVdp(const Plane<float>& a_cd_m2, const Plane<float>& b_cd_m2, const VdpParams& params) {
  if (a_cd_m2.width != b_cd_m2.width || a_cd_m2.height != b_cd_m2.height)
    throw std::invalid_argument("pictures differ in size");
  const int width = a_cd_m2.width, height = a_cd_m2.height;
  VdpResult result;
  result.probability = Plane<float>(width, height);
  if (width == 0 || height == 0) return result;

  // 1. Amplitude non-linearity at one adaptation level shared by both pictures.
  result.adapt_cd_m2 = adaptationLuminance(a_cd_m2, b_cd_m2);
  const Plane<float> resp_a = normalisedResponse(a_cd_m2, result.adapt_cd_m2, params.adaptation);
  const Plane<float> resp_b = normalisedResponse(b_cd_m2, result.adapt_cd_m2, params.adaptation);

  // Both real pictures go through one complex FFT, A as the real part and B as
  // the imaginary part: every filter below is real and even (H(f) = H(-f)), so
  // after filtering the inverse transform's real part is A's band and its
  // imaginary part B's, at half the cost of transforming them separately.
  const int pad_w = nextFiveSmooth(width + 2 * kPaddingPx), pad_h = nextFiveSmooth(height + 2 * kPaddingPx);
  const int off_x = (pad_w - width) / 2, off_y = (pad_h - height) / 2;
  std::vector<Complex> spectrum(size_t(pad_w) * pad_h);
  for (int y = 0; y < pad_h; ++y) {
    const int sy = mirror(y - off_y, height);
    for (int x = 0; x < pad_w; ++x) {
      const int sx = mirror(x - off_x, width);
      spectrum[size_t(y) * pad_w + x] = Complex(resp_a.at(sx, sy), resp_b.at(sx, sy));
    }
  }
  const Fft2d fft(pad_w, pad_h);
  fft.forward(spectrum);

  // 2. CSF: band values become contrasts in threshold units.
  ViewingConditions view;
  view.pixels_per_degree = params.pixels_per_degree;
  view.distance_m = params.distance_m;
  view.adapt_cd_m2 = result.adapt_cd_m2;
  view.image_area_deg2 = (width / params.pixels_per_degree) * (height / params.pixels_per_degree);
  const std::vector<float> csf = csfGrid(pad_w, pad_h, view);
  for (size_t i = 0; i < spectrum.size(); ++i) spectrum[i] *= csf[i];

  // 3-5. Channel by channel, in a fixed order, so that the product over
  // channels (probability summation) is the same whatever the thread count.
  const CortexBank bank = makeCortexBank(pad_w, pad_h);
  Plane<float> miss(width, height, 1.0f);  // prod over channels of (1 - P)
  std::vector<Complex> band(spectrum.size());
  const float learning = float(params.learning_slope), beta = float(params.psychometric_slope);
  for (int radial = 1; radial <= kRadialBands; ++radial) {
    const int orientations = radial == kRadialBands ? 1 : kOrientations;
    for (int o = 0; o < orientations; ++o) {
      const std::vector<float>& dom = bank.dom[radial - 1];
      const std::vector<float>* fan = radial == kRadialBands ? nullptr : &bank.fan[o];
      for (size_t i = 0; i < band.size(); ++i) band[i] = spectrum[i] * (fan ? dom[i] * (*fan)[i] : dom[i]);
      fft.inverse(band);
      Plane<float> band_a(width, height), band_b(width, height);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const Complex v = band[size_t(y + off_y) * pad_w + x + off_x];
          band_a.at(x, y) = v.real(), band_b.at(x, y) = v.imag();
        }
      const int radius = envelopeRadiusPx(radial);
      Plane<float> mask_a, mask_b;
      tbb::parallel_invoke([&] { mask_a = maskEnvelope(band_a, radius); },
                           [&] { mask_b = maskEnvelope(band_b, radius); });
      tbb::parallel_for(tbb::blocked_range<int>(0, height, 8), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y)
          for (int x = 0; x < width; ++x) {
            const float diff = band_a.at(x, y) - band_b.at(x, y);
            // Te >= 1, so P < 1 - exp(-|d|^beta) < 1e-7 here: skip the work.
            if (std::abs(diff) < 1e-2f) continue;
            const double te = mutualThresholdElevation(mask_a.at(x, y), mask_b.at(x, y), learning);
            miss.at(x, y) *= float(1.0 - detectionProbability(diff, te, beta));
          }
      });
    }
  }

  size_t visible = 0;
  for (size_t i = 0; i < miss.size(); ++i) {
    const float p = 1.0f - miss.values[i];
    result.probability.values[i] = p;
    if (p >= params.visible_probability) ++visible;
  }
  result.visible_percent = 100.0 * double(visible) / double(miss.size());
  return result;
}

}  // namespace pcompare
