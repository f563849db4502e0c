#pragma once
// Radiance's octree file (what oconv writes and rpict, getbbox and oconv -i
// read; readoct.c, sceneio.c and writeoct.c define the layout):
//
//   information header   "#?RADIANCE", lines, FORMAT=Radiance_octree, ""
//   magic                2-byte big-endian integer: 283 + object-index size
//                        (oconv writes sizeof(OBJECT): 2, 4 or 8 bytes)
//   cube                 4 NUL-terminated decimal strings: origin x y z, size
//   scene file names     NUL-terminated strings, ended by an empty one
//                        (none: a frozen octree, `oconv -f`)
//   object count         one object index (signed big-endian)
//   tree                 pre-order: byte 0 empty, 1 a set (count then that
//                        many object indices), 2 eight children follow
//   frozen scene only    type names (NUL-terminated, ended by ""), then per
//                        object: type index (1 byte), modifier index (-1 =
//                        void), name, 2-byte string count and strings,
//                        2-byte real count and reals (4-byte mantissa and
//                        1-byte exponent each); a type byte of -1 ends them.
//
// Every count is checked against the bytes that remain before anything is
// allocated, so a corrupt file costs no more memory than its own size.
// Errors are parser::SceneError "file: what" (with "object N" for the frozen
// scene's objects), never a crash.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "parser/scene.h"
#include "rad/header.h"

namespace parser {

// The cube the octree subdivides, as oconv stored it (the decimal text parsed
// exactly, no rounding): rpict keeps it as the scene's bounds, and -ar's
// radii and the irradiance cache's cube come from it.
struct OctreeCube {
  std::array<double, 3> origin{};
  double size = 0.0;
};

// The subdivision of the cube, compact: a node is one 32-bit value,
//   >= 0   a tree node: index of its block of eight children;
//   -1     empty (kEmpty);
//   <= -2  a leaf holding object set -(node)-2.
// Child k of a tree node covers the half cube above the centre along x when
// (k & 1), along y when (k & 2), along z when (k & 4) (Radiance's order).
// Object indices count from 0 at the first object of the octree's scene.
class OctreeTree {
 public:
  using Node = std::int32_t;
  static constexpr Node kEmpty = -1;

  static bool isEmpty(Node n) { return n == kEmpty; }
  static bool isTree(Node n) { return n >= 0; }
  static bool isSet(Node n) { return n < kEmpty; }

  Node root() const { return root_; }
  Node child(Node tree_node, int k) const {
    return children_[static_cast<std::size_t>(tree_node) * 8 + static_cast<std::size_t>(k)];
  }
  // The objects of a leaf, as stored (Radiance writes them ascending).
  std::span<const std::int32_t> set(Node leaf) const {
    const auto i = static_cast<std::size_t>(-leaf - 2);
    return std::span<const std::int32_t>(set_objects_).subspan(set_begin_[i], set_begin_[i + 1] - set_begin_[i]);
  }
  std::size_t treeNodeCount() const { return children_.size() / 8; }
  std::size_t setCount() const { return set_begin_.size() - 1; }

  // Building (the reader's, and a writer's such as oconv's): a leaf for a
  // set, a tree node with its eight children, and the root.
  Node addSet(std::span<const std::int32_t> objects);
  Node addTreeNode(const std::array<Node, 8>& kids);
  void setRoot(Node n) { root_ = n; }

 private:
  std::vector<Node> children_;               // 8 per tree node
  std::vector<std::uint32_t> set_begin_{0};  // set i is [set_begin_[i], set_begin_[i+1])
  std::vector<std::int32_t> set_objects_;
  Node root_ = kEmpty;
};

// What to keep of a file (everything is checked either way): a renderer
// does not need the tree; getbbox needs neither tree nor objects of a
// non-frozen octree.
struct OctreeReadOptions {
  bool tree = true;     // keep the subdivision (otherwise it is checked and skipped)
  // Keep it anyway when the octree records its scene files: the renderers'
  // staleness check needs it then, never for a frozen one.
  bool tree_if_recorded = false;
  bool objects = true;  // read a frozen octree's objects into `scene`
};

struct OctreeFile {
  // Every header line as read (first "#?RADIANCE", FORMAT= included; use
  // header.withoutFormat() for what rpict and oconv -i copy).
  rad::Header header;
  int object_size = 0;  // bytes per object index: 2, 4 or 8 from Radiance (1-8 accepted)
  OctreeCube cube;
  std::vector<std::string> scene_files;  // as recorded; empty for a frozen octree
  std::int64_t object_count = 0;         // the objects the tree's indices refer to
  OctreeTree tree;                       // empty unless options.tree
  // A frozen octree's objects (options.objects), numbered as in the file,
  // placed as "file: object N"; modifiers resolved as the text reader
  // resolves them. Its meshes are not loaded yet (Scene::loadMeshes).
  std::optional<Scene> scene;

  bool frozen() const { return scene_files.empty(); }
};

// Whether `head` (the first bytes of a file; 4 KiB is plenty) starts an
// octree: an information header ("#?" first) whose FORMAT= is
// Radiance_octree, or one without FORMAT= followed by an octree magic number.
// Anything else (scene text, pictures) is not.
bool looksLikeOctree(std::string_view head);

// Reads an octree held in memory; `name` names it in messages.
OctreeFile readOctree(std::string_view bytes, const std::string& name, const OctreeReadOptions& options = {});
// Reads the file at `path` (rad::IoError when it cannot be read).
OctreeFile readOctreeFile(const std::string& path, const OctreeReadOptions& options = {});

// Radiance's portable reals (putflt/getflt): the 5 bytes that encode `value`
// and the value they decode to. Frozen octrees hold their reals this way, so
// a frozen octree's reals are those values rounded to 31 bits of mantissa.
std::array<std::uint8_t, 5> encodePortableReal(double value);
double decodePortableReal(std::span<const std::uint8_t, 5> bytes);

}  // namespace parser
