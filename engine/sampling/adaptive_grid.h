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
// and the order in which shared edges are settled is fixed. The corners and
// each phase's squares go to the threads in tiles (tile_order.h) through the
// test's runner, so that a tracer's irradiance cache can fill in an order
// fixed by the grid.
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/sampling/tile_order.h"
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
// share: the first touch of fresh picture-sized buffers can cost more than
// filling them (capict runs five passes). Give a result's `value` back
// (std::move) when done with it to have it reused too.
struct AdaptiveWorkspace {
  rad::LargeBuffer<rad::Color> value;
  rad::LargeBuffer<int> span;
  rad::LargeBuffer<float> noise;
  rad::LargeBuffer<std::uint16_t> run;
};

// The cell function: the value of cell (x, row_from_top). Called concurrently.
using CellFunction = std::function<CellSample(int x, int row)>;

// How adaptiveSample tests a square's corners.
struct AdaptiveTest {
  int spacing = 4;         // cells between the first corners
  double threshold = 0.05; // rpict's -pt
  // Per cell (row 0 at the top), when given: two corners differ only by more
  // than threshold × the smaller of their floors (the four-argument
  // bigDifference).
  const rad::Color* floor = nullptr;
  // k > 0 makes the test noise-aware: two corners must also differ by more
  // than k times the standard deviation of their difference (the cells'
  // CellSample::noise added in quadrature), so that Monte Carlo noise alone
  // does not force sampling.
  double noise_multiplier = 0.0;
  // Per cell, when given: corners in different regions always differ,
  // whatever their values (capict: cells whose first hits lie on different
  // surfaces, where a pass's value may be 0 on both sides of an edge that
  // hides a thin feature between the corners, or its incoming light may
  // jump). And a square whose corners share a region is still split when a
  // cell inside it or on its edges lies in another region: a thin or small
  // object between corners that all miss it (a strip against the sky, a
  // pole in front of a mirror) would otherwise get its neighbours' value.
  // Each row's runs of one region, counted once per grid, make that test
  // cost a look-up per row of the square.
  const std::uint32_t* region = nullptr;
  // Also test the cells on a square's edges that a neighbouring square has
  // already computed against the ends of their edge (classic adaptive
  // sampling looks at the corners only, and fills a square whose corners
  // agree even when its neighbour found a feature on their shared edge).
  // The evidence flows one way: from squares of earlier phases (and earlier
  // sub-squares) to later ones; phase-0 squares see only their corners.
  bool edge_samples = false;
  AdaptiveWorkspace* workspace = nullptr;  // reused storage, when given
  // Runs the tiles of corners and of squares (empty: a plain parallel
  // loop). The renderers pass their tracer's (ComponentTracer::runTasks).
  TaskRunner runner;
};

// Samples a width x height grid. spacing 1 computes every cell (the same
// values as calling `cell` everywhere).
AdaptiveResult adaptiveSample(int width, int height, const CellFunction& cell, const AdaptiveTest& test);

// The plain test (apict): relative threshold only.
inline AdaptiveResult adaptiveSample(int width, int height, int spacing, double threshold, const CellFunction& cell) {
  AdaptiveTest test;
  test.spacing = spacing;
  test.threshold = threshold;
  return adaptiveSample(width, height, cell, test);
}

}  // namespace engine
