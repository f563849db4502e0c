#pragma once
// Storage for a scene's names and arguments: large blocks that never move,
// so that objects can hold views into them and growing the scene never
// copies what is already read (bench/scene_parse_bench measures what a
// large scene takes).
#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace parser {

template <class T>
class Arena {
 public:
  // n elements, left uninitialized for the caller to fill.
  std::span<T> allocate(std::size_t n) {
    if (n > capacity_ - used_) {
      const std::size_t size = n > kBlock ? n : kBlock;
      blocks_.push_back(std::make_unique_for_overwrite<T[]>(size));
      used_ = 0;
      capacity_ = size;
    }
    T* p = blocks_.back().get() + used_;
    used_ += n;
    return {p, n};
  }

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 16;
  std::vector<std::unique_ptr<T[]>> blocks_;
  std::size_t used_ = 0;
  std::size_t capacity_ = 0;
};

// The arenas of one stream of objects.
struct ArenaSet {
  Arena<double> reals;
  Arena<char> chars;
  Arena<std::string_view> strings;

  // A copy of `s` that lasts as long as the arenas.
  std::string_view save(std::string_view s) {
    if (s.empty()) return {};
    auto span = chars.allocate(s.size());
    std::copy(s.begin(), s.end(), span.begin());
    return {span.data(), s.size()};
  }
};

}  // namespace parser
