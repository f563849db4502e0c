#pragma once
// Per-pixel random numbers. Each pixel sample gets its own stream, derived
// from (seed, pixel index, sample index) alone, so that pictures do not depend
// on the number of threads or on the order in which pixels are computed.
#include <cstdint>

namespace engine {

class Sampler {
 public:
  Sampler(std::uint64_t seed, std::uint64_t pixel, std::uint32_t sample = 0) {
    state_ = mix(seed ^ mix(pixel * 0x9E3779B97F4A7C15ull + sample));
    inc_ = (mix(pixel + 0x632BE59BD9B4E019ull * (sample + 1)) << 1) | 1u;
    next32();
  }

  // An independent stream derived from this one's current state and `tag`,
  // leaving this one unchanged: lets each component of a pixel draw its own
  // numbers whatever else is computed.
  Sampler fork(std::uint32_t tag) const {
    Sampler s = *this;
    s.state_ = mix(state_ ^ mix(0xD1B54A32D192ED03ull * (tag + 1)));
    s.inc_ = (mix(inc_ + tag) << 1) | 1u;
    s.next32();
    return s;
  }

  // Uniform in [0, 1).
  double next1D() {
    const std::uint64_t hi = next32(), lo = next32();
    return static_cast<double>(((hi << 21) ^ lo) & ((1ull << 53) - 1)) * 0x1p-53;
  }
  std::uint32_t next32() {
    // PCG32 (O'Neill 2014): small state, good statistics, cheap to seed.
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {  // splitmix64's finaliser
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_ = 0, inc_ = 1;
};

}  // namespace engine
