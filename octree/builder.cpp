#include "octree/builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

namespace octree {

double minCubeSize(double cube_size, int resolution) {
  if (resolution <= 0) return std::numeric_limits<double>::infinity();
  return cube_size / resolution - kTiny;
}

namespace {

// Objects that reach a node, in order: `first` then `second` (a split hands
// its octants the leaf's objects, reordered, then what came after). When
// `mask` is given, arrival k is a certain miss unless bit `bit` of mask[k]
// is set (ObjectSet::reach).
struct Arrivals {
  std::span<const std::uint32_t> first;
  std::span<const std::uint32_t> second;
  const std::uint8_t* mask = nullptr;
  std::uint8_t bit = 0;

  bool mayMeet(std::size_t i) const { return !mask || (mask[i] & bit); }

  std::size_t size() const { return first.size() + second.size(); }
  std::uint32_t operator[](std::size_t i) const {
    return i < first.size() ? first[i] : second[i - first.size()];
  }
};

// Below this many arrivals the octants are built on this thread.
constexpr std::size_t kParallelThreshold = 512;

class Builder {
 public:
  Builder(const ObjectSet& set, const BuildLimits& limits) : set_(set), limits_(limits) {}

  // oconv's addobject for each arrival in turn; returns the dropped objects.
  std::vector<std::uint32_t> add(Node& node, const Cube& cube, Arrivals arrivals) const {
    std::vector<std::uint32_t> dropped;
    const std::size_t n = arrivals.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (!arrivals.mayMeet(k)) continue;
      const std::uint32_t obj = arrivals[k];
      const Overlap inc = set_.overlap(obj, cube);
      if (inc == Overlap::kMiss) continue;
      if (node.isBranch()) {
        // This and every later object that meets the cube go to the octants.
        std::vector<std::uint32_t> passing{obj};
        collectPassing(cube, arrivals, k + 1, passing);
        distribute(node, cube, {}, passing, dropped);
        return dropped;
      }
      if (node.set.empty()) {
        node.set.push_back(obj);
        continue;
      }
      const double smallest =
          node.set.size() < kMaxSet || limits_.full_min_size < 0.0 ? limits_.min_size : limits_.full_min_size;
      if (inc == Overlap::kIn || node.set.size() < limits_.set_limit || cube.size * 0.5 < smallest) {
        if (node.set.size() >= kMaxSet) {
          dropped.push_back(obj);
          continue;
        }
        node.set.insert(std::upper_bound(node.set.begin(), node.set.end(), obj), obj);
        continue;
      }
      // Split: the octants get the surfaces, this object, the volumes that
      // only meet the cube, then those that contain it; then what follows.
      std::vector<std::uint32_t> order;
      order.reserve(node.set.size() + 1);
      std::vector<std::uint32_t> partial, whole;
      for (std::uint32_t o : node.set) {
        if (!set_.isVolume(o))
          order.push_back(o);
        else if (set_.overlap(o, cube) == Overlap::kIn)
          whole.push_back(o);
        else
          partial.push_back(o);
      }
      order.push_back(obj);
      order.insert(order.end(), partial.begin(), partial.end());
      order.insert(order.end(), whole.begin(), whole.end());
      std::vector<std::uint32_t> passing;
      collectPassing(cube, arrivals, k + 1, passing);
      node.set.clear();
      node.set.shrink_to_fit();
      node.kids = std::make_unique<std::array<Node, 8>>();
      distribute(node, cube, order, passing, dropped);
      return dropped;
    }
    return dropped;
  }

 private:
  void collectPassing(const Cube& cube, Arrivals arrivals, std::size_t from, std::vector<std::uint32_t>& out) const {
    for (std::size_t k = from; k < arrivals.size(); ++k) {
      if (!arrivals.mayMeet(k)) continue;
      const std::uint32_t o = arrivals[k];
      if (set_.overlap(o, cube) != Overlap::kMiss) out.push_back(o);
    }
  }

  void distribute(Node& node, const Cube& cube, std::span<const std::uint32_t> first,
                  std::span<const std::uint32_t> second, std::vector<std::uint32_t>& dropped) const {
    std::array<std::vector<std::uint32_t>, 8> kid_dropped;
    const Arrivals all{first, second};
    // Which octants each arrival may reach: its box against the cube's
    // middle planes, with room to spare for the tests' tolerances.
    std::vector<std::uint8_t> mask(all.size());
    const Vec3 mid = cube.child(7).origin;
    Box box;
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (!set_.reach(all[k], box)) {
        mask[k] = 0xff;
        continue;
      }
      int low = 0, high = 0;  // per axis: may reach the lower / upper half
      for (int j = 0; j < 3; ++j) {
        const double margin = 1e-5 + 1e-9 * (std::abs(mid[j]) + cube.size);
        if (box.min[j] <= mid[j] + margin) low |= 1 << j;
        if (box.max[j] >= mid[j] - margin) high |= 1 << j;
      }
      std::uint8_t m = 0;
      for (int i = 0; i < 8; ++i)
        if ((high & i) == i && (low & ~i & 7) == (~i & 7)) m |= static_cast<std::uint8_t>(1 << i);
      mask[k] = m;
    }
    const auto build = [&](int i) {
      kid_dropped[i] = add((*node.kids)[i], cube.child(i), {first, second, mask.data(), static_cast<std::uint8_t>(1 << i)});
    };
    if (first.size() + second.size() >= kParallelThreshold)
      tbb::parallel_for(0, 8, build);
    else
      for (int i = 0; i < 8; ++i) build(i);
    for (const auto& d : kid_dropped) dropped.insert(dropped.end(), d.begin(), d.end());
  }

  const ObjectSet& set_;
  const BuildLimits& limits_;
};

bool sameLeaf(const Node& a, const Node& b) { return !a.isBranch() && !b.isBranch() && a.set == b.set; }

}  // namespace

void addObjects(Node& root, const Cube& cube, std::span<const std::uint32_t> objects, const ObjectSet& set,
                const BuildLimits& limits, std::vector<std::uint32_t>& dropped) {
  const std::vector<std::uint32_t> d = Builder(set, limits).add(root, cube, {objects, {}});
  dropped.insert(dropped.end(), d.begin(), d.end());
}

void combine(Node& root) {
  if (!root.isBranch()) return;
  auto& kids = *root.kids;
  for (Node& k : kids) combine(k);
  for (int i = 1; i < 8; ++i)
    if (!sameLeaf(kids[0], kids[i])) return;
  if (kids[0].isBranch()) return;
  std::vector<std::uint32_t> set = std::move(kids[0].set);
  root.kids.reset();
  root.set = std::move(set);
}

}  // namespace octree
