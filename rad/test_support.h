#pragma once
// Helpers for the rad unit tests: where ../shared is, and reading files.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace rad::testing {

inline std::filesystem::path sharedDir() { return CAPICT_SHARED_DIR; }

// Skips the current test, with a message, when ../shared is not there.
#define RAD_REQUIRE_SHARED(sub)                                                  \
  do {                                                                           \
    if (!std::filesystem::exists(::rad::testing::sharedDir() / (sub)))           \
      GTEST_SKIP() << "shared folder not found: " << ::rad::testing::sharedDir() \
                   << "/" << (sub) << " (tests that use ../shared skip)";        \
  } while (0)

inline std::vector<uint8_t> readBytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), {});
}

}  // namespace rad::testing
