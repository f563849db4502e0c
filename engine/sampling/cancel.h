#pragma once
// Stopping a render from outside it: the program's main() turns SIGINT,
// SIGTERM and SIGHUP into a flag (the signal's number), which the samplers
// poll before each tile; once it is set the remaining tiles are skipped and
// the run throws RenderCancelled, so that the program unwinds normally
// (finished scanlines already written, the ambient file synced whole).
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>

#include "engine/tracer.h"

namespace engine {

// 0 while the render may go on; otherwise the reason (a signal number).
using CancelFlag = std::atomic<int>;

class RenderCancelled : public std::runtime_error {
 public:
  explicit RenderCancelled(int reason) : std::runtime_error("render cancelled"), reason_(reason) {}
  int reason() const { return reason_; }

 private:
  int reason_;
};

inline void throwIfCancelled(const CancelFlag* flag) {
  if (flag == nullptr) return;
  if (const int reason = flag->load(std::memory_order_relaxed); reason != 0) throw RenderCancelled(reason);
}

// Runs `task` through `run` unless the flag is set (checked before each
// task); throws RenderCancelled afterwards if it was.
template <class Runner>
void runCancellable(const Runner& run, const CancelFlag* flag, std::size_t count,
                    const std::function<void(std::size_t)>& task) {
  throwIfCancelled(flag);
  if (flag == nullptr) {
    run(count, task);
    return;
  }
  run(count, [&](std::size_t k) {
    if (flag->load(std::memory_order_relaxed) == 0) task(k);
  });
  throwIfCancelled(flag);
}

// A ComponentTracer whose runTasks stops at the flag: capict's sampler runs
// every pass's tiles through it.
class CancellableTracer final : public ComponentTracer {
 public:
  CancellableTracer(const ComponentTracer& inner, const CancelFlag* flag) : inner_(inner), flag_(flag) {}
  std::optional<PrimaryHit> tracePrimary(const Ray& ray, const Sampler& sampler) const override {
    return inner_.tracePrimary(ray, sampler);
  }
  ComponentSample shadeComponents(const PrimaryHit& hit, ComponentMask mask) const override {
    return inner_.shadeComponents(hit, mask);
  }
  Components traceComponents(const Ray& ray, Sampler& sampler) const override {
    return inner_.traceComponents(ray, sampler);
  }
  void runTasks(std::size_t count, const std::function<void(std::size_t)>& task) const override {
    runCancellable([this](std::size_t n, const std::function<void(std::size_t)>& t) { inner_.runTasks(n, t); },
                   flag_, count, task);
  }

 private:
  const ComponentTracer& inner_;
  const CancelFlag* flag_;
};

}  // namespace engine
