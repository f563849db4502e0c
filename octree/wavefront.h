#pragma once
// Wavefront .OBJ files as obj2mesh reads them (Radiance's wfconv.c): vertex
// positions (v), normals (vn, normalised), texture coordinates (vt), faces
// (f) whose corners are v, v/vt, v/vt/vn or v//vn with positive or negative
// (relative) indices, and the material each face gets: the last `usemtl`
// name, else the last group (`g`) name. `o` and `usemap` statements and
// comments are understood and ignored; other statements are counted as
// unrecognised. Lines ending in a backslash continue on the next one.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace octree {

struct WavefrontCorner {
  std::int32_t v = 0;    // index into positions
  std::int32_t vt = -1;  // index into uvs, or -1
  std::int32_t vn = -1;  // index into normals, or -1
};

struct WavefrontFace {
  std::uint32_t first = 0, count = 0;  // corners[first .. first + count)
  // Index into Wavefront::materials, kNoMaterial (no usemtl or group yet,
  // or an empty name) or kVoidMaterial ("usemtl void").
  std::int32_t material = -1;
  int line = 0;
};

inline constexpr std::int32_t kNoMaterial = -1;
inline constexpr std::int32_t kVoidMaterial = -2;

struct Wavefront {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<double, 3>> normals;  // unit (Radiance's normalize(), octree/vector_ops.h)
  std::vector<std::array<double, 2>> uvs;
  std::vector<WavefrontCorner> corners;
  std::vector<WavefrontFace> faces;
  std::vector<std::string> materials;  // the names faces use, first use first
  int statements = 0;                  // statements read
  int unrecognized = 0;                // ... of which not understood
};

// Reads an OBJ file's text (`name` for messages). Throws rad::FormatError
// "name:line: what" for a statement obj2mesh refuses: a bad vertex or
// normal, a zero normal, a face with fewer than three corners or a corner
// that refers to nothing.
Wavefront readWavefront(std::string_view text, const std::string& name);

}  // namespace octree
