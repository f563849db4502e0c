#include "engine/sampling/adaptive_grid.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace engine {

bool bigDifference(const rad::Color& a, const rad::Color& b, double threshold) {
  for (int i = 0; i < 3; ++i) {
    if (a[i] - b[i] > threshold * b[i]) return true;
    if (b[i] - a[i] > threshold * a[i]) return true;
  }
  return false;
}

bool bigDifference(const rad::Color& a, const rad::Color& b, double threshold, const rad::Color& floor) {
  for (int i = 0; i < 3; ++i) {
    const double reference = std::max(std::min(a[i], b[i]), floor[i]);
    if (std::abs(double(a[i]) - b[i]) > threshold * reference) return true;
  }
  return false;
}

bool bigDifference(const rad::Color& a, const rad::Color& b, double threshold, const rad::Color& floor,
                   double allowance) {
  for (int i = 0; i < 3; ++i) {
    const double reference = std::max(std::min(a[i], b[i]), floor[i]);
    if (std::abs(double(a[i]) - b[i]) > threshold * reference + allowance) return true;
  }
  return false;
}

std::size_t AdaptiveResult::sampleCount() const {
  return static_cast<std::size_t>(std::count(sampled.begin(), sampled.end(), std::uint8_t{1}));
}

namespace {

// Per-cell bookkeeping while sampling: the value, and the span of the square
// edge it was interpolated over (0 = computed). A finer span wins, so a coarse
// square never overwrites what a subdivided neighbour settled on a shared edge.
class Grid {
 public:
  Grid(int w, int h, const CellFunction& cell, const AdaptiveTest& test, AdaptiveWorkspace& ws)
      : w_(w), h_(h), cell_(cell), floor_(test.floor), region_(test.region), noise_multiplier_(test.noise_multiplier),
        noisy_(test.noise_multiplier > 0), edge_samples_(test.edge_samples), value_(std::move(ws.value)), span_(ws.span), noise_(ws.noise),
        run_(ws.run) {
    const size_t n = static_cast<size_t>(w) * h;
    value_.assign(n, rad::Color{});
    span_.assign(n, std::numeric_limits<int>::max());
    if (noisy_) noise_.assign(n, 0.f);
    if (region_) {
      // run_[i]: how many cells to the right of cell i, in its row, share
      // its region (capped: a longer run only means a split too many).
      run_.resize(n);
      tbb::parallel_for(0, h, [&](int y) {
        const size_t row = static_cast<size_t>(y) * w;
        run_[row + w - 1] = 0;
        for (int x = w - 2; x >= 0; --x) {
          const size_t i = row + x;
          run_[i] = region_[i + 1] == region_[i] ? static_cast<std::uint16_t>(std::min(run_[i + 1] + 1, kMaxRun)) : 0;
        }
      });
    }
  }

  const rad::Color& sample(int x, int y) {
    const size_t i = index(x, y);
    if (span_[i] != 0) {
      const CellSample s = cell_(x, y);
      value_[i] = s.value;
      if (noisy_) noise_[i] = s.noise;
      span_[i] = 0;
    }
    return value_[i];
  }

  void interpolate(int x, int y, int span, const rad::Color& c) {
    const size_t i = index(x, y);
    if (span < span_[i]) {
      value_[i] = c;
      span_[i] = span;
    }
  }

  // Square with corners (x0, y0) and (x1, y1), inclusive, already sampled.
  void square(int x0, int y0, int x1, int y1, double threshold) {
    const rad::Color c00 = value_[index(x0, y0)], c10 = value_[index(x1, y0)];
    const rad::Color c01 = value_[index(x0, y1)], c11 = value_[index(x1, y1)];
    const int dx = x1 - x0, dy = y1 - y0;
    if (dx <= 1 && dy <= 1) return;  // every cell is a corner
    const size_t i00 = index(x0, y0), i10 = index(x1, y0), i01 = index(x0, y1), i11 = index(x1, y1);
    auto differs = [&](const rad::Color& a, size_t ia, const rad::Color& b, size_t ib) {
      if (region_ && region_[ia] != region_[ib]) return true;
      double allowance = 0.0;
      if (noisy_) {
        const double na = noise_[ia], nb = noise_[ib];
        allowance = noise_multiplier_ * std::sqrt(na * na + nb * nb);
      }
      if (!floor_ && allowance == 0.0) return bigDifference(a, b, threshold);
      rad::Color f;
      if (floor_) {
        const rad::Color& fa = floor_[ia];
        const rad::Color& fb = floor_[ib];
        f = rad::Color(std::min(fa[0], fb[0]), std::min(fa[1], fb[1]), std::min(fa[2], fb[2]));
      }
      if (allowance == 0.0) return bigDifference(a, b, threshold, f);
      return bigDifference(a, b, threshold, f, allowance);
    };
    bool differ = differs(c00, i00, c10, i10) || differs(c00, i00, c01, i01) || differs(c00, i00, c11, i11) ||
                  differs(c10, i10, c01, i01) || differs(c10, i10, c11, i11) || differs(c01, i01, c11, i11);
    // Corners that agree share one region (else they differ): every row of
    // the square must start in it and stay in it.
    if (!differ && region_) {
      const std::uint32_t r = region_[i00];
      for (int y = y0; y <= y1 && !differ; ++y) {
        const size_t i = index(x0, y);
        differ = region_[i] != r || run_[i] < dx;
      }
    }
    if (!differ && edge_samples_) {
      // Cells on the edges that a neighbouring square has already computed
      // are free evidence: one that differs from the ends of its edge means
      // the corners missed something.
      auto edge = [&](int xa, int ya, int xb, int yb, const rad::Color& ca, size_t ia, const rad::Color& cb,
                      size_t ib) {
        const int steps = std::max(std::abs(xb - xa), std::abs(yb - ya));
        for (int k = 1; k < steps; ++k) {
          const int x = xa + (xb - xa) * k / steps, y = ya + (yb - ya) * k / steps;
          const size_t i = index(x, y);
          if (span_[i] != 0) continue;
          if (differs(value_[i], i, ca, ia) || differs(value_[i], i, cb, ib)) return true;
        }
        return false;
      };
      differ = edge(x0, y0, x1, y0, c00, i00, c10, i10) || edge(x0, y1, x1, y1, c01, i01, c11, i11) ||
               edge(x0, y0, x0, y1, c00, i00, c01, i01) || edge(x1, y0, x1, y1, c10, i10, c11, i11);
    }
    if (differ) {
      const int xm = x0 + dx / 2, ym = y0 + dy / 2;
      for (int y : {y0, ym, y1})
        for (int x : {x0, xm, x1}) sample(x, y);
      const int xs[3] = {x0, xm, x1}, ys[3] = {y0, ym, y1};
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          if (xs[i + 1] > xs[i] || ys[j + 1] > ys[j]) square(xs[i], ys[j], xs[i + 1], ys[j + 1], threshold);
      return;
    }
    const int span = std::max(dx, dy);
    for (int y = y0; y <= y1; ++y) {
      const float fy = dy > 0 ? static_cast<float>(y - y0) / dy : 0.f;
      for (int x = x0; x <= x1; ++x) {
        const float fx = dx > 0 ? static_cast<float>(x - x0) / dx : 0.f;
        rad::Color c = c00 * ((1 - fx) * (1 - fy)) + c10 * (fx * (1 - fy)) + c01 * ((1 - fx) * fy) +
                       c11 * (fx * fy);
        interpolate(x, y, span, c);
      }
    }
  }

  AdaptiveResult release() {
    AdaptiveResult r;
    r.width = w_, r.height = h_;
    r.value = std::move(value_);
    r.sampled.resize(span_.size());
    for (size_t i = 0; i < span_.size(); ++i) r.sampled[i] = span_[i] == 0;
    return r;
  }

 private:
  size_t index(int x, int y) const { return static_cast<size_t>(y) * w_ + x; }
  int w_, h_;
  const CellFunction& cell_;
  const rad::Color* floor_;
  const std::uint32_t* region_;
  double noise_multiplier_;
  bool noisy_;                          // the test is noise-aware
  bool edge_samples_;
  rad::LargeBuffer<rad::Color> value_;  // taken from the workspace, handed to the result
  rad::LargeBuffer<int>& span_;
  rad::LargeBuffer<float>& noise_;  // per cell, when noisy_
  static constexpr int kMaxRun = std::numeric_limits<std::uint16_t>::max();
  rad::LargeBuffer<std::uint16_t>& run_;  // per cell, when region_ (see the constructor)
};

}  // namespace

AdaptiveResult adaptiveSample(int width, int height, const CellFunction& cell, const AdaptiveTest& test) {
  AdaptiveWorkspace own;
  Grid grid(width, height, cell, test, test.workspace ? *test.workspace : own);
  const int spacing = test.spacing;
  const double threshold = test.threshold;
  const int step = std::max(1, spacing);
  // Corner positions: every `step` cells, and the last row/column.
  std::vector<int> xs, ys;
  for (int x = 0; x < width; x += step) xs.push_back(x);
  if (xs.back() != width - 1) xs.push_back(width - 1);
  for (int y = 0; y < height; y += step) ys.push_back(y);
  if (ys.back() != height - 1) ys.push_back(height - 1);

  // The corners first, in tiles of about kTileCells cells a side, by bands
  // as tpict's cells (with spacing 1 the same tiles: the same cache fill).
  forEachInBands(test.runner, static_cast<int>(xs.size()), static_cast<int>(ys.size()), std::max(1, kTileCells / step),
                 [&](int i, int j) { grid.sample(xs[i], ys[j]); });
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1;
  if (nx == 0 || ny == 0) {
    // A single row or column of corners: treat it as squares of zero height.
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i < nx; ++i) grid.square(xs[i], ys[j], xs[i + 1], ys[j], threshold);
    for (int i = 0; i <= nx; ++i)
      for (int j = 0; j < ny; ++j) grid.square(xs[i], ys[j], xs[i], ys[j + 1], threshold);
    return grid.release();
  }
  // Squares in four phases by (column, row) parity: squares of one phase
  // share no cells, so they run in parallel without races.
  for (int phase = 0; phase < 4; ++phase) {
    const int pi = phase & 1, pj = phase >> 1;
    const int rows = (ny - pj + 1) / 2, cols = (nx - pi + 1) / 2;
    if (rows <= 0 || cols <= 0) continue;
    // Tiles of this phase's squares, about kTileCells cells a side.
    forEachInTiles(test.runner, cols, 0, rows, std::max(1, kTileCells / (2 * step)), [&](int ci, int rj) {
      const int i = pi + 2 * ci, j = pj + 2 * rj;
      grid.square(xs[i], ys[j], xs[i + 1], ys[j + 1], threshold);
    });
  }
  return grid.release();
}

}  // namespace engine
