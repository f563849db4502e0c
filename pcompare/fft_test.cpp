#include "pcompare/fft.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pcompare {
namespace {

std::vector<Complex> naiveDft(const std::vector<Complex>& x) {
  const size_t n = x.size();
  std::vector<Complex> out(n);
  for (size_t k = 0; k < n; ++k) {
    std::complex<double> s = 0;
    for (size_t j = 0; j < n; ++j)
      s += std::complex<double>(x[j]) * std::polar(1.0, -2 * std::numbers::pi * double(j * k % n) / double(n));
    out[k] = Complex(s);
  }
  return out;
}

std::vector<Complex> testSignal(int n) {
  std::vector<Complex> x(n);
  for (int i = 0; i < n; ++i) x[i] = Complex(std::sin(0.7f * i) + 0.1f * i, std::cos(1.3f * i * i));
  return x;
}

TEST(Fft, MatchesNaiveDftForMixedRadices) {
  for (int n : {1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 30, 49, 60, 64, 100, 121}) {
    const std::vector<Complex> x = testSignal(n), expected = naiveDft(x);
    std::vector<Complex> y = x, scratch;
    Fft(n).forward(y.data(), scratch);
    for (int k = 0; k < n; ++k) EXPECT_NEAR(std::abs(y[k] - expected[k]), 0.0, 2e-4 * n) << "n=" << n << " k=" << k;
    Fft(n).inverse(y.data(), scratch);
    for (int k = 0; k < n; ++k) EXPECT_NEAR(std::abs(y[k] / float(n) - x[k]), 0.0, 1e-4) << "n=" << n;
  }
}

TEST(Fft, TwoDimensionalRoundTrip) {
  const int w = 36, h = 20;
  std::vector<Complex> data(w * h);
  for (int i = 0; i < w * h; ++i) data[i] = Complex(std::sin(0.1f * i), 0.5f * std::cos(0.37f * i));
  const std::vector<Complex> original = data;
  const Fft2d fft(w, h);
  fft.forward(data);
  // The DC term is the sum of the samples.
  Complex sum = 0;
  for (const Complex& v : original) sum += v;
  EXPECT_NEAR(std::abs(data[0] - sum), 0.0, 1e-3);
  fft.inverse(data);
  for (int i = 0; i < w * h; ++i) EXPECT_NEAR(std::abs(data[i] - original[i]), 0.0, 1e-5);
}

TEST(Fft, FiveSmoothSizes) {
  EXPECT_EQ(nextFiveSmooth(1), 1);
  EXPECT_EQ(nextFiveSmooth(7), 8);
  EXPECT_EQ(nextFiveSmooth(576), 576);
  EXPECT_EQ(nextFiveSmooth(577), 600);
  EXPECT_EQ(nextFiveSmooth(1025), 1080);
}

}  // namespace
}  // namespace pcompare
