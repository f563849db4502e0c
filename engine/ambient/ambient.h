#pragma once
// rpict's ambient (indirect diffuse) calculation: Radiance's multambient()
// with its irradiance cache, the -aa 0 pure Monte Carlo estimate and the
// -av/-aw fallback (rpict-options.md §7). The tracer calls
// AmbientCalculator::ambient() wherever Radiance calls multambient()
// (scene-format.md §4.1 step 10) and multiplies the result by the diffuse
// coefficient itself.
//
// Hemisphere samples are traced through a callback the tracer provides, so
// this module knows nothing of geometry or materials; its unit tests plug in
// analytic environments.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "engine/ambient/ambient_cache.h"
#include "engine/function_view.h"
#include "engine/ray.h"
#include "engine/render_options.h"
#include "engine/sampler.h"
#include "rad/color.h"

namespace engine {

// What multambient() needs to know about the surface point being shaded.
struct AmbientQuery {
  Vec3 point_world;
  // Radiance's `ron`: the unperturbed unit normal, flipped to face the ray
  // that arrived. The cache and the hemisphere are built around it.
  Vec3 surface_normal_world;
  // The (possibly perturbed) unit normal passed to multambient(): on the ray's
  // side for reflection, on the far side (-n) for diffuse transmission. Its
  // side relative to surface_normal_world picks the hemisphere sampled; its
  // tilt from it applies the rotational gradient (textures).
  Vec3 shading_normal_world;
  // The colour the result will multiply (diffuse reflectance or transmittance).
  // Only -aa 0 uses it: it sets the sample rays' weights and the -lw cap.
  rad::Color coefficient{1.f, 1.f, 1.f};
  double ray_weight = 1.0;  // Radiance's rweight of the ray that hit the point
  // How many ambient calculations are in progress above this ray (Radiance's
  // rdepth): 0 for eye rays and their specular descendants, depth+1 for every
  // ray spawned (directly or not) by an ambient sample at `depth`.
  int ambient_depth = 0;
  // The surface's modifier fails -ae/-ai (the tracer decides): use -av only.
  bool excluded = false;
};

// One hemisphere sample ray for the tracer to trace.
struct AmbientSampleRay {
  Ray ray;  // origin at the query point, unit direction in the sampled hemisphere
  // The coefficient to give rayorigin(): the child's weight is the parent's
  // times its largest channel, and -lw/-lr/roulette decide on that weight.
  // It is NOT applied to the returned radiance.
  rad::Color coefficient;
  double parent_weight = 1.0;   // the query's ray weight, for convenience
  bool transmitted = false;     // TAMBIENT (back side) instead of RAMBIENT
  int ambient_depth = 1;        // the query's depth + 1: give it to every descendant
};

struct AmbientSampleResult {
  // Radiance along the ray, multiplied by the Russian-roulette boost when the
  // tracer applied one (so that the estimate stays unbiased).
  rad::Color radiance;
  double distance_world = kHuge;  // Radiance's raydistance(): kHuge (or more) for misses
  bool traced = false;           // false when rayorigin() refused the ray (-lw, -lr, roulette)
};

// The tracer's sample callback: one indirect call per ambient sample ray.
using AmbientTraceFn = FunctionView<AmbientSampleResult(const AmbientSampleRay&)>;

// Radiance's AVGREFL: the reflectance assumed for cached values' weights.
inline constexpr double kAverageReflectance = 0.5;

class AmbientCalculator {
 public:
  // `scene_size_world` and `scene_min_world`: the octree cube (size and lower
  // corner), which sets minarad/maxarad and bounds the cache. With
  // options.ambient_file set and -aa > 0 the file is read (its records seed
  // the cache) or created; `octree_name` goes into a new file's header.
  // Throws rad::IoError for a file that cannot be read or created,
  // rad::FormatError for one that is not a compatible ambient file.
  AmbientCalculator(const RenderOptions& options, double scene_size_world, const Vec3& scene_min_world,
                    std::string octree_name = {});
  ~AmbientCalculator();  // appends unsaved records to the -af file (errors ignored; call sync() to see them)
  AmbientCalculator(const AmbientCalculator&) = delete;
  AmbientCalculator& operator=(const AmbientCalculator&) = delete;

  // multambient() without the coefficient: the indirect term is
  // query.coefficient × ambient(...). Thread-safe and re-entrant (the callback
  // may shade surfaces that call ambient() again at a deeper ambient depth).
  // `variance`, when given, gets the variance of the result's brightness as
  // a Monte Carlo estimate: the hemisphere's at -aa 0, 0 for cached values
  // and the -av fallback (their errors do not change from pixel to pixel).
  // `leak_test`, when given, is the tracer's wall test for records that
  // flagged a nearby occluder (Radiance's leak guard, ambientLeaks()).
  rad::Color ambient(const AmbientQuery& query, Sampler& sampler, AmbientTraceFn trace, double* variance = nullptr,
                     const LeakTestFn* leak_test = nullptr) const;

  // Runs task(0) .. task(count - 1) on the threads, so that the cache fills
  // in an order fixed by the task numbers alone (with -ao on and a cache;
  // otherwise a plain parallel loop, records published as they are made).
  // Tasks run in waves of consecutive numbers (1, 2, 4, 8, then 16 at a
  // time: the first waves start from an emptier cache, where concurrent
  // tasks would duplicate each other's records most). During a wave the
  // shared cache does not change: each task looks up the shared records plus
  // its own and keeps the records it makes to itself; after the wave they
  // are published in task order, then creation order. A task must run on
  // one thread from start to end and be a pure function of the cache it
  // sees (its cells' values depend on their cells alone), the order of cells
  // within it fixed; then the picture and the -af file do not depend on the
  // thread count. Not re-entrant: a task must not call runTasks.
  void runTasks(std::size_t count, const std::function<void(std::size_t)>& task) const;

  // Appends the records computed since the last sync to the -af file (no-op
  // without one). Throws rad::IoError on write errors.
  void sync() const;

  // Freezes the cache: new values are still computed where needed but no
  // longer stored, and the -aw average stops moving. With the cache filled
  // by a deterministic first pass, the rest of a picture then no longer
  // depends on the thread count or the pixel order.
  void setFrozen(bool frozen) { frozen_.store(frozen, std::memory_order_relaxed); }

  std::size_t cacheSize() const { return cache_ ? cache_->size() : 0; }
  // The octree with its records plus the storage-order copy kept for -af.
  std::size_t memoryBytes() const;
  double minRadius() const { return min_radius_world_; }
  double maxRadius() const { return max_radius_world_; }

  // Records in the order they were stored (file records first).
  std::vector<AmbientRecord> records() const;
  // Inserts a record as if it had been computed (tests, file loading).
  void addRecord(const AmbientRecord& record) const;

 private:
  rad::Color fallback() const;
  void store(const AmbientRecord& record) const;

  // The records a task of runTasks makes, kept from the other tasks until
  // its wave ends: its own small cache for its lookups, and the records in
  // creation order for publishing.
  struct TaskRecords {
    std::unique_ptr<AmbientCache> cache;  // made with the first record
    std::vector<AmbientRecord> made;
  };

  RenderOptions options_;
  double accuracy_;            // -aa, clamped at 0
  double scene_size_world_;    // the octree cube's side
  double min_radius_world_;    // minarad
  double max_radius_world_;    // maxarad
  Vec3 scene_min_world_;       // the octree cube's lower corner
  std::unique_ptr<AmbientCache> cache_;  // null for -aa 0
  // The task each thread is running inside runTasks (null outside one).
  mutable tbb::enumerable_thread_specific<TaskRecords*> current_task_{nullptr};
  std::atomic<bool> frozen_{false};

  // The -aw average: sum of ln(brightness) in fixed point so that the sum
  // does not depend on the order in which threads add to it.
  mutable std::atomic<std::int64_t> log_sum_fixed_{0};
  mutable std::atomic<std::uint32_t> log_count_{0};

  // Every stored record in storage order, for -af and records(); a lock is
  // fine here since storing happens once per hundreds of traced rays.
  mutable std::mutex log_mutex_;
  mutable std::vector<AmbientRecord> log_;
  mutable std::size_t log_saved_ = 0;
  std::string file_path_;
};

}  // namespace engine
