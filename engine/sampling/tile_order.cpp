#include "engine/sampling/tile_order.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace engine {

int spreadColumn(int c, int tiles_x) {
  // Columns r, r + kTileSpread, r + 2 kTileSpread, ... for r = 0, 1, ...
  for (int r = 0; r < kTileSpread; ++r) {
    const int in_group = (tiles_x - r + kTileSpread - 1) / kTileSpread;
    if (c < in_group) return r + kTileSpread * c;
    c -= in_group;
  }
  return c;  // not reached for c < tiles_x
}

void forEachInTiles(const TaskRunner& run, int nx, int j_begin, int j_end, int tile,
                    const std::function<void(int i, int j)>& visit) {
  if (nx <= 0 || j_end <= j_begin) return;
  tile = std::max(1, tile);
  const int tiles_x = (nx + tile - 1) / tile, tiles_y = (j_end - j_begin + tile - 1) / tile;
  const auto task = [&](std::size_t k) {
    const int tx = spreadColumn(static_cast<int>(k % tiles_x), tiles_x), ty = static_cast<int>(k / tiles_x);
    const int i0 = tx * tile, j0 = j_begin + ty * tile;
    const int i1 = std::min(nx, i0 + tile), j1 = std::min(j_end, j0 + tile);
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) visit(i, j);
  };
  const std::size_t count = static_cast<std::size_t>(tiles_x) * tiles_y;
  if (run)
    run(count, task);
  else
    tbb::parallel_for(std::size_t{0}, count, task);
}

void forEachInBands(const TaskRunner& run, int nx, int ny, int tile, const std::function<void(int i, int j)>& visit) {
  const int band = kBandTiles * std::max(1, tile);
  for (int j = 0; j < ny; j += band) forEachInTiles(run, nx, j, std::min(ny, j + band), tile, visit);
}

}  // namespace engine
