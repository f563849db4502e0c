#pragma once
// Builds an octree the way Radiance's oconv does, over any set of objects
// that can say whether they overlap a cube: scene objects for oconv, the
// triangles of a mesh for obj2mesh.
//
// The tree is the one real oconv builds, node for node. Objects are added one
// at a time in order (addobject): a leaf takes an object until it holds
// `set_limit` of them; the next object that meets the leaf's cube, unless it
// contains the whole cube (Overlap::kIn, volumes only) or the octants would
// be smaller than `min_size`, splits the leaf, and its objects go to the
// octants in oconv's order (surfaces, then the new object, then volumes that
// only meet the cube, then volumes that contain it). A leaf that cannot split
// keeps up to kMaxSet objects; more are dropped (returned, for oconv's "set
// overflow" warning). combine() then merges eight equal leaves into one, as
// oconv does before writing.
//
// Because each subtree depends only on the objects that reach it in order,
// the octants of a split are built in parallel (TBB) and the result is the
// same whatever the thread count.
//
// Usage:
//   struct Mine : octree::ObjectSet { ... overlap(), isVolume() ... };
//   octree::Node root;
//   std::vector<uint32_t> dropped;
//   octree::addObjects(root, cube, ids, mine, {.set_limit = 6, .min_size =
//                      octree::minCubeSize(cube.size, 16384)}, dropped);
//   octree::combine(root);
//   ... write it with octree_writer.h.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "octree/cube.h"

namespace octree {

// One node: empty (no set, no children), a leaf (its objects, ascending) or a
// branch (eight children, octant i as in Cube::child).
struct Node {
  std::vector<std::uint32_t> set;
  std::unique_ptr<std::array<Node, 8>> kids;

  bool isBranch() const { return kids != nullptr; }
  bool isEmpty() const { return !kids && set.empty(); }
};

// What the builder needs of the objects, by index. Both calls must be safe
// from several threads at once and give the same answer every time.
class ObjectSet {
 public:
  virtual ~ObjectSet() = default;
  virtual Overlap overlap(std::uint32_t object, const Cube& cube) const = 0;
  // Volumes (instances, meshes) may answer kIn and are re-added last.
  virtual bool isVolume(std::uint32_t object) const = 0;
  // Optional, for speed: a box such that overlap() is kMiss for every cube
  // farther than 1e-5 from it (false: no such box, always test). The
  // builder then skips the octants the object cannot reach; the tree is the
  // same.
  virtual bool reach(std::uint32_t /*object*/, Box& /*box*/) const { return false; }
};

struct BuildLimits {
  std::size_t set_limit = 6;  // oconv -n
  double min_size = 0.0;      // no octant smaller than this (see minCubeSize)
  // A leaf holding kMaxSet objects may still split into octants down to this
  // size (obj2mesh: min_size / 256); below 0, min_size (oconv).
  double full_min_size = -1.0;
};

// oconv's smallest cube for a scene cube and -r resolution: size/resolution
// - kTiny. A resolution of 0 or less never splits.
double minCubeSize(double cube_size, int resolution);

// Adds `objects` in order to the tree `root` covering `cube` (which may hold
// objects already: oconv -i). Objects dropped by a full leaf are appended to
// `dropped`, in tree order.
void addObjects(Node& root, const Cube& cube, std::span<const std::uint32_t> objects, const ObjectSet& set,
                const BuildLimits& limits, std::vector<std::uint32_t>& dropped);

// Replaces every branch whose eight children are equal leaves (or all empty)
// by that leaf, bottom up.
void combine(Node& root);

}  // namespace octree
