#include "engine/ambient/ambient_cache.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <new>

namespace engine {

namespace {

// The direction code's layout (Radiance's dircode.c): bits 0-2 negate x, y,
// z; bit 3 says whether the first 13-bit field (at bit 5) holds x (else y);
// bit 4 whether the second (at bit 18) holds z (else the larger of x, y);
// the component left out is recovered from the unit length.
constexpr double kDirScale = 11584.5;  // ((1 << 13) - 0.5) * sqrt(2)
constexpr std::int32_t kNegX = 1, kNegY = 2, kNegZ = 4, kFirstIsX = 8, kSecondIsZ = 16;
constexpr int kFirstShift = 5, kSecondShift = 18;
constexpr std::int32_t kFieldMask = 0x1fff;

}  // namespace

std::int32_t encodeDirection(const Vec3& d) {
  std::int32_t code = 0;
  int q[3];
  for (int i = 0; i < 3; ++i) {
    q[i] = static_cast<int>(std::abs(d[i]) * kDirScale + 0.5);
    if (d[i] < 0.0) code |= kNegX << i;
  }
  if (!(q[0] | q[1] | q[2])) return 0;
  int larger_xy;
  if (q[0] <= q[1]) {
    code |= kFirstIsX | (q[0] << kFirstShift);
    larger_xy = q[1];
  } else {
    code |= q[1] << kFirstShift;
    larger_xy = q[0];
  }
  if (q[2] <= larger_xy)
    code |= kSecondIsZ | (q[2] << kSecondShift);
  else
    code |= larger_xy << kSecondShift;
  return code ? code : kFirstIsX;  // 0 is reserved for "no direction"
}

Vec3 decodeDirection(std::int32_t code) {
  if (!code) return Vec3::Zero();
  const double d1 = ((code >> kFirstShift) & kFieldMask) / kDirScale;
  const double d2 = ((code >> kSecondShift) & kFieldMask) / kDirScale;
  const double rest = std::sqrt(std::max(0.0, 1.0 - d1 * d1 - d2 * d2));
  Vec3 v;
  const bool first_x = code & kFirstIsX, second_z = code & kSecondIsZ;
  // first field: x or y; second: z or the other of x/y; rest fills the gap.
  const int first = first_x ? 0 : 1;
  const int second = second_z ? 2 : 1 - first;
  const int gap = 3 - first - second;
  v[first] = d1;
  v[second] = d2;
  v[gap] = rest;
  if (code & kNegX) v.x() = -v.x();
  if (code & kNegY) v.y() = -v.y();
  if (code & kNegZ) v.z() = -v.z();
  return v;
}

void AmbientRecord::setAxes(const Vec3& unit_normal, const Vec3& unit_u) {
  normal_code = encodeDirection(unit_normal);
  u_code = encodeDirection(unit_u);
  finishAxes();
}

void AmbientRecord::finishAxes() {
  const Vec3 n = decodeDirection(normal_code), u = decodeDirection(u_code);
  normal = n.cast<float>();
  u_axis = u.cast<float>();
  // As Radiance: v = n × u from the decoded axes (not re-orthogonalised).
  v_axis = n.cross(u).cast<float>();
}

bool extrapolateAmbient(const AmbientRecord& rec, const Vec3& p_world, const Vec3& n_world, rad::Color& out) {
  constexpr double kMinFactor = 0.05, kMaxFactor = 20.0;
  const Vec3 u = rec.u_axis.cast<double>(), v = rec.v_axis.cast<double>(), n = rec.normal.cast<double>();
  double factor = 1.0;
  factor += (p_world - rec.position()).dot(rec.position_gradient[0] * u + rec.position_gradient[1] * v);
  factor += n.cross(n_world).dot(rec.direction_gradient[0] * u + rec.direction_gradient[1] * v);
  const bool usable = factor > kMinFactor;
  factor = std::clamp(factor, kMinFactor, kMaxFactor);
  out = rec.value * static_cast<float>(factor);
  return usable;
}

bool ambientLeaks(const AmbientRecord& rec, const Vec3& p_world, const Vec3& p_normal, LeakTestFn wall_between) {
  const Vec3 from_record = p_world - rec.position();
  double azimuth = std::atan2(from_record.dot(rec.v_axis.cast<double>()), from_record.dot(rec.u_axis.cast<double>()));
  if (azimuth < 0) azimuth += 2.0 * kPi;
  const int sector = std::min(31, static_cast<int>(azimuth * (16.0 / kPi)));
  if (!((rec.corral >> sector) & 1u)) return false;
  // The test ray leaves P towards the point above the record (along its
  // normal) that P sees 20° above its own tangent plane: high enough to
  // pass over small local geometry, low enough to meet the wall flagged.
  constexpr double kCos70Squared = 0.1169778;
  const Vec3 to_record = -from_record, n = rec.normal.cast<double>();
  const double normdot = n.dot(p_normal), ndotd = to_record.dot(p_normal), nadotd = to_record.dot(n);
  const double a = normdot * normdot - kCos70Squared;
  const double half_b = normdot * ndotd - nadotd * kCos70Squared;
  const double c = ndotd * ndotd - to_record.squaredNorm() * kCos70Squared;
  // Both roots are needed; a degenerate equation counts as a leak, as in
  // Radiance (rare: P's normal at 70° to the record's).
  if (std::abs(a) <= kTiny) return true;
  const double disc = half_b * half_b - a * c;
  if (disc <= kTiny * kTiny) return true;
  const double root = std::sqrt(disc);
  const double far_t = a > 0 ? (-half_b + root) / a : (-half_b - root) / a;  // the larger root
  if (far_t <= kTiny) return false;
  Vec3 dir = to_record + far_t * n;
  const double length = dir.norm();
  dir /= length;
  return wall_between(p_world, dir, length);
}

// A node's records live in chunks: small append-only arrays, newest chunk
// first. Each slot keeps the fields of the cheap first tests (position, the
// squared reach aa*r1, level and weight) and a pointer to the full record
// (stored once, in the cache's pool), so a lookup scans a compact array. A
// writer claims a slot by fetch_add, fills it and publishes it by a release
// store of its `ready` flag; readers skip slots not yet ready. Chunks are
// pushed by one compare-and-swap and never change their `older` link.
struct AmbientCache::Slot {
  double reach2 = 0;  // (aa^2 * r1) * r1, as the distance test computes it
  const AmbientRecord* record = nullptr;
  std::array<float, 3> position{};  // the record's, as stored
  int level = 0;
  float weight = 0.f;
  std::atomic<bool> ready{false};
};

struct AmbientCache::Chunk {
  static Chunk* make(int cap, const Chunk* older) {
    static_assert(sizeof(Chunk) % alignof(Slot) == 0, "slots follow the header");
    void* mem = ::operator new(sizeof(Chunk) + cap * sizeof(Slot));
    Chunk* c = new (mem) Chunk(cap, older);
    for (int i = 0; i < cap; ++i) new (&c->slots()[i]) Slot();
    return c;
  }
  static void destroy(const Chunk* c) {
    for (int i = 0; i < c->capacity; ++i) c->slots()[i].~Slot();
    c->~Chunk();
    ::operator delete(const_cast<Chunk*>(c));
  }
  Slot* slots() { return reinterpret_cast<Slot*>(this + 1); }
  const Slot* slots() const { return reinterpret_cast<const Slot*>(this + 1); }
  std::size_t bytes() const { return sizeof(Chunk) + capacity * sizeof(Slot); }
  void fill(int i, const Slot& hot, std::memory_order order) {
    Slot& s = slots()[i];
    s.reach2 = hot.reach2, s.record = hot.record, s.position = hot.position;
    s.level = hot.level, s.weight = hot.weight;
    s.ready.store(true, order);
  }

  const int capacity;
  const Chunk* const older;
  std::atomic<int> claimed{0};  // may run past capacity when writers race for the last slot

 private:
  Chunk(int cap, const Chunk* older_chunk) : capacity(cap), older(older_chunk) {}
  ~Chunk() = default;
};

// A node holds a slot for every record of its level whose reuse region
// (the sphere of radius aa*r1) overlaps its cube, so that a lookup only
// walks the path of nodes that contain P, one per level. (Radiance keeps a
// record in one node and searches the neighbours of every node on the way
// down, a walk over several times as many nodes, each a likely cache miss.)
struct AmbientCache::Node {
  std::atomic<Node*> kids{nullptr};     // a block of 8, published once
  std::atomic<Chunk*> chunks{nullptr};  // newest chunk first
};

struct LookupContext {
  Vec3 p, side_normal, shading_normal;
  int depth;
  double weight;
  double max_angle;
  double accuracy;
  double min_radius;
  const LeakTestFn* leak_test;
};

namespace {
constexpr int kFirstChunk = 2, kMaxChunk = 64;  // capacities double from 2 up to 64
constexpr int kMaxDepth = 60;                   // levels of the tree (2^-60 of the cube: never reached)
}  // namespace

AmbientCache::AmbientCache(const Vec3& cube_min_world, double cube_size_world, double accuracy,
                           double min_radius_world)
    : cube_min_world_(cube_min_world),
      cube_size_world_(cube_size_world),
      accuracy_(accuracy),
      min_radius_world_(min_radius_world),
      root_(new Node) {}

AmbientCache::~AmbientCache() {
  // No other thread may use the cache now: a plain recursive teardown.
  struct Free {
    static void node(Node& n) {
      for (const Chunk* c = n.chunks.load(std::memory_order_relaxed); c;) {
        const Chunk* older = c->older;
        Chunk::destroy(c);
        c = older;
      }
      if (Node* kids = n.kids.load(std::memory_order_relaxed)) {
        for (int i = 0; i < 8; ++i) node(kids[i]);
        delete[] kids;
      }
    }
  };
  Free::node(*root_);
  delete root_;
}

AmbientCache::Node& AmbientCache::child(Node& node, int branch) const {
  Node* kids = node.kids.load(std::memory_order_acquire);
  if (!kids) {
    Node* fresh = new Node[8];
    if (node.kids.compare_exchange_strong(kids, fresh, std::memory_order_acq_rel, std::memory_order_acquire)) {
      kids = fresh;
      node_blocks_.fetch_add(1, std::memory_order_relaxed);
    } else {
      delete[] fresh;  // another thread won; `kids` now holds its block
    }
  }
  return kids[branch];
}

std::int64_t AmbientCache::cellIndex(int axis, double x, int depth) const {
  // The lookup's walk along one axis: the same sums and comparisons.
  double corner = cube_min_world_[axis], size = cube_size_world_;
  std::int64_t index = 0;
  for (int d = 0; d < depth; ++d) {
    size *= 0.5;
    index <<= 1;
    if (x > corner + size) {
      corner += size;
      index |= 1;
    }
  }
  return index;
}

void AmbientCache::append(Node& node, const Slot& hot) const {
  Chunk* chunk = node.chunks.load(std::memory_order_acquire);
  for (;;) {
    if (chunk) {
      const int slot = chunk->claimed.fetch_add(1, std::memory_order_relaxed);
      if (slot < chunk->capacity) {
        chunk->fill(slot, hot, std::memory_order_release);
        return;
      }
    }
    // Full (or none yet): push a fresh chunk holding the record in slot 0.
    const int cap = chunk ? std::min(kMaxChunk, 2 * chunk->capacity) : kFirstChunk;
    Chunk* fresh = Chunk::make(cap, chunk);
    fresh->claimed.store(1, std::memory_order_relaxed);
    fresh->fill(0, hot, std::memory_order_relaxed);
    if (node.chunks.compare_exchange_strong(chunk, fresh, std::memory_order_acq_rel, std::memory_order_acquire)) {
      chunk_bytes_.fetch_add(fresh->bytes(), std::memory_order_relaxed);
      return;
    }
    Chunk::destroy(fresh);  // another writer pushed first; `chunk` now holds its chunk
  }
}

void AmbientCache::insert(const AmbientRecord& record) {
  const AmbientRecord* stored;
  {
    // The pool never moves a record (a deque grows at the end); readers
    // reach records only through published slots.
    std::lock_guard<std::mutex> lock(pool_mutex_);
    pool_.push_back(record);
    stored = &pool_.back();
  }
  records_.fetch_add(1, std::memory_order_relaxed);
  // A record from a damaged -af file may hold NaN, infinity or a radius of
  // 0: no lookup could use it (its tests fail), and it has no place in the
  // tree.
  const Vec3 pos = record.position();
  if (!pos.allFinite() || !std::isfinite(record.radius_world[1]) || !(record.radius_world[1] > 0.f)) return;
  // The record's level in the tree: the smallest node whose half is no more
  // than its reach (Radiance's avinsert: descend while size/2 > r1 × aa).
  const double aa2 = accuracy_ * accuracy_;
  const double reach2 = aa2 * record.radius_world[1] * record.radius_world[1];
  int depth = 0;
  double size = cube_size_world_;
  while (depth < kMaxDepth && size * 0.5 > record.radius_world[1] * accuracy_) {
    size *= 0.5;
    ++depth;
  }
  // The nodes of that level that the reuse region's box overlaps (2 or 3 per
  // axis), by the same comparisons as the lookup's walk, so that both sides
  // agree on the cell a point lies in. The margin covers the rounding of the
  // distance test and of pos ± reach; it stays under a quarter node, so that
  // a record never lands in more than 4 nodes per axis (a reach below the
  // scene's rounding, 2^-50 of it, may then be missed: no real record).
  std::array<std::int64_t, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    const double rounding = 1e-9 * std::sqrt(reach2) +
                            8 * std::numeric_limits<double>::epsilon() *
                                (std::abs(pos[a]) + std::abs(cube_min_world_[a]) + cube_size_world_);
    const double reach = std::sqrt(reach2) + std::min(rounding, 0.25 * size);
    lo[a] = cellIndex(a, pos[a] - reach, depth);
    hi[a] = cellIndex(a, pos[a] + reach, depth);
  }
  Slot hot;
  hot.reach2 = reach2, hot.record = stored, hot.position = record.position_world;
  hot.level = record.level, hot.weight = record.weight;
  for (std::int64_t ix = lo[0]; ix <= hi[0]; ++ix)
    for (std::int64_t iy = lo[1]; iy <= hi[1]; ++iy)
      for (std::int64_t iz = lo[2]; iz <= hi[2]; ++iz) {
        Node* node = root_;
        for (int d = depth - 1; d >= 0; --d) {
          const int branch = static_cast<int>(((ix >> d) & 1) | (((iy >> d) & 1) << 1) | (((iz >> d) & 1) << 2));
          node = &child(*node, branch);
        }
        append(*node, hot);
      }
}

double AmbientCache::interpolate(const Vec3& p_world, const Vec3& side_normal, const Vec3& shading_normal,
                                 int ambient_depth, double ray_weight, rad::Color& sum,
                                 const LeakTestFn* leak_test) const {
  // Angle limit: 10 degrees plus -aa radians, widened towards 90 degrees for
  // light rays, whose errors matter less (sumambient's weight^0.13 rule).
  double max_angle = 10.0 * kPi / 180.0 + accuracy_;
  if (ray_weight < 0.6) max_angle = (max_angle - kPi / 2) * std::pow(ray_weight, 0.13) + kPi / 2;
  const LookupContext ctx{p_world,  side_normal, shading_normal,    ambient_depth,
                          ray_weight, max_angle, accuracy_, min_radius_world_, leak_test};
  // The path of nodes holding P, root first; outside the cube, the nearest
  // cell (comparisons clamp), where the copies of any record reaching P are.
  std::array<const Node*, kMaxDepth + 1> path;
  std::array<double, kMaxDepth + 1> half_size;
  int levels = 0;
  const Node* node = root_;
  Vec3 corner = cube_min_world_;
  double size = cube_size_world_;
  for (;;) {
    path[levels] = node;
    half_size[levels] = size * 0.5;
    ++levels;
    const Node* kids = node->kids.load(std::memory_order_acquire);
    if (!kids || levels > kMaxDepth) break;
    size *= 0.5;
    int branch = 0;
    for (int a = 0; a < 3; ++a)
      if (p_world[a] > corner[a] + size) {
        corner[a] += size;
        branch |= 1 << a;
      }
    node = &kids[branch];
    __builtin_prefetch(node->chunks.load(std::memory_order_relaxed));
  }
  // Finest level first. Once finer records carry weight enough, the coarse
  // ones of a level are skipped, and so are all above it. Radiance judges
  // this per node, by the finer records under that node alone, so it may
  // still use a coarse record of a neighbouring node whose own subtree is
  // empty near P, where this walk does not (README, "Known limitations");
  // judging per node here would mean scanning every level.
  double wsum = 0.0;
  for (int k = levels - 1; k >= 0; --k) {
    if (k < levels - 1 && wsum >= 0.05 && half_size[k] * ctx.accuracy > ctx.min_radius) break;
    wsum += sumNode(*path[k], ctx, sum);
  }
  return wsum;
}

double AmbientCache::sumNode(const Node& node, const LookupContext& ctx, rad::Color& sum) const {
  double wsum = 0.0;
  const double aa2 = ctx.accuracy * ctx.accuracy, max_angle2 = ctx.max_angle * ctx.max_angle;
  // Newest first, as a push-front list would give them.
  for (const Chunk* c = node.chunks.load(std::memory_order_acquire); c; c = c->older) {
    if (c->older) __builtin_prefetch(c->older);
    const Slot* slots = c->slots();
    for (int i = std::min(c->claimed.load(std::memory_order_acquire), c->capacity) - 1; i >= 0; --i) {
      const Slot& h = slots[i];
      if (!h.ready.load(std::memory_order_acquire)) continue;  // being written
      // Cheapest test first: with r0 <= r1, delta_t^2 >= |P - Pi|^2 / r1^2, so a
      // record farther than aa*r1 fails the distance test below anyway.
      const Vec3 offset(ctx.p.x() - h.position[0], ctx.p.y() - h.position[1], ctx.p.z() - h.position[2]);
      if (offset.squaredNorm() >= h.reach2) continue;
      // Level rule: records from shallower calculations always, from the same
      // depth only if computed for a ray at least about as important.
      if (h.level > ctx.depth || (h.level == ctx.depth && h.weight < 0.9 * ctx.weight)) continue;
      const AmbientRecord& r = *h.record;
      const Vec3 n = r.normal.cast<double>();
      const double cos_n = ctx.side_normal.dot(n);
      if (cos_n <= 0.0) continue;
      const double delta_r2 = std::max(0.0, 2.0 - 2.0 * cos_n);  // ≈ angle², radians² (cos_n may round above 1)
      if (delta_r2 >= max_angle2) continue;
      const double above = offset.dot(n);
      if (above < -ctx.min_radius * ctx.accuracy) continue;  // P behind the record's tangent plane
      double t = above / r.radius_world[0];
      double delta_t2 = t * t;
      if (delta_t2 >= aa2) continue;
      const double du = offset.dot(r.u_axis.cast<double>()), dv = offset.dot(r.v_axis.cast<double>());
      t = du / r.radius_world[0];
      delta_t2 += t * t;
      t = dv / r.radius_world[1];
      delta_t2 += t * t;
      if (delta_t2 >= aa2) continue;
      if (r.corral && ctx.leak_test && ambientLeaks(r, ctx.p, ctx.side_normal, *ctx.leak_test)) continue;
      rad::Color value;
      if (!extrapolateAmbient(r, ctx.p, ctx.shading_normal, value)) continue;
      const double w = (1.0 - std::sqrt(delta_r2) / ctx.max_angle) * (1.0 - std::sqrt(delta_t2) / ctx.accuracy);
      sum += value * static_cast<float>(w);
      wsum += w;
    }
  }
  return wsum;
}

std::size_t AmbientCache::memoryBytes() const {
  return sizeof(*this) + sizeof(Node) * (1 + 8 * node_blocks_.load(std::memory_order_relaxed)) +
         chunk_bytes_.load(std::memory_order_relaxed) + sizeof(AmbientRecord) * size();
}

}  // namespace engine
