// The builder's rules on objects that are boxes: when leaves split, what
// containing volumes do, combining, the set limit, and that the tree does
// not depend on the thread count.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <random>
#include <string>

#include "octree/builder.h"
#include "octree/octree_writer.h"

namespace octree {
namespace {

// Axis-aligned boxes; volumes answer kIn for cubes inside them.
class Boxes final : public ObjectSet {
 public:
  struct Item {
    Box box;
    bool volume = false;
  };
  std::vector<Item> items;

  Overlap overlap(std::uint32_t o, const Cube& c) const override {
    const Box& b = items[o].box;
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
      if (b.max[i] < c.origin[i] || b.min[i] > c.origin[i] + c.size) return Overlap::kMiss;
      inside = inside && b.min[i] <= c.origin[i] && b.max[i] >= c.origin[i] + c.size;
    }
    return items[o].volume && inside ? Overlap::kIn : Overlap::kHit;
  }
  bool isVolume(std::uint32_t o) const override { return items[o].volume; }

  void add(Vec3 lo, Vec3 hi, bool volume = false) { items.push_back({{lo, hi}, volume}); }
  std::vector<std::uint32_t> ids() const {
    std::vector<std::uint32_t> v(items.size());
    for (std::uint32_t i = 0; i < v.size(); ++i) v[i] = i;
    return v;
  }
};

const Cube kCube{{0, 0, 0}, 8};

std::string bytes(const Node& n) {
  std::string s;
  putTree(s, n);
  return s;
}

TEST(Builder, ALeafSplitsOnTheObjectAfterTheLimit) {
  Boxes b;
  for (int i = 0; i < 3; ++i) b.add({1, 1, 1}, {1.5, 1.5, 1.5});
  Node root;
  std::vector<std::uint32_t> dropped;
  addObjects(root, kCube, b.ids(), b, {3, 0.5}, dropped);
  EXPECT_FALSE(root.isBranch());  // three objects, limit three: one leaf
  EXPECT_EQ(root.set, (std::vector<std::uint32_t>{0, 1, 2}));
  b.add({6, 6, 6}, {7, 7, 7});
  Node split;
  addObjects(split, kCube, b.ids(), b, {3, 0.5}, dropped);
  ASSERT_TRUE(split.isBranch());
  EXPECT_EQ((*split.kids)[7].set, (std::vector<std::uint32_t>{3}));
  EXPECT_TRUE(dropped.empty());
}

TEST(Builder, ObjectsAddedLaterGoToTheOctants) {
  Boxes b;
  for (int i = 0; i < 4; ++i) b.add({1, 1, 1}, {1.5, 1.5, 1.5});
  Node root;
  std::vector<std::uint32_t> dropped;
  const auto ids = b.ids();
  addObjects(root, kCube, std::span(ids).first(2), b, {1, 0.5}, dropped);
  addObjects(root, kCube, std::span(ids).subspan(2), b, {1, 0.5}, dropped);
  // All in one at once gives the same tree.
  Node once;
  addObjects(once, kCube, ids, b, {1, 0.5}, dropped);
  EXPECT_EQ(bytes(root), bytes(once));
  EXPECT_TRUE(root.isBranch());
}

TEST(Builder, AContainingVolumeDoesNotSplit) {
  Boxes b;
  b.add({1, 1, 1}, {1.5, 1.5, 1.5});
  b.add({-1, -1, -1}, {9, 9, 9}, true);  // contains the whole cube
  Node root;
  std::vector<std::uint32_t> dropped;
  addObjects(root, kCube, b.ids(), b, {1, 0.5}, dropped);
  EXPECT_FALSE(root.isBranch());
  EXPECT_EQ(root.set.size(), 2u);
}

TEST(Builder, SmallestCubesKeepUpToTheSetLimitAndDropTheRest) {
  Boxes b;
  for (std::size_t i = 0; i < kMaxSet + 3; ++i) b.add({1, 1, 1}, {1.5, 1.5, 1.5});
  Node root;
  std::vector<std::uint32_t> dropped;
  addObjects(root, kCube, b.ids(), b, {6, minCubeSize(kCube.size, 1)}, dropped);
  EXPECT_EQ(root.set.size(), kMaxSet);
  EXPECT_EQ(dropped.size(), 3u);
  EXPECT_EQ(dropped[0], kMaxSet);
}

TEST(Combine, EightEqualLeavesBecomeOne) {
  Boxes b;
  for (int i = 0; i < 3; ++i) b.add({-1, -1, -1}, {9, 9, 9});  // everywhere
  Node root;
  std::vector<std::uint32_t> dropped;
  addObjects(root, kCube, b.ids(), b, {2, 0.5}, dropped);
  ASSERT_TRUE(root.isBranch());
  combine(root);
  EXPECT_FALSE(root.isBranch());
  EXPECT_EQ(root.set.size(), 3u);
}

TEST(Builder, SameTreeWithOneThreadOrMany) {
  Boxes b;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 7.5);
  for (int i = 0; i < 5000; ++i) {
    const Vec3 lo{u(rng), u(rng), u(rng)};
    b.add(lo, {lo[0] + .3, lo[1] + .2, lo[2] + .1}, i % 50 == 0);
  }
  std::vector<std::uint32_t> dropped;
  Node many;
  addObjects(many, kCube, b.ids(), b, {4, minCubeSize(kCube.size, 1024)}, dropped);
  Node one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    addObjects(one, kCube, b.ids(), b, {4, minCubeSize(kCube.size, 1024)}, dropped);
  }
  EXPECT_EQ(bytes(one), bytes(many));
  EXPECT_GT(bytes(one).size(), 10000u);
}

}  // namespace
}  // namespace octree
