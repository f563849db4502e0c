#pragma once
// A small mixed-radix FFT (radices 4, 2, 3, 5 and any other prime by direct
// sums), enough for the cortex transform. No FFT library is installed on the
// project's machines and the VDP needs only a few dozen 2-D transforms of
// picture-sized arrays, which this does in well under a second; pictures are
// padded to a 5-smooth size so the slow generic radix is never hit there.
#include <complex>
#include <vector>

namespace pcompare {

using Complex = std::complex<float>;

// The smallest n' >= n whose only prime factors are 2, 3 and 5.
int nextFiveSmooth(int n);

class Fft {
 public:
  explicit Fft(int n);
  int size() const { return n_; }
  // In place, unnormalised: forward uses exp(-2 pi i jk/n), inverse exp(+...).
  // `scratch` is resized as needed (kept by the caller so loops do not allocate).
  void forward(Complex* data, std::vector<Complex>& scratch) const;
  void inverse(Complex* data, std::vector<Complex>& scratch) const;

 private:
  void recurse(const Complex* in, Complex* out, int n, int stride, size_t level) const;
  int n_;
  std::vector<int> radices_;
  std::vector<Complex> roots_;  // exp(-2 pi i k / n_), k = 0..n_-1
};

// 2-D transform of a width x height array stored row by row. Rows and columns
// are transformed in parallel (TBB); each row or column is independent, so the
// result does not depend on the number of threads.
class Fft2d {
 public:
  Fft2d(int width, int height) : width_(width), height_(height), rows_(width), cols_(height) {}
  int width() const { return width_; }
  int height() const { return height_; }
  void forward(std::vector<Complex>& data) const { transform(data, false); }
  // Normalised: inverse(forward(x)) == x.
  void inverse(std::vector<Complex>& data) const { transform(data, true); }

 private:
  void transform(std::vector<Complex>& data, bool inverse) const;
  int width_, height_;
  Fft rows_, cols_;
};

}  // namespace pcompare
