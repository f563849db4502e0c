#include "engine/sampling/tile_order.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <vector>

namespace engine {
namespace {

// A runner that runs the tasks one after the other and records their count.
struct SerialRunner {
  std::vector<std::size_t> counts;
  TaskRunner runner() {
    return [this](std::size_t count, const std::function<void(std::size_t)>& task) {
      counts.push_back(count);
      for (std::size_t k = 0; k < count; ++k) task(k);
    };
  }
};

TEST(TileOrder, VisitsEveryCellOnceByTilesRowMajor) {
  SerialRunner serial;
  const int nx = 70, j_begin = 5, j_end = 45, tile = 32;
  std::vector<std::pair<int, int>> order;
  forEachInTiles(serial.runner(), nx, j_begin, j_end, tile, [&](int i, int j) { order.emplace_back(i, j); });
  ASSERT_EQ(serial.counts, std::vector<std::size_t>{6});  // 3 tiles across, 2 down
  ASSERT_EQ(order.size(), static_cast<std::size_t>(nx * (j_end - j_begin)));
  // Three tiles a row come in order (spread by 4). The first tile: rows
  // 5..36, columns 0..31, by rows then columns.
  EXPECT_EQ(order[0], std::make_pair(0, 5));
  EXPECT_EQ(order[31], std::make_pair(31, 5));
  EXPECT_EQ(order[32], std::make_pair(0, 6));
  // The second tile starts at column 32 of the first row.
  EXPECT_EQ(order[32 * 32], std::make_pair(32, 5));
  // The third, narrow (columns 64..69).
  EXPECT_EQ(order[2 * 32 * 32], std::make_pair(64, 5));
  EXPECT_EQ(order[2 * 32 * 32 + 6], std::make_pair(64, 6));
  // The last tile, the bottom right corner, ends the visit.
  EXPECT_EQ(order.back(), std::make_pair(nx - 1, j_end - 1));
  std::vector<int> seen(static_cast<std::size_t>(nx * (j_end - j_begin)), 0);
  for (auto [i, j] : order) ++seen[static_cast<std::size_t>((j - j_begin) * nx + i)];
  for (int v : seen) EXPECT_EQ(v, 1);
}

TEST(TileOrder, ARowsColumnsComeSpreadOut) {
  std::vector<int> order;
  for (int c = 0; c < 10; ++c) order.push_back(spreadColumn(c, 10));
  EXPECT_EQ(order, (std::vector<int>{0, 4, 8, 1, 5, 9, 2, 6, 3, 7}));
  for (int n : {1, 2, 3, 4, 5, 17, 48}) {
    std::vector<int> seen(n, 0);
    for (int c = 0; c < n; ++c) ++seen[spreadColumn(c, n)];
    for (int v : seen) EXPECT_EQ(v, 1) << n << " columns";
  }
  // Tasks follow it: the second task of a row of 10 tiles is column 4.
  SerialRunner serial;
  std::vector<std::pair<int, int>> visits;
  forEachInTiles(serial.runner(), 10, 0, 1, 1, [&](int i, int j) { visits.emplace_back(i, j); });
  ASSERT_EQ(visits.size(), 10u);
  EXPECT_EQ(visits[1], std::make_pair(4, 0));
}

TEST(TileOrder, BandsOfTileRowsDoNotDependOnAnythingButTheGrid) {
  SerialRunner serial;
  const int nx = 40, ny = 300, tile = 8;
  std::atomic<int> visits{0};
  forEachInBands(serial.runner(), nx, ny, tile, [&](int, int) { visits.fetch_add(1); });
  EXPECT_EQ(visits.load(), nx * ny);
  // Bands of kBandTiles tile rows (32 cells with tiles of 8): 9 full, one of 12 rows.
  ASSERT_EQ(serial.counts.size(), static_cast<std::size_t>((ny + kBandTiles * tile - 1) / (kBandTiles * tile)));
  for (std::size_t b = 0; b + 1 < serial.counts.size(); ++b) EXPECT_EQ(serial.counts[b], 5u * kBandTiles);
  EXPECT_EQ(serial.counts.back(), 5u * 2);
}

TEST(TileOrder, WithoutARunnerRunsInParallelAndVisitsEveryCell) {
  std::vector<std::atomic<int>> seen(static_cast<std::size_t>(50 * 20));
  forEachInTiles({}, 50, 0, 20, 7, [&](int i, int j) { seen[static_cast<std::size_t>(j * 50 + i)].fetch_add(1); });
  for (const auto& v : seen) EXPECT_EQ(v.load(), 1);
  forEachInTiles({}, 0, 0, 20, 7, [&](int, int) { ADD_FAILURE() << "empty grid visited"; });
}

}  // namespace
}  // namespace engine
