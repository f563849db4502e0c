#include "rad/data_file.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "rad/byte_io.h"
#include "rad/maths.h"
#include "rad/value_words.h"

namespace rad {

namespace {

std::string dimensionName(int k) { return "dimension " + std::to_string(k + 1); }

void readAxis(ValueWords& words, int k, DataAxis& axis) {
  const std::string dim = dimensionName(k);
  axis.origin = static_cast<float>(words.nextReal("the beginning of " + dim));
  const auto end = static_cast<float>(words.nextReal("the end of " + dim));
  axis.count = words.nextInt("the number of points of " + dim);
  if (axis.count < 2)
    words.fail(dim + " has " + std::to_string(axis.count) + " points (at least 2 are needed)");
  axis.extent = end - axis.origin;
  if (axis.extent != 0.f) return;
  // Equal ends: the coordinates follow. Each takes at least two bytes.
  if (static_cast<size_t>(axis.count) > (words.remaining() + 1) / 2)
    words.fail("unexpected end of file: " + dim + " announces " + std::to_string(axis.count) +
               " coordinates");
  axis.points.resize(static_cast<size_t>(axis.count));
  for (int j = 0; j < axis.count; ++j)
    axis.points[j] = static_cast<float>(words.nextReal("coordinate " + std::to_string(j + 1) + " of " + dim));
  // Radiance's test: each step goes the way of the next one (so a decreasing
  // list may repeat a value, an increasing one may not).
  const std::vector<float>& p = axis.points;
  for (int j = 1; j + 1 < axis.count; ++j)
    if ((p[j - 1] < p[j]) != (p[j] < p[j + 1]))
      words.fail("the coordinates of " + dim + " neither increase nor decrease (at coordinate " +
                 std::to_string(j + 1) + ")");
  axis.origin = p.front();
  axis.extent = p.back() - p.front();
}

// datavalue()/datavector() of Radiance, over our flat layout: a sub-grid is
// an offset into the values, the step along an axis its stride.
class Interpolator {
 public:
  Interpolator(const DataSet& data, std::span<const double> coords, int channel, float* vector_out)
      : data_(data), coords_(coords), channel_(channel), vector_out_(vector_out) {
    strides_.resize(data.axes.size());
    size_t s = static_cast<size_t>(data.channels);
    for (size_t k = data.axes.size(); k-- > 0;) {
      strides_[k] = s;
      s *= static_cast<size_t>(data.axes[k].count);
    }
  }

  double at(size_t axis, size_t base, double coef) const {
    if (-kTiny <= coef && coef <= kTiny) return 0.;  // Radiance skips negligible weights
    const DataAxis& a = data_.axes[axis];
    const double pt = coords_[axis];
    int i = 0;
    double x = 0;
    if (a.points.empty()) {
      x = (pt - a.origin) / a.extent;
      x *= static_cast<double>(a.count - 1);
      i = truncateLikeX86(x);
      if (i < 0)
        i = 0;
      else if (i > a.count - 2)
        i = a.count - 2;
    } else {
      // Bisection from the end the axis starts at, as Radiance's.
      int lower = 0, upper = a.count;
      if (!(a.extent > 0.f)) lower = a.count, upper = 0;
      do {
        i = (lower + upper) >> 1;
        if (pt >= a.points[i])
          lower = i;
        else
          upper = i;
      } while (i != (lower + upper) >> 1);
      if (i > a.count - 2) i = a.count - 2;
      x = i + (pt - a.points[i]) / (a.points[i + 1] - a.points[i]);
    }
    // Linear up to one division beyond the ends, then a harmonic taper.
    double c0 = 0, c1 = 0;
    if (x > i + 2) {
      c0 = 1. / (i - 1 - x);
      c1 = -2. * c0;
    } else if (x < i - 1) {
      c1 = 1. / (x - i);
      c0 = -2. * c1;
    } else {
      c0 = i + 1 - x;
      c1 = x - i;
    }
    c0 *= coef;
    c1 *= coef;
    const size_t stride = strides_[axis];
    const size_t b0 = base + static_cast<size_t>(i) * stride, b1 = b0 + stride;
    const std::vector<float>& v = data_.values;
    const size_t last = data_.axes.size() - 1;
    if (vector_out_ != nullptr && axis + 1 == last) {
      const size_t step = strides_[last];
      const auto n = static_cast<size_t>(data_.axes[last].count);
      if (data_.common_exponent) {
        for (const auto& [c, b] : {std::pair{c0, b0}, std::pair{c1, b1}})
          if (c < -kTiny || c > kTiny)
            for (size_t k = n; k-- > 0;)  // fused, as Radiance's build (-mfma) contracts it
              vector_out_[k] = static_cast<float>(std::fma(c, v[b + k * step + channel_], vector_out_[k]));
        return 0.;
      }
      for (size_t k = n; k-- > 0;)
        vector_out_[k] += c0 * v[b0 + k * step + channel_] + c1 * v[b1 + k * step + channel_];
      return 0.;
    }
    double y0 = 0, y1 = 0;
    if (axis < last) {
      y0 = at(axis + 1, b0, c0);
      y1 = at(axis + 1, b1, c1);
    } else {
      y0 = v[b0 + channel_];
      y1 = v[b1 + channel_];
      y0 *= c0;
      y1 *= c1;
    }
    return y0 + y1;
  }

 private:
  const DataSet& data_;
  std::span<const double> coords_;
  size_t channel_;
  float* vector_out_;
  std::vector<size_t> strides_;
};

void checkQuery(const DataSet& data, size_t coords, size_t needed, int channel) {
  if (data.axes.empty() || coords < needed || channel < 0 || channel >= data.channels)
    throw std::invalid_argument("data set query: " + std::to_string(coords) + " coordinates for " +
                                std::to_string(data.axes.size()) + " dimensions, channel " +
                                std::to_string(channel) + " of " + std::to_string(data.channels));
}

}  // namespace

DataSet readDataFile(std::string_view text, const std::string& file_name) {
  ValueWords words(text, file_name);
  const int dims = words.nextInt("the number of dimensions");
  if (dims <= 0 || dims > kMaxDataDimensions)
    words.fail("bad number of dimensions " + std::to_string(dims) + " (1 to " +
               std::to_string(kMaxDataDimensions) + ")");
  DataSet data;
  data.axes.resize(static_cast<size_t>(dims));
  long total = 1;
  for (int k = 0; k < dims; ++k) {
    DataAxis& axis = data.axes[static_cast<size_t>(k)];
    readAxis(words, k, axis);
    if (axis.count > kMaxDataValues / total)
      words.fail("more than " + std::to_string(kMaxDataValues) + " values");
    total *= axis.count;
  }
  // Each value takes at least two bytes: refuse before allocating for a count
  // the file cannot hold.
  if (static_cast<size_t>(total) > (words.remaining() + 1) / 2)
    words.fail("unexpected end of file: the dimensions announce " + std::to_string(total) + " values");
  data.values.resize(static_cast<size_t>(total));
  for (long n = 0; n < total; ++n)
    data.values[static_cast<size_t>(n)] = static_cast<float>(
        words.nextReal("value " + std::to_string(n + 1) + " of " + std::to_string(total)));
  return data;
}

DataSet readDataFilePath(const std::string& path) {
  ByteInput in = ByteInput::open(path);
  const std::vector<uint8_t> bytes = in.readRest();
  return readDataFile(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

double dataValue(const DataSet& data, std::span<const double> coords, int channel) {
  checkQuery(data, coords.size(), data.axes.size(), channel);
  return Interpolator(data, coords, channel, nullptr).at(0, 0, 1.);
}

DataSet dataVector(const DataSet& data, std::span<const double> coords, int channel) {
  if (data.axes.size() < 2) throw std::invalid_argument("dataVector on a one-dimensional data set");
  checkQuery(data, coords.size(), data.axes.size() - 1, channel);
  DataSet out;
  out.axes.push_back(data.axes.back());
  out.values.assign(static_cast<size_t>(data.axes.back().count), 0.f);
  Interpolator(data, coords, channel, out.values.data()).at(0, 0, 1.);
  return out;
}

}  // namespace rad
