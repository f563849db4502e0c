#include "cal/noise.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace cal {

namespace {

// The step of noise3's slopes and the smallest cube of fnoise3.
constexpr double kStep = .0005;

// Perlin's permutation of 0..255 (the table published with his reference
// implementation of improved noise).
constexpr int kPermutation[256] = {
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225,
    140, 36, 103, 30, 69, 142, 8, 99, 37, 240, 21, 10, 23, 190, 6, 148,
    247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32,
    57, 177, 33, 88, 237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175,
    74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83, 111, 229, 122,
    60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54,
    65, 25, 63, 161, 1, 216, 80, 73, 209, 76, 132, 187, 208, 89, 18, 169,
    200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186, 3, 64,
    52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212,
    207, 206, 59, 227, 47, 16, 58, 17, 182, 189, 28, 42, 223, 183, 170, 213,
    119, 248, 152, 2, 44, 154, 163, 70, 221, 153, 101, 155, 167, 43, 172, 9,
    129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104,
    218, 246, 97, 228, 251, 34, 242, 193, 238, 210, 144, 12, 191, 179, 162, 241,
    81, 51, 145, 235, 249, 14, 239, 107, 49, 192, 214, 31, 181, 199, 106, 157,
    184, 84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93,
    222, 114, 67, 29, 24, 72, 243, 141, 128, 195, 78, 66, 215, 61, 156, 180,
};

int permuted(int i) { return kPermutation[i & 0xff]; }

// The integer corner below x as Radiance finds it: truncation towards zero,
// less one for every negative x (so a negative whole number lies in the cell
// one below its own). Values beyond int's range give what the x86 conversion
// gives them (the lowest int), without undefined behaviour.
int32_t cellOf(double x) {
  int64_t truncated = std::numeric_limits<int32_t>::min();
  if (x > -2147483648.0 && x < 2147483648.0) truncated = static_cast<int64_t>(x);
  return static_cast<int32_t>(static_cast<uint32_t>(truncated - (x < 0 ? 1 : 0)));
}

// Radiance's Linux build (-mfma) fuses each multiply-add below into one
// operation with a single rounding; so does this, to give the same bits.
double fade(double t) { return t * t * t * std::fma(t, std::fma(t, 6., -15.), 10.); }

double lerp(double t, double a, double b) { return std::fma(t, b - a, a); }

// The dot product of (x, y, z) with one of twelve edge directions of a cube
// (sixteen with four repeated), chosen by the low four bits of the hash.
double gradient(int hash, double x, double y, double z) {
  const int h = hash & 15;
  const double u = h < 8 ? x : y;
  const double v = h < 4 ? y : (h == 12 || h == 14) ? x : z;
  return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

double perlin(double x, double y, double z) {
  int32_t cx = cellOf(x);
  int32_t cy = cellOf(y);
  int32_t cz = cellOf(z);
  x -= static_cast<double>(cx);
  y -= static_cast<double>(cy);
  z -= static_cast<double>(cz);
  cx &= 0xff;
  cy &= 0xff;
  cz &= 0xff;
  const double u = fade(x);
  const double v = fade(y);
  const double w = fade(z);
  // Hashes of the eight corners, each through the permutation once per axis.
  const int a = permuted(cx) + cy;
  const int aa = permuted(a) + cz;
  const int ab = permuted(a + 1) + cz;
  const int b = permuted(cx + 1) + cy;
  const int ba = permuted(b) + cz;
  const int bb = permuted(b + 1) + cz;
  const double near_z = lerp(v, lerp(u, gradient(permuted(aa), x, y, z), gradient(permuted(ba), x - 1, y, z)),
                             lerp(u, gradient(permuted(ab), x, y - 1, z), gradient(permuted(bb), x - 1, y - 1, z)));
  const double far_z =
      lerp(v, lerp(u, gradient(permuted(aa + 1), x, y, z - 1), gradient(permuted(ba + 1), x - 1, y, z - 1)),
           lerp(u, gradient(permuted(ab + 1), x, y - 1, z - 1), gradient(permuted(bb + 1), x - 1, y - 1, z - 1)));
  return lerp(w, near_z, far_z);
}

// A pseudo-random value in (-1, 1] from an integer seed: the polynomial hash
// of the classic "integer noise" (seed^3 * 15731 + seed * 789221 +
// 1376312589, kept to 31 bits), computed in 64-bit arithmetic that wraps as
// Radiance's long arithmetic does.
double seeded(int64_t seed) {
  uint64_t s = static_cast<uint64_t>(seed);
  s = (s << 13) ^ s;
  const uint64_t h = (s * (s * s * 15731u + 789221u) + 1376312589u) & 0x7fffffffu;
  return 1.0 - static_cast<double>(h) / 1073741824.0;
}

double seededAt(const int64_t v[3]) {
  return seeded(static_cast<int64_t>(17u * static_cast<uint64_t>(v[0]) + 23u * static_cast<uint64_t>(v[1]) +
                                     29u * static_cast<uint64_t>(v[2])));
}

// The conversion of a double to long that C does, defined for every input.
int64_t toLong(double x) {
  if (!(x > -9.2e18 && x < 9.2e18)) return std::numeric_limits<int64_t>::min();
  return static_cast<int64_t>(x);
}

}  // namespace

double noise3(double x, double y, double z) { return perlin(x, y, z); }

double noise3Slope(int axis, double x, double y, double z) {
  const double here = perlin(x, y, z);
  const double before = axis == 0   ? perlin(x - kStep, y, z)
                        : axis == 1 ? perlin(x, y - kStep, z)
                                    : perlin(x, y, z - kStep);
  return (here - before) / kStep;
}

double fnoise3(double x, double y, double z) {
  const double p[3] = {x, y, z};
  // Positions in units of the smallest cube; the current cube is
  // [corner, corner + size] on each axis and value[k] is the value at its
  // corner k (bit i of k set: the far side on axis i).
  int64_t size = toLong(1.0 / kStep);
  int64_t target[3];
  int64_t corner[3];
  for (int i = 0; i < 3; ++i) {
    target[i] = toLong(static_cast<double>(size) * p[i]);
    corner[i] = toLong(static_cast<double>(size) * std::floor(p[i]));
  }
  double value[8];
  int64_t at[3];
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < 3; ++i) at[i] = corner[i] + (((k >> i) & 1) != 0 ? size : 0);
    value[k] = seededAt(at);
  }
  while (true) {
    double mean = 0.0;
    for (const double v : value) mean += v;
    mean *= 0.125;
    size >>= 1;
    if (size == 0) return mean;
    // The half-size cube that holds the point: which side of the centre it
    // is on, per axis.
    int side = 0;
    for (int i = 0; i < 3; ++i) {
      at[i] = corner[i] + size;
      if (target[i] > at[i]) side |= 1 << i;
    }
    const double offset = static_cast<double>(size) * kStep;
    // The centre becomes the new cube's corner opposite its own side.
    value[~side & 7] = std::fma(offset, seededAt(at), mean);
    // The centres of the three faces that the new cube shares.
    for (int i = 0; i < 3; ++i) {
      at[i] += ((side >> i) & 1) != 0 ? size : -size;
      double face = 0.0;
      for (int k = 0; k < 8; ++k) {
        if ((~(k ^ side) & (1 << i)) != 0) face += value[k];
      }
      value[~(side ^ (1 << i)) & 7] = std::fma(0.25, face, offset * seededAt(at));
      at[i] = corner[i] + size;
    }
    // The midpoints of the three edges that it shares.
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      const int k = (i + 2) % 3;
      at[j] += ((side >> j) & 1) != 0 ? size : -size;
      at[k] += ((side >> k) & 1) != 0 ? size : -size;
      const double edge = value[side & ~(1 << i)] + value[side | (1 << i)];
      value[side ^ (1 << i)] = std::fma(0.5, edge, offset * seededAt(at));
      at[j] = corner[j] + size;
      at[k] = corner[k] + size;
    }
    for (int i = 0; i < 3; ++i) {
      if (((side >> i) & 1) != 0) corner[i] += size;
    }
  }
}

}  // namespace cal
