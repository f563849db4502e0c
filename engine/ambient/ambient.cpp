#include "engine/ambient/ambient.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "engine/ambient/ambient_file.h"
#include "engine/ambient/ambient_hemisphere.h"
#include "rad/error.h"

namespace engine {

namespace {

// Fixed-point scale of the -aw log sum: exact, order-independent addition.
constexpr double kLogFixedScale = 4294967296.0;  // 2^32

// runTasks' widest wave: enough tasks for a few threads to share (their
// costs vary), few enough that concurrent tasks rarely redo each other's
// records. A constant, never the thread count, so the fill order is fixed.
constexpr std::size_t kMaxWave = 16;

}  // namespace

AmbientCalculator::AmbientCalculator(const RenderOptions& options, double scene_size_world,
                                     const Vec3& scene_min_world, std::string octree_name)
    : options_(options),
      accuracy_(std::max(0.0, options.ambient_accuracy)),
      scene_size_world_(scene_size_world),
      scene_min_world_(scene_min_world) {
  // Radiance's setambres(): minarad from -ar, maxarad 64× that but at most
  // a fifth of the scene; both kept away from zero.
  const int ar = std::max(0, options.ambient_resolution);
  if (ar <= 0) {
    min_radius_world_ = 0.0;
    max_radius_world_ = 0.2 * scene_size_world;
  } else {
    min_radius_world_ = scene_size_world / ar;
    max_radius_world_ = std::min(64.0 * min_radius_world_, 0.2 * scene_size_world);
  }
  if (min_radius_world_ <= kTiny) min_radius_world_ = 10.0 * kTiny;
  if (max_radius_world_ <= min_radius_world_) max_radius_world_ = 64.0 * min_radius_world_;

  if (accuracy_ <= kTiny) return;  // -aa 0: no cache, no file
  cache_ = std::make_unique<AmbientCache>(scene_min_world, scene_size_world, accuracy_, min_radius_world_);
  if (options.ambient_file.empty()) return;
  file_path_ = options.ambient_file;
  std::error_code ec;
  if (std::filesystem::exists(file_path_, ec)) {
    // Records of an earlier run seed this one; a corrupt tail is dropped
    // (rewritten on the next sync) as Radiance truncates it.
    const std::vector<AmbientRecord> loaded = readAmbientFile(file_path_);
    for (const AmbientRecord& r : loaded) store(r);
    log_saved_ = log_.size();
  } else {
    std::ofstream out(file_path_, std::ios::binary);
    if (!out)
      throw rad::IoError(rad::FileLoc{file_path_},
                         std::string("cannot create ambient file: ") + std::strerror(errno));
    writeAmbientHeader(out, options_, octree_name);
    out.flush();
    if (!out) throw rad::IoError(rad::FileLoc{file_path_}, "write error");
  }
}

AmbientCalculator::~AmbientCalculator() {
  try {
    sync();
  } catch (...) {
    // A destructor cannot report; callers that care call sync() first.
  }
}

void AmbientCalculator::sync() const {
  if (file_path_.empty()) return;
  std::lock_guard lock(log_mutex_);
  if (log_saved_ == log_.size()) return;
  std::ofstream out(file_path_, std::ios::binary | std::ios::app);
  for (std::size_t i = log_saved_; i < log_.size(); ++i) writeAmbientRecord(out, log_[i]);
  out.flush();
  if (!out) throw rad::IoError(rad::FileLoc{file_path_}, "write error");
  log_saved_ = log_.size();
}

std::vector<AmbientRecord> AmbientCalculator::records() const {
  std::lock_guard lock(log_mutex_);
  return log_;
}

std::size_t AmbientCalculator::memoryBytes() const {
  if (!cache_) return 0;
  std::lock_guard lock(log_mutex_);
  return cache_->memoryBytes() + log_.capacity() * sizeof(AmbientRecord);
}

void AmbientCalculator::runTasks(std::size_t count, const std::function<void(std::size_t)>& task) const {
  if (!cache_ || !options_.ambient_ordered_fill) {
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) { task(k); });
    return;
  }
  // Sets the thread's current task for the duration of one task body, and
  // puts back what was there (null), also when the body throws.
  class Scope {
   public:
    Scope(TaskRecords*& slot, TaskRecords* records) : slot_(slot), previous_(slot) { slot_ = records; }
    ~Scope() { slot_ = previous_; }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    TaskRecords*& slot_;
    TaskRecords* previous_;
  };
  std::vector<TaskRecords> wave_records;
  std::size_t wave = 1;
  for (std::size_t begin = 0; begin < count; begin += wave, wave = std::min(2 * wave, kMaxWave)) {
    const std::size_t end = std::min(count, begin + wave);
    wave_records.clear();
    wave_records.resize(end - begin);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(begin, end, 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t k = r.begin(); k != r.end(); ++k) {
            const Scope scope(current_task_.local(), &wave_records[k - begin]);
            task(k);
          }
        },
        tbb::simple_partitioner());
    for (const TaskRecords& t : wave_records)
      for (const AmbientRecord& rec : t.made) store(rec);
  }
}

void AmbientCalculator::addRecord(const AmbientRecord& record) const { store(record); }

void AmbientCalculator::store(const AmbientRecord& record) const {
  if (!cache_ || !(record.radius_world[0] > kTiny)) return;
  cache_->insert(record);
  const double b = rad::brightness(record.value);
  if (b > kTiny) {
    log_sum_fixed_.fetch_add(std::llround(std::log(b) * kLogFixedScale), std::memory_order_relaxed);
    log_count_.fetch_add(1, std::memory_order_relaxed);
  }
  std::lock_guard lock(log_mutex_);
  log_.push_back(record);
}

rad::Color AmbientCalculator::fallback() const {
  // -av, or with -aw its blend with the geometric mean of the cached values
  // times the average reflectance (the values they would reflect onwards).
  const rad::Color& av = options_.ambient_value;
  const std::uint32_t count = log_count_.load(std::memory_order_relaxed);
  if (options_.ambient_value_weight <= 0 || count == 0) return av;
  const double log_sum = static_cast<double>(log_sum_fixed_.load(std::memory_order_relaxed)) / kLogFixedScale;
  const double log_absorb = std::log(1.0 - kAverageReflectance);
  const double aw = options_.ambient_value_weight;
  const double l = rad::brightness(av);
  if (l > kTiny) {
    const double d = std::exp((std::log(l) * aw + log_sum + log_absorb * count) / (aw + count)) / l;
    return av * static_cast<float>(d);
  }
  const float grey = static_cast<float>(std::exp(log_sum / count + log_absorb));
  return {grey, grey, grey};
}

rad::Color AmbientCalculator::ambient(const AmbientQuery& q, Sampler& sampler, AmbientTraceFn trace,
                                      double* variance, const LeakTestFn* leak_test) const {
  if (variance) *variance = 0.0;
  if (options_.ambient_divisions <= 0 || q.ambient_depth >= options_.ambient_bounces || q.excluded)
    return fallback();
  const double rdot = q.shading_normal_world.dot(q.surface_normal_world);
  const int sgn = rdot < 0.0 ? -1 : 1;  // -1: diffuse transmission, back hemisphere
  const HemisphereSettings settings{options_.ambient_divisions,
                                    options_.ambient_supersamples,
                                    accuracy_,
                                    options_.min_weight,
                                    min_radius_world_,
                                    max_radius_world_,
                                    10.0 * scene_size_world_ + 1000.0};

  if (!cache_) {  // -aa 0: a fresh estimate every time
    const bool tilted = sgn * rdot < 0.9999;
    const HemisphereResult h = sampleHemisphere(settings, q, sgn, q.ray_weight * sgn, q.coefficient, q.coefficient,
                                                false, tilted, sampler, trace);
    if (h.status == 0) return fallback();
    rad::Color a = h.value;
    if (variance) *variance = h.variance;
    if (h.status > 0 && tilted) {  // bump-mapped normal: rotate the estimate
      const Vec3 axis = q.surface_normal_world.cross(q.shading_normal_world);
      const double d = 1.0 + sgn * axis.dot(h.direction_gradient[0] * h.u_axis + h.direction_gradient[1] * h.v_axis);
      if (d >= 0.05) {
        a *= static_cast<float>(d);
        if (variance) *variance *= d * d;
      }
    }
    return a;
  }

  const Vec3 side_normal = sgn * q.surface_normal_world;
  // Inside runTasks: the shared records, then the task's own (each walk
  // with its own coarse-level rule: the sum is the same whatever the
  // threads, though not quite the one walk over both would give).
  TaskRecords* const task = options_.ambient_ordered_fill ? current_task_.local() : nullptr;
  rad::Color sum;
  double wsum =
      cache_->interpolate(q.point_world, side_normal, q.shading_normal_world, q.ambient_depth, q.ray_weight, sum,
                          leak_test);
  if (task && task->cache)
    wsum += task->cache->interpolate(q.point_world, side_normal, q.shading_normal_world, q.ambient_depth,
                                     q.ray_weight, sum, leak_test);
  if (wsum > kTiny) return sum * static_cast<float>(1.0 / wsum);

  // A new value: its divisions follow W = 0.5^depth, the assumed average
  // reflectance of the bounces above it, unless the ray is far lighter.
  double w = std::pow(kAverageReflectance, q.ambient_depth);
  if (q.ray_weight < 0.1 * w) w = 1.25 * q.ray_weight;
  const rad::Color avg(kAverageReflectance, kAverageReflectance, kAverageReflectance);
  const HemisphereResult h = sampleHemisphere(settings, q, sgn, w * sgn, avg, avg, true, true, sampler, trace);
  if (h.status == 0) return fallback();
  if (h.status < 0 || !(h.radius_world[0] > kTiny)) return h.value;  // used, not cached

  AmbientRecord rec;
  rec.position_world = {static_cast<float>(q.point_world.x()), static_cast<float>(q.point_world.y()),
                        static_cast<float>(q.point_world.z())};
  rec.setAxes(side_normal, h.u_axis);
  rec.level = q.ambient_depth;
  rec.weight = static_cast<float>(w);
  rec.radius_world = {static_cast<float>(h.radius_world[0]), static_cast<float>(h.radius_world[1])};
  rec.position_gradient = {static_cast<float>(h.position_gradient[0]), static_cast<float>(h.position_gradient[1])};
  rec.direction_gradient = {static_cast<float>(h.direction_gradient[0]), static_cast<float>(h.direction_gradient[1])};
  rec.corral = h.corral;
  rec.value = h.value;
  if (!frozen_.load(std::memory_order_relaxed)) {
    if (!task) {
      store(rec);
    } else if (rec.radius_world[0] > kTiny) {  // what store() would keep
      if (!task->cache)
        task->cache = std::make_unique<AmbientCache>(scene_min_world_, scene_size_world_, accuracy_, min_radius_world_);
      task->cache->insert(rec);
      task->made.push_back(rec);
    }
  }
  if (side_normal.dot(q.shading_normal_world) < 0.9999) {  // textured: extrapolate to the shading normal
    rad::Color a;
    extrapolateAmbient(rec, q.point_world, q.shading_normal_world, a);
    return a;
  }
  return h.value;
}

}  // namespace engine
