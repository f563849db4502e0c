#pragma once
// The order in which the samplers hand cells to the threads: tiles of a
// grid, each one task, numbered row-major. With the irradiance cache the
// tracer runs tasks in waves and publishes their records in task order
// (AmbientCalculator::runTasks), so this order, fixed by the grid alone,
// fixes the cache's fill and with it the picture, whatever the thread count.
// tpict and apict -ps 1 visit the cells in the same tiles and bands, so they
// give the same picture with the cache too.
#include <cstddef>
#include <functional>

namespace engine {

// Runs task(0) .. task(count - 1) concurrently, each task on one thread
// from start to end. Empty: a plain parallel loop.
using TaskRunner = std::function<void(std::size_t count, const std::function<void(std::size_t)>& task)>;

// A tile's side in cells, and the tile rows of one band (tpict's rows are
// written out band by band; apict's corners are visited in the same bands).
inline constexpr int kTileCells = 32;
inline constexpr int kBandTiles = 4;

// Tasks of one row of tiles take its columns kTileSpread apart first (0, 4,
// 8, ..., then 1, 5, 9, ...), so that the tiles a wave of the cache's fill
// runs together are rarely neighbours, which would each make the records
// along their common edge.
inline constexpr int kTileSpread = 4;

// The column of the c-th task of a row of tiles_x tiles.
int spreadColumn(int c, int tiles_x);

// Calls visit(i, j) for every i in [0, nx) and j in [j_begin, j_end), in
// tiles of `tile` x `tile` starting at (0, j_begin), each tile one task of
// `run`, tile rows in order, each row's columns in spreadColumn's order;
// within a tile by rows, then columns.
void forEachInTiles(const TaskRunner& run, int nx, int j_begin, int j_end, int tile,
                    const std::function<void(int i, int j)>& visit);

// The same over [0, nx) x [0, ny), one band of kBandTiles tile rows at a time.
void forEachInBands(const TaskRunner& run, int nx, int ny, int tile, const std::function<void(int i, int j)>& visit);

}  // namespace engine
