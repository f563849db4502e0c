#include "engine/sampling/cancel.h"

#include <gtest/gtest.h>

#include <vector>

namespace engine {
namespace {

// Runs tasks in order, one at a time.
void serial(std::size_t count, const std::function<void(std::size_t)>& task) {
  for (std::size_t k = 0; k < count; ++k) task(k);
}

TEST(Cancel, RunsEverythingWhileTheFlagIsClear) {
  CancelFlag flag{0};
  int ran = 0;
  runCancellable(serial, &flag, 5, [&](std::size_t) { ++ran; });
  EXPECT_EQ(ran, 5);
  runCancellable(serial, nullptr, 3, [&](std::size_t) { ++ran; });
  EXPECT_EQ(ran, 8);
}

TEST(Cancel, SkipsTheRestAndThrowsOnceSet) {
  CancelFlag flag{0};
  std::vector<std::size_t> ran;
  try {
    runCancellable(serial, &flag, 10, [&](std::size_t k) {
      ran.push_back(k);
      if (k == 3) flag = 15;  // a signal arrives during task 3
    });
    FAIL() << "no RenderCancelled";
  } catch (const RenderCancelled& c) {
    EXPECT_EQ(c.reason(), 15);
  }
  EXPECT_EQ(ran, (std::vector<std::size_t>{0, 1, 2, 3}));
  // Already set: nothing runs.
  EXPECT_THROW(runCancellable(serial, &flag, 2, [&](std::size_t) { FAIL(); }), RenderCancelled);
}

}  // namespace
}  // namespace engine
