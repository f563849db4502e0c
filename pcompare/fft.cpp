#include "pcompare/fft.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pcompare {
namespace {

// Written out because std::complex's operator* checks for NaN/inf (a libgcc
// call per product without -ffast-math), which would triple the FFT's time.
inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

}  // namespace

int nextFiveSmooth(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int r = m;
    for (int p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

Fft::Fft(int n) : n_(n) {
  if (n < 1) throw std::invalid_argument("FFT size must be positive");
  int r = n;
  while (r % 4 == 0) radices_.push_back(4), r /= 4;
  for (int p = 2; r > 1; ++p)
    while (r % p == 0) radices_.push_back(p), r /= p;
  roots_.resize(n);
  for (int k = 0; k < n; ++k) {
    const double a = -2.0 * std::numbers::pi * k / n;
    roots_[k] = Complex(float(std::cos(a)), float(std::sin(a)));
  }
}

// Decimation in time: `out` (contiguous, n values) receives the DFT of the n
// values in[0], in[stride], ... Each of the p sub-sequences in[q*stride + j*p*stride]
// is transformed into out[q*m ...], then combined with radix-p butterflies.
void Fft::recurse(const Complex* in, Complex* out, int n, int stride, size_t level) const {
  if (n == 1) {
    out[0] = in[0];
    return;
  }
  const int p = radices_[level], m = n / p;
  for (int q = 0; q < p; ++q) recurse(in + q * stride, out + q * m, m, stride * p, level + 1);
  const int root_step = n_ / n;  // roots_ index of exp(-2 pi i / n)
  if (p == 2) {
    for (int k = 0; k < m; ++k) {
      const Complex a = out[k], b = mul(out[k + m], roots_[k * root_step]);
      out[k] = a + b, out[k + m] = a - b;
    }
  } else if (p == 4) {
    for (int k = 0; k < m; ++k) {
      const Complex a0 = out[k];
      const Complex a1 = mul(out[k + m], roots_[k * root_step]);
      const Complex a2 = mul(out[k + 2 * m], roots_[2 * k * root_step]);
      const Complex a3 = mul(out[k + 3 * m], roots_[3 * k * root_step]);
      const Complex s02 = a0 + a2, d02 = a0 - a2, s13 = a1 + a3, d13 = a1 - a3;
      const Complex d13_mi(d13.imag(), -d13.real());  // -i * d13
      out[k] = s02 + s13, out[k + m] = d02 + d13_mi;
      out[k + 2 * m] = s02 - s13, out[k + 3 * m] = d02 - d13_mi;
    }
  } else if (p == 3) {
    constexpr float kSin60 = 0.86602540378f;  // forward: W3 = -1/2 - i sin 60
    for (int k = 0; k < m; ++k) {
      const Complex a0 = out[k];
      const Complex a1 = mul(out[k + m], roots_[k * root_step]);
      const Complex a2 = mul(out[k + 2 * m], roots_[2 * k * root_step]);
      const Complex s = a1 + a2, d = a1 - a2;
      const Complex base = a0 - 0.5f * s, rot(kSin60 * d.imag(), -kSin60 * d.real());  // -i sin60 d
      out[k] = a0 + s, out[k + m] = base + rot, out[k + 2 * m] = base - rot;
    }
  } else {
    // Radices other than 2 and 4 are small primes in practice (3, 5).
    Complex t_small[16];
    std::vector<Complex> t_large(p > 16 ? p : 0);
    Complex* t = p > 16 ? t_large.data() : t_small;
    const int p_step = n_ / p;  // roots_ index of exp(-2 pi i / p)
    for (int k = 0; k < m; ++k) {
      for (int q = 0; q < p; ++q) t[q] = mul(out[k + q * m], roots_[(q * k * root_step) % n_]);
      for (int j = 0; j < p; ++j) {
        Complex s = t[0];
        for (int q = 1; q < p; ++q) s += mul(t[q], roots_[((q * j) % p) * p_step]);
        out[k + j * m] = s;
      }
    }
  }
}

void Fft::forward(Complex* data, std::vector<Complex>& scratch) const {
  scratch.assign(data, data + n_);
  recurse(scratch.data(), data, n_, 1, 0);
}

void Fft::inverse(Complex* data, std::vector<Complex>& scratch) const {
  // conj(F(conj(x))) is the inverse transform without its 1/n.
  for (int i = 0; i < n_; ++i) data[i] = std::conj(data[i]);
  forward(data, scratch);
  for (int i = 0; i < n_; ++i) data[i] = std::conj(data[i]);
}

void Fft2d::transform(std::vector<Complex>& data, bool inverse) const {
  if (data.size() != size_t(width_) * height_) throw std::invalid_argument("FFT array size mismatch");
  tbb::parallel_for(tbb::blocked_range<int>(0, height_, 16), [&](const tbb::blocked_range<int>& r) {
    std::vector<Complex> scratch;
    for (int y = r.begin(); y < r.end(); ++y) {
      Complex* row = data.data() + size_t(y) * width_;
      inverse ? rows_.inverse(row, scratch) : rows_.forward(row, scratch);
    }
  });
  // Columns are gathered into a contiguous buffer a few at a time, which keeps
  // the strided reads cache-friendly.
  constexpr int kBlock = 8;
  tbb::parallel_for(tbb::blocked_range<int>(0, (width_ + kBlock - 1) / kBlock, 4),
                    [&](const tbb::blocked_range<int>& r) {
                      std::vector<Complex> scratch, col(size_t(height_) * kBlock);
                      for (int b = r.begin(); b < r.end(); ++b) {
                        const int x0 = b * kBlock, nx = std::min(kBlock, width_ - x0);
                        for (int y = 0; y < height_; ++y)
                          for (int i = 0; i < nx; ++i)
                            col[size_t(i) * height_ + y] = data[size_t(y) * width_ + x0 + i];
                        for (int i = 0; i < nx; ++i) {
                          Complex* c = col.data() + size_t(i) * height_;
                          inverse ? cols_.inverse(c, scratch) : cols_.forward(c, scratch);
                        }
                        for (int y = 0; y < height_; ++y)
                          for (int i = 0; i < nx; ++i)
                            data[size_t(y) * width_ + x0 + i] = col[size_t(i) * height_ + y];
                      }
                    });
  if (inverse) {
    const float scale = 1.0f / (float(width_) * float(height_));
    for (Complex& v : data) v *= scale;
  }
}

}  // namespace pcompare
