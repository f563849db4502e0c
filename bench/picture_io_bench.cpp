// Read and write throughput of a 4096x4096 Radiance picture (new-style RLE),
// through the same calls the programs use.
#include <benchmark/benchmark.h>

#include <cmath>

#include "rad/picture.h"

namespace {

rad::Picture makePicture(int n) {
  rad::Picture p;
  p.width = p.height = n;
  p.pixels.resize(static_cast<size_t>(n) * n);
  // A rendering-like mix: smooth gradients, flat areas and noise.
  uint32_t state = 1;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      state = state * 1664525u + 1013904223u;
      const float noise = (state >> 8) * (1.f / 16777216.f);
      const float base = (x < n / 3) ? 0.2f : 0.05f + 0.5f * std::sin(x * 0.01f) * std::sin(y * 0.013f);
      p.at(x, y) = rad::Color{std::fabs(base) + 0.05f * noise, std::fabs(base) * 0.8f, 0.1f + noise * 0.01f};
    }
  return p;
}

const rad::Header kHeader{{"#?RADIANCE", "FORMAT=32-bit_rle_rgbe"}};

void BM_Write4096(benchmark::State& state) {
  const rad::Picture pic = makePicture(4096);
  size_t bytes = 0;
  for (auto _ : state) {
    auto out = rad::encodePicture(pic, kHeader);
    bytes = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * 4096 * 4096);
  state.counters["MB_out"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_Write4096)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_Read4096(benchmark::State& state) {
  const auto bytes = rad::encodePicture(makePicture(4096), kHeader);
  for (auto _ : state) {
    rad::ByteInput in(bytes, "mem");
    rad::Picture p = rad::readPicture(in);
    benchmark::DoNotOptimize(p.pixels.data());
  }
  state.SetItemsProcessed(state.iterations() * 4096 * 4096);
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(bytes.size()));
}
BENCHMARK(BM_Read4096)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
