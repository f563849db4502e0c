#pragma once
// What the pattern and mesh conformance tests share: tpict run on a scene of
// ours in its folder, direct only and deterministic, against the picture
// real rpict made of it (NAME_rpict.hdr beside NAME.rad, make_references.sh
// there): the mean luminance within 1% and no fewer pixels within 5% than
// rpict against itself under other random numbers, minus one point.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>

#include "tests/conformance_support.h"

namespace conformance {

struct RpictScene {
  const char* name;
  double rpict_within5;  // rpict -u+ against the reference (make_references.sh; the lowest of three runs)
};

inline void PrintTo(const RpictScene& s, std::ostream* os) { *os << s.name; }

// Renders folder/NAME.rad with `tpict` and `options` (view and rendering
// options), RAYPATH unset (the folder, then the toolchain's own library), and
// compares with `pcompare`.
inline void expectMatchesRpict(const std::filesystem::path& folder, const RpictScene& s, const std::string& options,
                               const std::string& tpict, const std::string& pcompare) {
  namespace fs = std::filesystem;
  const fs::path out =
      fs::temp_directory_path() / ("tpict_" + folder.filename().string() + "_" + s.name + "_" + std::to_string(::getpid()) + ".hdr");
  const std::string render = "cd '" + folder.string() + "' && env -u RAYPATH '" + tpict + "' " + options + " " +
                             s.name + ".rad > '" + out.string() + "'";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  const std::string text = commandOutput("'" + pcompare + "' '" + out.string() + "' '" +
                                         (folder / (std::string(s.name) + "_rpict.hdr")).string() + "'");
  fs::remove(out);
  const double mean_ratio = field(text, "mean_ratio");
  const double within5 = field(text, "within0.05");
  std::printf("%s: mean_ratio=%.4f within5=%.4f (pass >= %.4f)\n", s.name, mean_ratio, within5, s.rpict_within5 - 0.01);
  ::testing::Test::RecordProperty("mean_ratio", std::to_string(mean_ratio));
  ::testing::Test::RecordProperty("within5", std::to_string(within5));
  EXPECT_NEAR(mean_ratio, 1.0, 0.01) << text;
  EXPECT_GE(within5, s.rpict_within5 - 0.01) << text;
}

}  // namespace conformance
