#include "rad/spectrum.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "rad/cie_1931.h"
#include "rad/error.h"
#include "rad/maths.h"

namespace rad {

namespace {

// Radiance's RGB band limits at three components (WLPART), in nm.
constexpr float kWlLong = 780.f, kWlRedGreen = 588.f, kWlGreenBlue = 480.f, kWlShort = 380.f;

// One observer function tabulated as Radiance does: entry nm holds
// round(65535 * sum of the function from 360 nm to nm + 1 / its sum over
// 360..830 nm), kept from the last 0 before the function rises to the first
// 65535.
struct CumulativeObserver {
  int first_nm = 0, last_nm = 0;
  std::vector<uint16_t> table;  // table[nm - first_nm]

  int at(int nm) const {
    if (nm <= first_nm) return table.front();
    if (nm >= last_nm) return table.back();
    return table[static_cast<size_t>(nm - first_nm)];
  }
};

CumulativeObserver tabulate(int component) {
  double total = 0;
  for (const auto& row : kCie1931) total += row[static_cast<size_t>(component)];
  // sums[j]: the sum of the first j samples (wavelengths below 360 + j).
  std::array<double, kCie1931Count + 1> sums{};
  for (int j = 0; j < kCie1931Count; ++j)
    sums[static_cast<size_t>(j) + 1] = sums[static_cast<size_t>(j)] + kCie1931[static_cast<size_t>(j)][static_cast<size_t>(component)];
  const int lowest = kCie1931FirstNm - 1, highest = kCie1931LastNm - 1;
  std::vector<int> full;
  for (int nm = lowest; nm <= highest; ++nm)
    full.push_back(std::min(65535, static_cast<int>(65535 * sums[static_cast<size_t>(nm + 2 - kCie1931FirstNm)] / total + .5)));
  size_t first = 0;
  while (first + 1 < full.size() && full[first + 1] == 0) ++first;
  size_t last = first;
  while (last + 1 < full.size() && full[last] < 65535) ++last;
  CumulativeObserver obs;
  obs.first_nm = lowest + static_cast<int>(first);
  obs.last_nm = lowest + static_cast<int>(last);
  for (size_t k = first; k <= last; ++k) obs.table.push_back(static_cast<uint16_t>(full[k]));
  return obs;
}

const std::array<CumulativeObserver, 3>& observers() {
  static const std::array<CumulativeObserver, 3> obs = {tabulate(0), tabulate(1), tabulate(2)};
  return obs;
}

// The XYZ to RGB matrix of the standard primaries with equal-energy white,
// computed in double and kept in float as Radiance keeps it.
using Matrix3f = std::array<std::array<float, 3>, 3>;
Matrix3f xyzToRgbMatrix() {
  // Radiance's CIE_x_r ... constants (in double: the float kStandardPrimaries differ).
  const double xr = 0.640, yr = 0.330, xg = 0.290, yg = 0.600, xb = 0.150, yb = 0.060;
  const double xw = 1. / 3., yw = 1. / 3.;
  const double zr = 1 - xr - yr, zg = 1 - xg - yg, zb = 1 - xb - yb, zw = 1 - xw - yw;
  // Rows of the adjugate of the chromaticity matrix [x; y; z] (columns r, g, b).
  const double adj[3][3] = {{yg * zb - yb * zg, xb * zg - xg * zb, xg * yb - xb * yg},
                            {yb * zr - yr * zb, xr * zb - xb * zr, xb * yr - xr * yb},
                            {yr * zg - yg * zr, xg * zr - xr * zg, xr * yg - xg * yr}};
  // Each primary's scale so that white (xw/yw, 1, zw/yw) maps to RGB (1, 1, 1),
  // times the determinant.
  const double white[3] = {xw / yw, 1., zw / yw};
  Matrix3f m{};
  for (int r = 0; r < 3; ++r) {
    const double c = adj[r][0] * white[0] + adj[r][1] * white[1] + adj[r][2] * white[2];
    for (int k = 0; k < 3; ++k) m[r][k] = static_cast<float>(adj[r][k] / c);
  }
  return m;
}

// spec_dot(): the samples (long wavelengths first) against one cumulative
// observer, band edges truncated to whole nanometres.
double observe(std::span<const float> scol, const float wlpt[4], const CumulativeObserver& obs) {
  const int ncs = static_cast<int>(scol.size());
  const double step = (wlpt[0] - wlpt[3]) / static_cast<double>(ncs);
  int wl1 = truncateLikeX86(wlpt[3]);
  int n = 0;
  double sum = 0;
  if (wl1 < obs.first_nm) {
    n += truncateLikeX86((obs.first_nm - static_cast<double>(wl1)) / step);
    wl1 = obs.first_nm;
  } else if (wl1 >= obs.last_nm) {
    return 0.;
  }
  if (n < 0) return 0.;  // only for degenerate bands, where Radiance's result is undefined
  while (n < ncs) {
    const int wl0 = wl1;
    wl1 = truncateLikeX86(wlpt[3] + (n + 1) * step);
    if (wl1 >= obs.last_nm) {
      sum += (65535 - obs.at(wl0)) * scol[static_cast<size_t>(ncs - 1 - n)];
      break;
    }
    sum += (obs.at(wl1) - obs.at(wl0)) * scol[static_cast<size_t>(ncs - 1 - n)];
    ++n;
  }
  return sum * (1. / 65535.);
}

// scolor2rgb(): three samples are RGB already, more are integrated.
Color samplesToRgb(std::span<const float> scol, const float wlpt[4]) {
  if (scol.size() == 3) return {scol[0], scol[1], scol[2]};
  if (scol.empty()) return {};
  const auto& obs = observers();
  Color xyz;
  for (int c = 0; c < 3; ++c) xyz[c] = static_cast<float>(observe(scol, wlpt, obs[static_cast<size_t>(c)]));
  return cieToRgb(xyz);
}

// convertscolor(): resamples `src` (between its outer edges, either way
// round) into `dst.size()` bands from dwl0 down to dwl1, by overlap; bands
// outside the source stay 0.
void resample(std::span<float> dst, double dwl0, double dwl1, std::span<const float> src, double swl0,
              double swl1) {
  const int dnc = static_cast<int>(dst.size()), snc = static_cast<int>(src.size());
  std::fill(dst.begin(), dst.end(), 0.f);
  if (dnc < 3 || dwl0 <= dwl1 || snc == 0) return;
  const int sdir = 1 - 2 * static_cast<int>(swl0 < swl1);
  const double sstp = (swl1 - swl0) / static_cast<double>(snc);
  const double dstp = (dwl1 - dwl0) / static_cast<double>(dnc);
  const double rdstp = 1. / dstp;
  if (dnc == snc && (dwl0 - swl0) * (dwl0 - swl0) + (dwl1 - swl1) * (dwl1 - swl1) <= .5) {
    std::copy(src.begin(), src.end(), dst.begin());
    return;
  }
  int si = 0, ssi = 0, di = 0;
  double wl = 0;
  if ((sdir > 0 ? swl0 : swl1) <= dwl0) {
    if (sdir > 0) {
      wl = swl0;
      ssi = 0;
    } else {
      wl = swl1;
      ssi = snc - 1;
    }
    si = 0;
    di = truncateLikeX86((wl - dwl0) * rdstp);
  } else {
    wl = dwl0;
    if (sdir > 0) {
      ssi = si = truncateLikeX86((wl - swl0) / sstp);
    } else {
      si = truncateLikeX86((wl - swl1) / -sstp);
      ssi = snc - 1 - si;
    }
    di = 0;
  }
  // Positions beyond an int only arise from degenerate bands (undefined in Radiance).
  if (si < 0 || di < 0) return;
  swl0 += (sdir < 0) * sstp;
  while (si < snc && di < dnc) {
    double interval = 0;
    if (swl0 + (ssi + sdir) * sstp < dwl0 + (di + 1) * dstp) {
      interval = dwl0 + (di + 1) * dstp - wl;
      dst[static_cast<size_t>(di++)] += src[static_cast<size_t>(ssi)] * interval * rdstp;
    } else {
      interval = swl0 + (ssi + sdir) * sstp - wl;
      dst[static_cast<size_t>(di)] += src[static_cast<size_t>(ssi)] * interval * rdstp;
      ssi += sdir;
      si++;
    }
    wl += interval;
  }
}

}  // namespace

int cieCumulative(int component, int nm) { return observers().at(static_cast<size_t>(component)).at(nm); }

Color cieToRgb(const Color& xyz) {
  static const Matrix3f m = xyzToRgbMatrix();
  Color rgb;
  for (int r = 0; r < 3; ++r) rgb[r] = m[r][0] * xyz[0] + m[r][1] * xyz[1] + m[r][2] * xyz[2];
  // clipgamut() with only the lower bound: black below zero luminance, else
  // negative components pulled towards the grey of the same Y.
  const double brightness = xyz[1];
  if (brightness < 0.) return {};
  const double v = brightness;
  float grey[3];
  for (float& g : grey) g = static_cast<float>(v * 1. + (1. - v) * 0.);
  double keep = 1.;
  bool clipped = false;
  for (int i = 0; i < 3; ++i)
    if (rgb[i] < 0.f) {
      const float t = (0.f - grey[i]) / (rgb[i] - grey[i]);  // float, as in Radiance
      if (t < keep) keep = t;
      clipped = true;
    }
  if (clipped)
    for (int i = 0; i < 3; ++i) rgb[i] = static_cast<float>(keep * rgb[i] + (1. - keep) * grey[i]);
  return rgb;
}

Color spectrumToRgb(std::span<const float> samples, double first_edge_nm, double last_edge_nm) {
  const int snc = static_cast<int>(samples.size());
  if (snc <= kMaxSpectralSamples && first_edge_nm > last_edge_nm) {
    const float wlpt[4] = {static_cast<float>(first_edge_nm), kWlRedGreen, kWlGreenBlue,
                           static_cast<float>(last_edge_nm)};
    return samplesToRgb(samples, wlpt);
  }
  int dnc = truncateLikeX86(snc * (kWlLong - kWlShort) / std::fabs(first_edge_nm - last_edge_nm) + .99);
  if (dnc > kMaxSpectralSamples) dnc = kMaxSpectralSamples;
  if (dnc <= 0) return {};
  std::array<float, kMaxSpectralSamples> bands{};
  const std::span<float> used(bands.data(), static_cast<size_t>(dnc));
  resample(used, kWlLong, kWlShort, samples, first_edge_nm, last_edge_nm);
  const float wlpt[4] = {kWlLong, kWlRedGreen, kWlGreenBlue, kWlShort};
  return samplesToRgb(used, wlpt);
}

Color spectrumPrimitiveRgb(std::span<const double> real_args) {
  if (real_args.size() < 5) throw FormatError("bad # arguments");
  const size_t n = real_args.size() - 2;
  const double half_step = 0.5 * (real_args[1] - real_args[0]) / (static_cast<double>(real_args.size()) - 3.0);
  std::vector<float> samples(n);
  for (size_t k = 0; k < n; ++k) samples[k] = static_cast<float>(real_args[k + 2]);
  return spectrumToRgb(samples, real_args[0] - half_step, real_args[1] + half_step);
}

Color specfileRgb(const DataSet& spectrum) {
  if (spectrum.dimensions() != 1) throw FormatError("data file must be 1-dimensional");
  const DataAxis& axis = spectrum.axes[0];
  const int n = axis.points.empty() ? axis.count : 2 * axis.count;
  const double step = axis.extent / (n - 1.0);
  std::vector<float> samples(static_cast<size_t>(n));
  for (int k = n; k-- > 0;) {
    const double wl = axis.origin + k * step;
    samples[static_cast<size_t>(k)] = static_cast<float>(dataValue(spectrum, std::span<const double>(&wl, 1)));
  }
  const float far_end = axis.origin + axis.extent;  // a float sum, as Radiance's
  return spectrumToRgb(std::span<const float>(samples.data(), static_cast<size_t>(axis.count)),
                       axis.origin - .5 * step, far_end + .5 * step);
}

SpectrumSamples sampleSpectrum(const DataSet& spectrum, SpectrumValues values) {
  if (spectrum.dimensions() != 1) throw FormatError("a spectrum must be one-dimensional");
  const DataAxis& axis = spectrum.axes[0];
  const double step = axis.extent / (axis.count - 1.0);
  SpectrumSamples s;
  for (int i = 0; i < axis.count; ++i) {
    const double wl = axis.origin + i * step;
    s.wavelengths.push_back(wl);
    s.values.push_back(values == SpectrumValues::points ? spectrum.values[static_cast<size_t>(i)]
                                                        : dataValue(spectrum, std::span<const double>(&wl, 1)));
  }
  const float far_end = axis.origin + axis.extent;
  s.first_edge_nm = axis.origin - .5 * step;
  s.last_edge_nm = far_end + .5 * step;
  return s;
}

}  // namespace rad
