#include "pfilt/options.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rad/error.h"

namespace pfilt {
namespace {

Options parse(std::vector<std::string> args) {
  args.insert(args.begin(), "pfilt");
  return parseOptions(args);
}

std::string errorOf(std::vector<std::string> args) {
  try {
    parse(std::move(args));
  } catch (const rad::FormatError& e) {
    return e.what();
  }
  return "";
}

TEST(Options, Defaults) {
  const Options o = parse({});
  EXPECT_EQ(o.input, "-");
  EXPECT_FALSE(o.single_pass);
  EXPECT_EQ(o.radius, 0.0);
  EXPECT_EQ(o.hot_level, 100.0);
  EXPECT_EQ(o.star_spread, 1e-4);
  EXPECT_EQ(o.lamp_table, "lamp.tab");
  EXPECT_EQ(o.command_line, std::vector<std::string>{"pfilt"});
}

TEST(Options, SizesAsCountOrRatio) {
  Options o = parse({"-x", "/2", "-y", "300"});
  EXPECT_EQ(o.x.count, 0);
  EXPECT_DOUBLE_EQ(o.x.ratio, 0.5);
  EXPECT_EQ(o.y.count, 300);
  // A later ratio replaces an earlier count.
  o = parse({"-x", "300", "-x", "/4"});
  EXPECT_EQ(o.x.count, 0);
  EXPECT_DOUBLE_EQ(o.x.ratio, 0.25);
}

TEST(Options, ExposureIsCumulativeAndSignedMeansStops) {
  const Options o = parse({"-e", "2", "-e", "-1", "-er", "+1", "-eb", ".5"});
  EXPECT_FLOAT_EQ(o.exposure[0], 2.f);  // 2 * 2^-1 * 2^1
  EXPECT_FLOAT_EQ(o.exposure[1], 1.f);
  EXPECT_FLOAT_EQ(o.exposure[2], .5f);
}

TEST(Options, ThresholdGivesDefaultRadiusOnlyIfUnset) {
  EXPECT_DOUBLE_EQ(parse({"-m", ".25"}).radius, 0.6);
  EXPECT_DOUBLE_EQ(parse({"-r", "1", "-m", ".25"}).radius, 1.0);
  EXPECT_DOUBLE_EQ(parse({"-m", ".25", "-r", "2"}).radius, 2.0);
  const Options b = parse({"-m", ".25", "-b"});
  EXPECT_EQ(b.radius, 0.0);
  EXPECT_EQ(b.threshold, 0.0);
}

TEST(Options, TogglesAndPasses) {
  const Options o = parse({"-1", "-c", "-a", "-a", "-n", "7", "-t", "warm white"});
  EXPECT_TRUE(o.single_pass);
  EXPECT_TRUE(o.correct_aspect);
  EXPECT_FALSE(o.average_hot);
  EXPECT_EQ(o.star_lines, 3);
  EXPECT_EQ(o.lamp_type, "warm white");
  EXPECT_FALSE(parse({"-1", "-2"}).single_pass);
}

TEST(Options, FileEndsOptionsAndIsNotInCommandLine) {
  const Options o = parse({"-x", "/2", "in.hdr"});
  EXPECT_EQ(o.input, "in.hdr");
  EXPECT_EQ(o.command_line, (std::vector<std::string>{"pfilt", "-x", "/2"}));
}

TEST(Options, Errors) {
  EXPECT_EQ(errorOf({"-q"}), "unknown option: -q");
  EXPECT_EQ(errorOf({"-ex", "2"}), "unknown option: -ex");
  EXPECT_EQ(errorOf({"-"}), "unknown option: -");
  EXPECT_EQ(errorOf({"-x"}), "missing argument for -x");
  EXPECT_EQ(errorOf({"-x", "abc"}), "bad value for -x: \"abc\"");
  EXPECT_EQ(errorOf({"-x", "12px"}), "bad value for -x: \"12px\"");
  EXPECT_EQ(errorOf({"-y", "/0"}), "bad value for -y: \"/0\"");
  EXPECT_EQ(errorOf({"-r", ""}), "bad value for -r: \"\"");
  EXPECT_EQ(errorOf({"-e", "0"}), "exposure out of range");
  EXPECT_EQ(errorOf({"-e", "+100"}), "exposure out of range");
  EXPECT_EQ(errorOf({"a.hdr", "b.hdr"}), "bad # file arguments");
}

TEST(Options, StrictNumbers) {
  EXPECT_DOUBLE_EQ(parseReal("+1.5", "-e"), 1.5);
  EXPECT_DOUBLE_EQ(parseReal(".6", "-r"), 0.6);
  EXPECT_DOUBLE_EQ(parseReal("1e-3", "-s"), 1e-3);
  EXPECT_THROW(parseReal("nan", "-s"), rad::FormatError);
  EXPECT_THROW(parseReal("1.0.0", "-s"), rad::FormatError);
  EXPECT_EQ(parseInt("42", "-n"), 42);
  EXPECT_THROW(parseInt("4.2", "-n"), rad::FormatError);
}

}  // namespace
}  // namespace pfilt
