#include "engine/shell/depth_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <cstring>
#include <iterator>
#include <vector>

#include "rad/error.h"

namespace engine {
namespace {

std::vector<float> readFloats(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<float> v(bytes.size() / sizeof(float));
  if (!v.empty()) std::memcpy(v.data(), bytes.data(), v.size() * sizeof(float));  // memcpy takes no null pointers
  return v;
}

TEST(DepthWriter, WritesRowsAndKeepsRecoveredOnes) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("depth_test." + std::to_string(::getpid()) + ".z")).string();
  {
    DepthWriter w(path, 3, 0);
    const float rows[6] = {1, 2, 3, 4, 5, 6};
    w.writeRows(rows, 2);
    w.close();
  }
  EXPECT_EQ(readFloats(path), (std::vector<float>{1, 2, 3, 4, 5, 6}));
  {
    // Going on after one recovered row: the second is replaced.
    DepthWriter w(path, 3, 1);
    const float row[3] = {7, 8, 9};
    w.writeRows(row, 1);
  }
  EXPECT_EQ(readFloats(path), (std::vector<float>{1, 2, 3, 7, 8, 9}));
  // Fewer rows than the recovered picture: refused.
  EXPECT_THROW(DepthWriter(path, 3, 3), rad::FormatError);
  // A fresh render drops everything.
  { DepthWriter w(path, 3, 0); }
  EXPECT_TRUE(readFloats(path).empty());
  std::filesystem::remove(path);
  EXPECT_THROW(DepthWriter("/nonexistent-dir/x.z", 3, 0), rad::IoError);
}

}  // namespace
}  // namespace engine
