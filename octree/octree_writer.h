#pragma once
// Writes Radiance's binary octree format (what real oconv's writeoct and
// writescene produce), and the pieces of it that Radiance's mesh files
// (.rtm) share: portable integers and reals, strings, the pre-order tree and
// the stored objects with their type table. Output goes into a byte string,
// so that a program writes nothing until the whole file is made.
//
// An octree file is:  header lines, a blank line, then
//   2-byte magic (287: 4-byte object indices), the cube as four "%.12g"
//   strings (origin x y z, size), the scene file names and an empty string,
//   the object count, the tree in pre-order (2: branch + 8 children, 1: leaf
//   + count + objects, 0: empty), and for a frozen octree (no file names)
//   the objects: the 59 type names and an empty string, then each object as
//   type byte, modifier index, name, string count and strings, real count
//   and reals, and a -1 byte at the end.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "octree/builder.h"
#include "octree/cube.h"
#include "parser/types.h"

namespace octree {

// Radiance writes object indices with sizeof(OBJECT) bytes: 4 in Radiance 6.
inline constexpr int kObjectSize = 4;
// The first two bytes of an octree: OCTMAGIC + sizeof(OBJECT).
inline constexpr int kOctreeMagic = 4 * 8 + 251 + kObjectSize;

// Radiance's putint: the low `size` bytes of `value`, most significant first.
void putInt(std::string& out, std::int64_t value, int size);
// Radiance's putflt: a 4-byte mantissa (frexp * 0x7fffffff) and a 1-byte exponent.
void putReal(std::string& out, double value);
// The string and its terminating NUL.
void putString(std::string& out, std::string_view s);
// "%.12g", as the cube's numbers are stored.
std::string formatBound(double value);
// The tree in pre-order.
void putTree(std::string& out, const Node& root);

// One object as a frozen octree stores it.
struct StoredObject {
  parser::Type type = parser::Type::polygon;
  std::int32_t modifier = -1;  // index, or -1 for void
  std::string_view name;
  std::span<const std::string_view> strings;
  std::span<const double> reals;
};

// Radiance's writescene: the type table, the objects, the terminator.
void putObjects(std::string& out, std::span<const StoredObject> objects);

// The octree after its header. `files` empty with `objects` given: a frozen
// octree; otherwise the file names are recorded and `objects` is not used.
struct OctreeContents {
  Cube cube;
  std::span<const std::string> files;
  std::uint32_t object_count = 0;
  const Node* root = nullptr;
  std::span<const StoredObject> objects;
  bool frozen = false;
};
void putOctree(std::string& out, const OctreeContents& contents);

}  // namespace octree
