#include "octree/octree_writer.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <vector>

#include <tbb/parallel_for.h>

#include "parser/octree_file.h"

namespace octree {

void putInt(std::string& out, std::int64_t value, int size) {
  for (int shift = 8 * (size - 1); shift >= 0; shift -= 8)
    out.push_back(static_cast<char>(static_cast<std::uint64_t>(value) >> shift & 0xff));
}

void putReal(std::string& out, double value) {
  for (std::uint8_t b : parser::encodePortableReal(value)) out.push_back(static_cast<char>(b));
}

void putString(std::string& out, std::string_view s) {
  out.append(s);
  out.push_back('\0');
}

std::string formatBound(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", value);
  return buf;
}

namespace {

// The tree and the objects are written in place: their exact sizes are
// added up first, the output grows once, and large parts are filled in
// parallel (a 300,000-triangle scene's frozen octree is about 20 MB). The
// bytes are the same whatever the thread count.

// Subtrees at least this large are written in parallel.
constexpr std::size_t kParallelTreeBytes = std::size_t{1} << 16;
// Objects are written in blocks of this many.
constexpr std::size_t kObjectBlock = 8192;

char* putIntAt(char* p, std::int64_t value, int size) {
  for (int shift = 8 * (size - 1); shift >= 0; shift -= 8)
    *p++ = static_cast<char>(static_cast<std::uint64_t>(value) >> shift & 0xff);
  return p;
}

char* putStringAt(char* p, std::string_view s) {
  if (!s.empty()) std::memcpy(p, s.data(), s.size());
  p += s.size();
  *p++ = '\0';
  return p;
}

std::size_t treeSize(const Node& node) {
  if (node.isBranch()) {
    std::size_t n = 1;
    for (const Node& k : *node.kids) n += treeSize(k);
    return n;
  }
  return node.set.empty() ? 1 : 1 + kObjectSize * (1 + node.set.size());
}

char* writeTree(char* p, const Node& node) {
  if (node.isBranch()) {
    *p++ = 2;
    for (const Node& k : *node.kids) p = writeTree(p, k);
  } else if (!node.set.empty()) {
    *p++ = 1;
    p = putIntAt(p, static_cast<std::int64_t>(node.set.size()), kObjectSize);
    for (std::uint32_t o : node.set) p = putIntAt(p, o, kObjectSize);
  } else {
    *p++ = 0;
  }
  return p;
}

// Writes a subtree of `size` bytes at p.
void writeTreeParallel(char* p, const Node& node, std::size_t size) {
  if (!node.isBranch() || size < kParallelTreeBytes) {
    writeTree(p, node);
    return;
  }
  *p++ = 2;
  std::array<std::size_t, 8> sizes{};
  std::array<char*, 8> at{};
  for (int k = 0; k < 8; ++k) {
    sizes[k] = treeSize((*node.kids)[k]);
    at[k] = p;
    p += sizes[k];
  }
  tbb::parallel_for(0, 8, [&](int k) { writeTreeParallel(at[k], (*node.kids)[k], sizes[k]); });
}

std::size_t objectSize(const StoredObject& o) {
  std::size_t n = 1 + kObjectSize + o.name.size() + 1 + 2 + 2 + 5 * o.reals.size();
  for (std::string_view s : o.strings) n += s.size() + 1;
  return n;
}

char* writeObject(char* p, const StoredObject& o) {
  p = putIntAt(p, static_cast<int>(o.type), 1);
  p = putIntAt(p, o.modifier, kObjectSize);
  p = putStringAt(p, o.name);
  p = putIntAt(p, static_cast<std::int64_t>(o.strings.size()), 2);
  for (std::string_view s : o.strings) p = putStringAt(p, s);
  p = putIntAt(p, static_cast<std::int64_t>(o.reals.size()), 2);
  for (double r : o.reals) {
    const auto b = parser::encodePortableReal(r);
    std::memcpy(p, b.data(), b.size());
    p += b.size();
  }
  return p;
}

// Grows `out` by n bytes (left for the caller to fill); returns where they start.
char* grow(std::string& out, std::size_t n) {
  const std::size_t old = out.size();
  out.resize(old + n);
  return out.data() + old;
}

}  // namespace

void putTree(std::string& out, const Node& node) {
  const std::size_t size = treeSize(node);
  writeTreeParallel(grow(out, size), node, size);
}

void putObjects(std::string& out, std::span<const StoredObject> objects) {
  for (int t = 0; t < parser::kTypeCount; ++t) putString(out, parser::typeName(static_cast<parser::Type>(t)));
  putString(out, "");
  const std::size_t blocks = (objects.size() + kObjectBlock - 1) / kObjectBlock;
  std::vector<std::size_t> offsets(blocks + 1, 0);
  const auto block = [&](std::size_t b) {
    return objects.subspan(b * kObjectBlock, std::min(kObjectBlock, objects.size() - b * kObjectBlock));
  };
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::size_t n = 0;
    for (const StoredObject& o : block(b)) n += objectSize(o);
    offsets[b + 1] = n;
  });
  for (std::size_t b = 0; b < blocks; ++b) offsets[b + 1] += offsets[b];
  char* base = grow(out, offsets[blocks]);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    char* p = base + offsets[b];
    for (const StoredObject& o : block(b)) p = writeObject(p, o);
  });
  putInt(out, -1, 1);
}

void putOctree(std::string& out, const OctreeContents& c) {
  putInt(out, kOctreeMagic, 2);
  for (int i = 0; i < 3; ++i) putString(out, formatBound(c.cube.origin[i]));
  putString(out, formatBound(c.cube.size));
  if (!c.frozen)
    for (const std::string& f : c.files) putString(out, f);
  putString(out, "");
  putInt(out, c.object_count, kObjectSize);
  putTree(out, *c.root);
  if (c.frozen) putObjects(out, c.objects);
}

}  // namespace octree
