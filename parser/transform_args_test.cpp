// Unit tests of the shared reader of transform arguments.
#include "parser/transform_args.h"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace parser {
namespace {

using Kind = TransformStep::Kind;

std::size_t parse(const std::vector<std::string_view>& words, std::vector<TransformStep>& steps) {
  steps.clear();
  return parseTransformSteps(words, steps);
}

TEST(TransformArgs, ReadsEveryOptionInOrder) {
  std::vector<TransformStep> s;
  ASSERT_EQ(parse({"-t", "1", "2", "3", "-rz", "30", "-s", "2", "-my", "-i", "3", "-rx", "-5"}, s), 13u);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0].kind, Kind::kTranslate);
  EXPECT_EQ(s[0].values, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(s[1].kind, Kind::kRotate);
  EXPECT_EQ(s[1].axis, 2);
  EXPECT_EQ(s[1].values[0], 30.0);
  EXPECT_EQ(s[2].kind, Kind::kScale);
  EXPECT_EQ(s[2].values[0], 2.0);
  EXPECT_EQ(s[3].kind, Kind::kMirror);
  EXPECT_EQ(s[3].axis, 1);
  EXPECT_EQ(s[4].kind, Kind::kRepeat);
  EXPECT_EQ(s[4].count, 3);
  EXPECT_EQ(s[5].axis, 0);
  EXPECT_EQ(s[5].values[0], -5.0);
}

TEST(TransformArgs, StopsWhereTheTransformEnds) {
  std::vector<TransformStep> s;
  EXPECT_EQ(parse({"-rz", "30", "chair.rad"}, s), 2u);
  EXPECT_EQ(parse({"-t", "1", "2"}, s), 0u);             // too few numbers
  EXPECT_EQ(parse({"-t", "1", "x", "3"}, s), 0u);        // not a number
  EXPECT_EQ(parse({"-s", "0", "-t", "1", "1", "1"}, s), 0u);  // a zero scale ends it
  EXPECT_EQ(parse({"-rw", "30"}, s), 0u);
  EXPECT_EQ(parse({"-tx", "1", "2", "3"}, s), 0u);
  EXPECT_EQ(parse({"-i", "2.5"}, s), 0u);                // -i takes an integer
  EXPECT_EQ(parse({"-s", "2 ", "-mz"}, s), 3u);          // blanks after a number, as badarg() allows
  EXPECT_EQ(parse({}, s), 0u);
}

}  // namespace
}  // namespace parser
