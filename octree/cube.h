#pragma once
// The cube an octree node covers and the answer of an overlap test, shared by
// the builder, the per-type tests and the writer. Radiance's constants are
// here because the tests must compute exactly what real oconv computes for
// the trees to come out equal.
#include <array>
#include <cstdint>

namespace octree {

using Vec3 = std::array<double, 3>;

// Radiance's FTINY and FHUGE (double-precision build).
inline constexpr double kTiny = 1e-6;
inline constexpr double kHuge = 1e10;
// The most objects a leaf may hold (Radiance's MAXSET); one more is dropped
// with a warning, as oconv does.
inline constexpr std::size_t kMaxSet = 511;

struct Cube {
  Vec3 origin{0.0, 0.0, 0.0};
  double size = 0.0;

  // Child `i` (bit 0: +x half, bit 1: +y, bit 2: +z), as oconv computes it.
  Cube child(int i) const {
    Cube kid;
    kid.size = size * 0.5;
    for (int j = 0; j < 3; ++j) {
      kid.origin[j] = origin[j];
      if ((1 << j) & i) kid.origin[j] += kid.size;
    }
    return kid;
  }
};

// What an object does to a cube: misses it, meets it, or (volumes only:
// instances and meshes) contains the whole cube.
enum class Overlap : std::uint8_t { kMiss, kHit, kIn };

// An axis-aligned box grown point by point (Radiance's bbmin/bbmax).
struct Box {
  Vec3 min{kHuge, kHuge, kHuge};
  Vec3 max{-kHuge, -kHuge, -kHuge};

  bool empty() const { return min[0] > max[0]; }
  void add(const Vec3& p) {
    for (int i = 0; i < 3; ++i) {
      if (p[i] < min[i]) min[i] = p[i];
      if (p[i] > max[i]) max[i] = p[i];
    }
  }
};

}  // namespace octree
