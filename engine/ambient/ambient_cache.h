#pragma once
// The irradiance cache: immutable ambient records in an octree over the
// scene cube, at the levels Radiance's ambient.c gives them, but each in
// every node its reuse region overlaps, and shared by threads: nodes and
// slots are only ever added, each published by one compare-and-swap or
// release store, so a lookup is a plain walk down one path with acquire
// loads. (Inserting takes a lock, for the record pool only.)
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>

#include <Eigen/Core>

#include "engine/function_view.h"
#include "engine/ray.h"
#include "rad/color.h"

namespace engine {

// Radiance's 4-byte direction code (dircode.c): two quantised components and
// sign/permutation bits; 0 means "no direction". Accuracy ~0.002 degrees.
std::int32_t encodeDirection(const Vec3& unit_dir);
Vec3 decodeDirection(std::int32_t code);

// One cached ambient value (Radiance's AMBVAL). Stored fields mirror the -af
// record, so that a record survives a file round trip (value apart, which
// the file keeps as RGBE); the decoded axes are kept for fast lookups.
struct AmbientRecord {
  std::array<float, 3> position_world{};
  std::int32_t normal_code = 0;  // unit normal on the sampled side
  std::int32_t u_code = 0;       // first tangent axis (radius[0]'s direction)
  int level = 0;                 // ambient depth it was computed at
  float weight = 1.f;            // W = 0.5^level (or 1.25 × a light ray's weight)
  std::array<float, 2> radius_world{};          // r0 <= r1, along u and v
  std::array<float, 2> position_gradient{};     // relative, per world unit along u, v
  std::array<float, 2> direction_gradient{};    // relative, per radian about v, u
  std::uint32_t corral = 0;      // light-leak direction flags (HemisphereResult::corral)
  rad::Color value;              // irradiance / π, W/sr/m^2

  // Decoded from the codes by finishAxes().
  Eigen::Vector3f normal = Eigen::Vector3f::Zero(), u_axis = Eigen::Vector3f::Zero(),
                  v_axis = Eigen::Vector3f::Zero();

  // Sets the codes from unit vectors and the decoded axes from the codes, so
  // that in-memory records use exactly what a file would give back.
  void setAxes(const Vec3& unit_normal, const Vec3& unit_u);
  void finishAxes();
  Vec3 position() const { return {position_world[0], position_world[1], position_world[2]}; }
};

// Radiance's extambient(): the record's value moved to point p with unit
// normal n by the two gradients; the factor is clamped to [0.05, 20]. Returns
// false when clamped at the bottom (the record is then not to be used).
bool extrapolateAmbient(const AmbientRecord& record, const Vec3& p_world, const Vec3& n_world, rad::Color& out);

// The tracer's wall test for the leak guard: whether any surface lies on
// origin + t × unit_dir for 0 < t < length.
using LeakTestFn = FunctionView<bool(const Vec3& origin, const Vec3& unit_dir, double length)>;

// Radiance's plugaleak(): whether a record that flagged an occluder in the
// azimuth of `p_world` (seen from the record, in its u/v frame) must not be
// used there, because a ray from P aimed 20° above the record's tangent
// plane over the record hits a wall. `p_normal` is P's unperturbed normal
// (either orientation).
bool ambientLeaks(const AmbientRecord& record, const Vec3& p_world, const Vec3& p_normal, LeakTestFn wall_between);

class AmbientCache {
 public:
  // `accuracy` (-aa > 0) and `min_radius_world` shape the tree and the tests.
  AmbientCache(const Vec3& cube_min_world, double cube_size_world, double accuracy, double min_radius_world);
  ~AmbientCache();
  AmbientCache(const AmbientCache&) = delete;
  AmbientCache& operator=(const AmbientCache&) = delete;

  // Publishes a copy of `record` (radius_world[0] must be > 0). Thread-safe.
  void insert(const AmbientRecord& record);

  // Radiance's sumambient(): adds w_i × (extrapolated value) of every usable
  // record to `sum` and returns Σ w_i. `side_normal` is the unperturbed
  // normal on the sampled side, `shading_normal` the perturbed one.
  // Thread-safe against concurrent inserts.
  // `leak_test`, when given, guards records that flagged an occluder
  // (ambientLeaks); without it they are used as if none was seen.
  double interpolate(const Vec3& p_world, const Vec3& side_normal, const Vec3& shading_normal, int ambient_depth,
                     double ray_weight, rad::Color& sum, const LeakTestFn* leak_test = nullptr) const;

  std::size_t size() const { return records_.load(std::memory_order_relaxed); }
  std::size_t memoryBytes() const;

 private:
  struct Slot;
  struct Chunk;
  struct Node;
  // The child block of `node`, made on first use (thread-safe).
  Node& child(Node& node, int branch) const;
  void append(Node& node, const Slot& hot) const;
  // The index along `axis` of the cell at tree level `depth` that holds x,
  // by the lookup's comparisons (points outside the cube: the edge cells).
  std::int64_t cellIndex(int axis, double x, int depth) const;
  double sumNode(const Node& node, const struct LookupContext& ctx, rad::Color& sum) const;

  Vec3 cube_min_world_;
  double cube_size_world_;
  double accuracy_;
  double min_radius_world_;
  Node* root_;
  std::atomic<std::size_t> records_{0};
  // Every record once, in insertion order; slots point into it (a deque
  // never moves its elements).
  std::deque<AmbientRecord> pool_;
  std::mutex pool_mutex_;
  mutable std::atomic<std::size_t> node_blocks_{0};
  mutable std::atomic<std::size_t> chunk_bytes_{0};
};

}  // namespace engine
