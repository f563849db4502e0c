#include "pcompare/masking.h"

#include <algorithm>
#include <algorithm>
#include <cmath>
#include <vector>

namespace pcompare {

namespace {

constexpr double kW = 6.0, kQ = 0.7;
// k1 = W^(1 - 1/(1-Q)), k2 = W^(1/(1-Q)), as logarithms, so that the per-pixel
// work is one log and one exp: this runs 31 times per pixel.
const float kLogK1 = float((1.0 - 1.0 / (1.0 - kQ)) * std::log(kW));
const float kLogK2 = float(1.0 / (1.0 - kQ) * std::log(kW));

}  // namespace

double thresholdElevation(double mask_contrast, double learning_slope) {
  const float m = std::abs(float(mask_contrast));
  if (m == 0) return 1.0;
  const float t = std::exp(kLogK1 + float(learning_slope) * (kLogK2 + std::log(m)));
  const float t2 = t * t;
  return std::sqrt(std::sqrt(1.0f + t2 * t2));  // (1 + t^b)^(1/b) with b = 4
}

double mutualThresholdElevation(double contrast_a, double contrast_b, double learning_slope) {
  // Te is monotonic in |m|, so the smaller mask gives the smaller elevation.
  return thresholdElevation(std::min(std::abs(contrast_a), std::abs(contrast_b)), learning_slope);
}

namespace {

// Sample i of a line of n, clamped to the ends.
inline int clampIndex(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }

// Box of 2r+1 along each row, by a running sum with clamped ends.
void boxRows(Plane<float>& p, int r, std::vector<float>& line) {
  const int n = p.width;
  line.resize(n);
  const float scale = 1.0f / float(2 * r + 1);
  for (int y = 0; y < p.height; ++y) {
    float* row = &p.at(0, y);
    std::copy(row, row + n, line.begin());
    float sum = 0;
    for (int i = -r; i <= r; ++i) sum += line[clampIndex(i, n)];
    for (int x = 0; x < n; ++x) {
      row[x] = sum * scale;
      sum += line[clampIndex(x + r + 1, n)] - line[clampIndex(x - r, n)];
    }
  }
}

// Box of 2r+1 along each column, sweeping whole rows so that memory is read
// in order (a column-by-column pass is dominated by cache misses).
void boxColumns(Plane<float>& p, int r, std::vector<float>& copy, std::vector<float>& sum) {
  const int w = p.width, h = p.height;
  copy = p.values;
  sum.assign(w, 0.0f);
  auto row = [&](int y) { return copy.data() + size_t(clampIndex(y, h)) * w; };
  for (int i = -r; i <= r; ++i) {
    const float* src = row(i);
    for (int x = 0; x < w; ++x) sum[x] += src[x];
  }
  const float scale = 1.0f / float(2 * r + 1);
  for (int y = 0; y < h; ++y) {
    float* dst = &p.at(0, y);
    const float *in = row(y + r + 1), *out = row(y - r);
    for (int x = 0; x < w; ++x) {
      dst[x] = sum[x] * scale;
      sum[x] += in[x] - out[x];
    }
  }
}

}  // namespace

Plane<float> maskEnvelope(const Plane<float>& band, int radius_px) {
  Plane<float> out = band;
  for (float& v : out.values) v *= v;
  if (radius_px > 0 && !out.values.empty()) {
    std::vector<float> a, b;
    for (int pass = 0; pass < 3; ++pass) {
      boxRows(out, radius_px, a);
      boxColumns(out, radius_px, a, b);
    }
  }
  // Running sums can leave a tiny negative residue where the squares are 0.
  for (float& v : out.values) v = std::sqrt(std::max(v, 0.0f));
  return out;
}

int envelopeRadiusPx(int radial_band) { return std::max(1, (3 << (radial_band - 1)) / 4); }

double detectionProbability(double difference, double elevation, double beta) {
  const float x = std::abs(float(difference)) / float(elevation);
  if (x == 0) return 0.0;
  return 1.0f - std::exp(-std::exp(float(beta) * std::log(x)));
}

}  // namespace pcompare
