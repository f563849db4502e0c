#pragma once
// Classic adaptive sampling over a grid of cells (the paper's §2.1, apict):
// trace the corners of squares `spacing` cells apart; where a square's corners
// differ by more than the threshold, split it into four and recurse down to
// single cells; elsewhere fill its cells by bilinear interpolation of the
// corners. capict runs the same sampler once per component buffer.
//
// Deterministic whatever the thread count: the cell function must depend on
// the cell alone, and squares are processed in four phases (by the parity of
// their column and row) so that no two squares running at once share a cell,
// and the order in which shared edges are settled is fixed.
#include <cstdint>
#include <functional>
#include <vector>

#include "rad/color.h"
#include "rad/large_buffer.h"

namespace engine {

// Radiance's bigdiff: true when some channel differs by more than `threshold`
// relative to the other value (c0 - c1 > t c1 or c1 - c0 > t c0).
bool bigDifference(const rad::Color& a, const rad::Color& b, double threshold);

// The same with a floor under the reference: a channel differs only by more
// than threshold × max(min(a, b), floor). capict passes the share of the
// pixel that a component's difference must reach to be worth sampling.
bool bigDifference(const rad::Color& a, const rad::Color& b, double threshold, const rad::Color& floor);

// The same with an absolute allowance added: a channel differs only by more
// than threshold × max(min(a, b), floor) + allowance (capict's noise test).
bool bigDifference(const rad::Color& a, const rad::Color& b, double threshold, const rad::Color& floor,
                   double allowance);

struct AdaptiveResult {
  int width = 0, height = 0;
  rad::LargeBuffer<rad::Color> value;  // row 0 at the top
  // 1 where the cell was computed by the cell function, 0 where interpolated.
  std::vector<std::uint8_t> sampled;
  std::size_t sampleCount() const;
};

// What the cell function gives: the cell's value and, optionally, the
// standard deviation of its Monte Carlo noise (in brightness units).
struct CellSample {
  CellSample(const rad::Color& v, float noise_sd = 0.f) : value(v), noise(noise_sd) {}  // NOLINT: implicit on purpose
  rad::Color value;
  float noise = 0.f;
};

// Working storage that successive passes over grids of the same size can
// share: on a VM the first touch of fresh picture-sized buffers costs more
// than filling them (capict runs five passes). Give a result's `value` back
// (std::move) when done with it to have it reused too.
struct AdaptiveWorkspace {
  rad::LargeBuffer<rad::Color> value;
  rad::LargeBuffer<int> span;
  rad::LargeBuffer<float> noise;
};

// The cell function: the value of cell (x, row_from_top). Called concurrently.
using CellFunction = std::function<CellSample(int x, int row)>;

// Samples a width x height grid. spacing 1 computes every cell (the same
// values as calling `cell` everywhere). threshold is rpict's -pt. `floor`,
// when given, holds one colour per cell (row 0 at the top): two corners
// differ only by more than threshold × the smaller of their floors (see the
// four-argument bigDifference). `noise_multiplier` k > 0 makes the test
// noise-aware: two corners must also differ by more than k times the
// standard deviation of their difference (the cells' noise added in
// quadrature), so that Monte Carlo noise alone does not force sampling.
AdaptiveResult adaptiveSample(int width, int height, int spacing, double threshold,
                              const CellFunction& cell, const rad::Color* floor = nullptr,
                              double noise_multiplier = 0.0, AdaptiveWorkspace* workspace = nullptr);

}  // namespace engine
