// libFuzzer entry for the octree reader: any input reads or is refused with
// SceneError; nothing else may happen (no crash, no other exception, no
// allocation beyond what the input's size can hold). Reads with and without
// keeping the tree, and walks what it kept.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "parser/error.h"
#include "parser/octree_file.h"

namespace {

std::size_t visit(const parser::OctreeTree& tree) {
  std::size_t n = 0;
  for (std::size_t s = 0; s < tree.setCount(); ++s) n += tree.set(static_cast<parser::OctreeTree::Node>(-static_cast<std::int64_t>(s) - 2)).size();
  for (std::size_t t = 0; t < tree.treeNodeCount(); ++t)
    for (int k = 0; k < 8; ++k) n += static_cast<std::size_t>(tree.child(static_cast<parser::OctreeTree::Node>(t), k) & 1);
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)parser::looksLikeOctree(bytes);
  for (const bool keep : {true, false}) {
    try {
      const parser::OctreeFile oct = parser::readOctree(bytes, "fuzz.oct", {.tree = keep, .objects = keep});
      (void)visit(oct.tree);
      if (oct.scene)
        for (const auto& o : oct.scene->objects()) (void)oct.scene->location(o);
    } catch (const parser::SceneError&) {
    }
  }
  return 0;
}
