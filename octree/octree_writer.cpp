#include "octree/octree_writer.h"

#include <cstdio>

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

void putTree(std::string& out, const Node& node) {
  if (node.isBranch()) {
    out.push_back(2);
    for (const Node& k : *node.kids) putTree(out, k);
  } else if (!node.set.empty()) {
    out.push_back(1);
    putInt(out, static_cast<std::int64_t>(node.set.size()), kObjectSize);
    for (std::uint32_t o : node.set) putInt(out, o, kObjectSize);
  } else {
    out.push_back(0);
  }
}

void putObjects(std::string& out, std::span<const StoredObject> objects) {
  for (int t = 0; t < parser::kTypeCount; ++t) putString(out, parser::typeName(static_cast<parser::Type>(t)));
  putString(out, "");
  for (const StoredObject& o : objects) {
    putInt(out, static_cast<int>(o.type), 1);
    putInt(out, o.modifier, kObjectSize);
    putString(out, o.name);
    putInt(out, static_cast<std::int64_t>(o.strings.size()), 2);
    for (std::string_view s : o.strings) putString(out, s);
    putInt(out, static_cast<std::int64_t>(o.reals.size()), 2);
    for (double r : o.reals) putReal(out, r);
  }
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
