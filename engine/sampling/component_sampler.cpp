#include "engine/sampling/component_sampler.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <new>
#include <optional>
#include <type_traits>

#include "engine/sampling/adaptive_grid.h"
#include "engine/sampling/tile_order.h"

namespace engine {

ComponentSamplerOptions defaultComponentSampling() {
  ComponentSamplerOptions o;
  for (int b = 0; b < kBufferCount; ++b) {
    const ComponentInfo& c = componentInfo(bufferComponent(static_cast<BufferId>(b)));
    o.sampling[static_cast<std::size_t>(b)] = {c.default_spacing, c.default_threshold};
  }
  return o;
}

namespace {

constexpr ComponentMask kDirectPass = bufferMask(BufferId::direct);

// A colour in three bfloat16s (float's exponent, 8 bits of mantissa, rounded
// to nearest): a coefficient to within 0.2%, finer than a picture's RGBE
// steps (0.4-0.8%), in 6 bytes instead of 12. Pass 0 keeps one per
// breakable component and cell, and the first touch of their pages (the
// kernel clearing them) is a large part of its cost.
struct PackedColor {
  std::array<std::uint16_t, 3> bits{};

  static PackedColor pack(const rad::Color& c) {
    PackedColor p;
    for (int i = 0; i < 3; ++i) {
      std::uint32_t u;
      std::memcpy(&u, &c.c[i], sizeof u);
      u += 0x7fffu + ((u >> 16) & 1u);  // round half to even
      p.bits[i] = static_cast<std::uint16_t>(u >> 16);
    }
    return p;
  }
  rad::Color unpack() const {
    rad::Color c;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t u = std::uint32_t{bits[i]} << 16;
      std::memcpy(&c.c[i], &u, sizeof u);
    }
    return c;
  }
};

// What pass 0 keeps for every cell: whether the primary ray hit a surface,
// and the coefficients of the breakable components (compositing needs them
// everywhere), with a bit per component that has one (taken before packing,
// so that packing never decides whether a cell has a component). The hits
// themselves are not kept (see firstHit()), nor the radiance of rays that
// escape (see escapedRadiance()).
struct Cell {
  std::array<PackedColor, kBreakableCount> coefficient{};  // kBreakableComponents order
  std::uint8_t present = 0;                  // bit k: coefficient[k] > 0 in some channel
  bool hit = false;

  static_assert(kBreakableCount <= 8, "a presence bit per breakable component");
  bool has(int k) const { return (present >> k) & 1u; }
  rad::Color coef(int k) const { return coefficient[k].unpack(); }
};

// Storage for the cells, constructed by pass 0's threads rather than by one
// thread up front, so that the first touch of their fresh pages (a large
// part of their cost) runs on every core.
class CellArray {
 public:
  explicit CellArray(size_t n) : n_(n), cells_(rad::LargeBufferAllocator<Cell>().allocate(n)) {}
  ~CellArray() { rad::LargeBufferAllocator<Cell>().deallocate(cells_, n_); }
  CellArray(const CellArray&) = delete;
  CellArray& operator=(const CellArray&) = delete;
  Cell& construct(size_t i) { return *::new (static_cast<void*>(cells_ + i)) Cell(); }
  const Cell& operator[](size_t i) const { return cells_[i]; }

 private:
  static_assert(std::is_trivially_destructible_v<Cell>, "cells are freed without destructor calls");
  size_t n_;
  Cell* cells_;
};

// The primary-ray structure: the first hit of a cell (point, normal,
// material, incoming direction and sampler state), made when a pass needs it
// by tracing the cell's primary ray again, which gives exactly pass 0's hit.
// Re-tracing one primary ray costs less than keeping the hits, whose fresh
// pages (over a hundred bytes a cell) cost more to touch than the ray.
PrimaryHit firstHit(const ComponentTracer& tracer, const ImageSetup& image, int x, int row) {
  Sampler sampler = cellSampler(image, x, row);
  const auto ray = cellRay(image, x, row, sampler);
  return *tracer.tracePrimary(*ray, sampler);
}

// The radiance of a cell whose primary ray hit nothing (sky, sources), with
// pass 0's random numbers (tracePrimary() takes its sampler by copy, so the
// stream after cellRay() is the one pass 0 went on with).
rad::Color escapedRadiance(const ComponentTracer& tracer, const ImageSetup& image, int x, int row) {
  Sampler sampler = cellSampler(image, x, row);
  const auto ray = cellRay(image, x, row, sampler);
  return ray ? tracer.traceComponents(*ray, sampler).total() : rad::Color{};
}

bool anyPositive(const rad::Color& c) { return c[0] > 0.f || c[1] > 0.f || c[2] > 0.f; }

rad::Color divideChannels(const rad::Color& a, const rad::Color& b) {
  rad::Color r;
  for (int i = 0; i < 3; ++i) r[i] = b[i] > 0.f ? a[i] / b[i] : 0.f;
  return r;
}

rad::Color multiplyChannels(const rad::Color& a, const rad::Color& b) {
  return rad::Color(a[0] * b[0], a[1] * b[1], a[2] * b[2]);
}

}  // namespace

ComponentBuffers sampleComponents(const ComponentTracer& tracer, const ImageSetup& image,
                                  const ComponentSamplerOptions& options) {
  const int w = image.xres, h = image.yres;
  const size_t n = static_cast<size_t>(w) * h;
  CellArray cells(n);
  // Per cell: 1 + the object of the first hit (0: none), for the tests'
  // regions (see the direct pass).
  rad::LargeBuffer<std::uint32_t> surface(n);
  rad::LargeBuffer<std::uint32_t> region(n);

  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const Clock::time_point start = Clock::now();
  // The passes' tiles go through the tracer, whose irradiance cache then
  // fills in an order fixed by the grid (tile_order.h).
  const TaskRunner runner = [&tracer](std::size_t count, const std::function<void(std::size_t)>& task) {
    tracer.runTasks(count, task);
  };
  // Pass 0: the coefficients of every cell.
  tbb::parallel_for(0, h, [&](int row) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(row) * w + x;
      Cell& c = cells.construct(i);
      Sampler sampler = cellSampler(image, x, row);
      const auto ray = cellRay(image, x, row, sampler);
      if (!ray) continue;
      const auto primary = tracer.tracePrimary(*ray, sampler);
      c.hit = primary.has_value();
      if (c.hit) {
        const auto coefficient = tracer.shadeComponents(*primary, 0).coefficient;
        for (int k = 0; k < kBreakableCount; ++k) {
          const rad::Color& coef = coefficient[index(kBreakableComponents[k])];
          c.coefficient[k] = PackedColor::pack(coef);
          if (anyPositive(coef)) c.present |= static_cast<std::uint8_t>(1u << k);
        }
        surface[i] = static_cast<std::uint32_t>(primary->hit.object + 1);
        if (c.present) region[i] = surface[i];
      }
    }
  });

  ComponentBuffers out;
  out.width = w, out.height = h;
  out.pass_seconds[0] = since(start);
  Clock::time_point pass_start = Clock::now();

  // The grid's buffers, shared by the passes (fresh pages cost a clearing each).
  AdaptiveWorkspace workspace;

  // Pass 1: the direct pass, sampled on its radiance. Corners whose first
  // hits lie on different surfaces, where a breakable component is
  // involved, count as different whatever their values: the direct light is
  // often 0 on both sides of such an edge (a shadowed floor against a dark
  // gap), and a lit sliver between the corners would be lost, where apict
  // sees the edge in the breakable part of its total. A square with another
  // surface inside it splits too (AdaptiveTest::region). Without breakable
  // components the test is apict's.
  {
    const BufferSampling& s = options.sampling[index(BufferId::direct)];
    const bool any_breakable = std::any_of(region.begin(), region.end(), [](std::uint32_t r) { return r != 0; });
    AdaptiveTest test;
    test.spacing = s.spacing;
    test.threshold = s.threshold;
    test.noise_multiplier = options.noise_multiplier;
    if (any_breakable) {
      test.region = region.data();
      test.edge_samples = true;
    }
    test.workspace = &workspace;
    test.runner = runner;
    AdaptiveResult r = adaptiveSample(w, h, [&](int x, int row) -> CellSample {
      const Cell& c = cells[static_cast<size_t>(row) * w + x];
      if (!c.hit) return escapedRadiance(tracer, image, x, row);
      const ComponentSample comp = tracer.shadeComponents(firstHit(tracer, image, x, row), kDirectPass);
      rad::Color sum;
      double variance = 0.0;
      for (const ComponentInfo& info : kComponentTable) {
        if (!(kDirectPass & componentBit(info.id))) continue;
        sum += comp.radiance.radiance[index(info.id)];
        variance += comp.variance[index(info.id)];
      }
      return {sum, static_cast<float>(std::sqrt(variance))};
    }, test);
    const std::size_t b = index(BufferId::direct);
    out.samples[b] = r.sampleCount();
    out.radiance[b] = std::move(r.value);
    out.sampled[b] = std::move(r.sampled);
  }
  // The composite, summed in the tracer's component order (see
  // Components::total()) as each buffer is made.
  out.composite = out.radiance[index(BufferId::direct)];
  out.pass_seconds[1 + index(BufferId::direct)] = since(pass_start);

  // Pass 2: each breakable component on its incoming light. The scratch
  // buffers are made once: fresh pages cost the kernel a clearing each.
  rad::LargeBuffer<rad::Color> floor(n);
  for (int k = 0; k < kBreakableCount; ++k) {
    const ComponentId comp = kBreakableComponents[k];
    const std::size_t b = index(componentInfo(comp).buffer);
    pass_start = Clock::now();
    if (options.keep_buffers) out.radiance[b].assign(n, rad::Color{});
    out.sampled[b].assign(n, 0);
    if (options.keep_light) out.light[b].assign(n, rad::Color{});
    // A component no cell's material has costs nothing.
    bool present = false;
    for (size_t i = 0; i < n && !present; ++i) {
      present = cells[i].has(k);
    }
    if (!present) continue;

    // Differences count relative to the pixel, as apict's -pt judges the
    // total: a component's corners are refined when their difference is a
    // visible share of the larger of the component and the direct pass. In
    // the incoming-light units of this pass, that floor is direct / coefficient.
    const rad::LargeBuffer<rad::Color>& direct = out.radiance[index(BufferId::direct)];
    // Incoming light is smooth across a surface but not across the edge
    // between two (a gap between books shows the shelf deep behind them):
    // corners on different surfaces that have the component differ, and a
    // square splits where a cell inside it lies on another surface or has
    // the component its corners lack (a strip between corners on the sky or
    // a mirror, which would get their 0).
    tbb::parallel_for(size_t{0}, n, [&](size_t i) {
      floor[i] = divideChannels(direct[i], cells[i].coef(k));
      region[i] = cells[i].has(k) ? surface[i] : 0;
    });
    const BufferSampling& s = options.sampling[b];
    AdaptiveTest test;
    test.spacing = s.spacing;
    test.threshold = s.threshold;
    test.floor = floor.data();
    test.region = region.data();
    test.noise_multiplier = options.noise_multiplier;
    test.edge_samples = true;
    test.workspace = &workspace;
    test.runner = runner;
    AdaptiveResult r = adaptiveSample(w, h, [&](int x, int row) -> CellSample {
      const size_t i = static_cast<size_t>(row) * w + x;
      const Cell& c = cells[i];
      if (!c.has(k)) return rad::Color{};
      const rad::Color coef = c.coef(k);
      const ComponentSample sample = tracer.shadeComponents(firstHit(tracer, image, x, row), componentBit(comp));
      const rad::Color& radiance = sample.radiance.radiance[index(comp)];
      // A traced cell's radiance goes into the picture as traced (each cell
      // is traced at most once a pass, so each still gets one sum a pass, in
      // the tracer's component order).
      if (options.keep_buffers) out.radiance[b][i] = radiance;
      out.composite[i] += radiance;
      // The noise in the same incoming-light units as the value.
      const double coef_brightness = rad::brightness(coef);
      const double sd = coef_brightness > 0 ? std::sqrt(sample.variance[index(comp)]) / coef_brightness : 0.0;
      return {divideChannels(radiance, coef), static_cast<float>(sd)};
    }, test);
    tbb::parallel_for(size_t{0}, n, [&](size_t i) {
      if (options.keep_light && cells[i].has(k)) out.light[b][i] = r.value[i];
      if (r.sampled[i] || !cells[i].has(k)) return;
      const rad::Color v = multiplyChannels(r.value[i], cells[i].coef(k));
      if (options.keep_buffers) out.radiance[b][i] = v;
      out.composite[i] += v;
    });
    out.samples[b] = r.sampleCount();
    out.sampled[b] = std::move(r.sampled);
    workspace.value = std::move(r.value);
    out.pass_seconds[1 + b] = since(pass_start);
  }

  return out;
}

}  // namespace engine
