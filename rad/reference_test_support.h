#pragma once
// For the unit tests that compare with numbers real Radiance computed
// (rad/testdata/radiance, see its README): where they are, and reading them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rad/error.h"

namespace rad::testing {

inline std::filesystem::path radianceReference(const std::string& name) {
  return std::filesystem::path(CAPICT_RAD_TESTDATA) / "radiance" / name;
}

// The rows of numbers of a reference output ("x y r g b" per line).
inline std::vector<std::vector<double>> readReferenceRows(const std::string& name) {
  std::ifstream in(radianceReference(name));
  EXPECT_TRUE(in) << "missing reference file " << radianceReference(name);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::vector<double> row;
    for (double v = 0; words >> v;) row.push_back(v);
    if (!row.empty()) rows.push_back(std::move(row));
  }
  return rows;
}

// The whole text of a reference input.
inline std::string readReferenceText(const std::string& name) {
  std::ifstream in(radianceReference(name), std::ios::binary);
  EXPECT_TRUE(in) << "missing reference file " << radianceReference(name);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The message of the FormatError that reading `text` with `reader(text,
// file_name)` throws, or "(accepted)".
template <class Reader>
std::string formatErrorOf(Reader reader, const std::string& text, const std::string& file_name) {
  try {
    (void)reader(text, file_name);
  } catch (const FormatError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace rad::testing
