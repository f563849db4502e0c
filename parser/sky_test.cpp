// gensky and gendaylit in-process: scenes with inline sky commands parse
// with no shell (so without Radiance installed), their objects carry the
// values real gensky and gendaylit print for the same command lines (the
// numbers below are theirs, from tests/data/sky/*.expected), and their
// errors are located at the command.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "parser/gendaylit.h"
#include "parser/gensky.h"
#include "parser/scene.h"

namespace parser {
namespace {

using ::testing::HasSubstr;

ParseOptions noShell() {
  ParseOptions opt;
  opt.commands.policy = CommandPolicy::no_shell;
  return opt;
}

std::vector<double> reals(const Object& o) { return {o.reals.begin(), o.reals.end()}; }

void expectNear(const std::vector<double>& ours, const std::vector<double>& theirs) {
  ASSERT_EQ(ours.size(), theirs.size());
  for (std::size_t i = 0; i < ours.size(); ++i)
    EXPECT_NEAR(ours[i], theirs[i], 1e-4 * std::abs(theirs[i]) + 1e-6) << "argument " << i + 1;
}

constexpr const char* kSkyGlow =
    "skyfunc glow skyglow\n0\n0\n4 .99 .99 1.1 0\n"
    "skyglow source sky\n0\n0\n4 0 0 1 180\n";

TEST(InlineSky, GenskyRunsInProcess) {
  const Scene s = parseText(std::string("!gensky 3 21 12 +s\n") + kSkyGlow, "sky.rad", noShell());
  ASSERT_EQ(s.objects().size(), 5u);
  const Object& light = s.objects()[0];
  EXPECT_EQ(light.type, Type::light);
  EXPECT_EQ(light.name, "solar");
  expectNear(reals(light), {6.919e+06, 6.919e+06, 6.919e+06});
  const Object& sun = s.objects()[1];
  EXPECT_EQ(sun.type, Type::source);
  EXPECT_EQ(s.modifierName(sun.modifier), "solar");
  expectNear(reals(sun), {0.067850, -0.617254, 0.783832, 0.5});
  const Object& sky = s.objects()[2];
  EXPECT_EQ(sky.type, Type::brightfunc);
  EXPECT_EQ(sky.name, "skyfunc");
  ASSERT_EQ(sky.strings.size(), 2u);
  EXPECT_EQ(sky.strings[0], "skybr");
  EXPECT_EQ(sky.strings[1], "skybright.cal");
  expectNear(reals(sky), {1, 1.158e+01, 2.374e+01, 6.922e-01, 0.067850, -0.617254, 0.783832});
  // The scene's own glow uses the generated function.
  EXPECT_EQ(s.objects()[3].modifier, 2);
  EXPECT_THAT(s.location(sky), HasSubstr("sky.rad:1: output of '!gensky 3 21 12 +s'"));
}

TEST(InlineSky, GenskyOvercastHasNoSun) {
  const Scene s = parseText("!gensky 3 21 12 -c\n", "sky.rad", noShell());
  ASSERT_EQ(s.objects().size(), 1u);
  EXPECT_EQ(s.objects()[0].type, Type::brightfunc);
  expectNear(reals(s.objects()[0]), {2, 3.381e+01, 5.260e+00});
}

TEST(InlineSky, GendaylitRunsInProcess) {
  const Scene s = parseText(std::string("!gendaylit 3 21 12 -W 800 100\n") + kSkyGlow, "sky.rad", noShell());
  ASSERT_EQ(s.objects().size(), 5u);
  expectNear(reals(s.objects()[0]), {6.788e+06, 6.788e+06, 6.788e+06});
  expectNear(reals(s.objects()[1]), {0.067850, -0.617254, 0.783832, 0.533});
  const Object& sky = s.objects()[2];
  ASSERT_EQ(sky.strings.size(), 2u);
  EXPECT_EQ(sky.strings[0], "skybright");
  EXPECT_EQ(sky.strings[1], "perezlum.cal");
  expectNear(reals(sky), {3.764e+01, 2.715e+01, -0.968997, -0.175436, 20.514087, -5.686620, 1.276070, 0.067850,
                          -0.617254, 0.783832});
}

TEST(InlineSky, SkiesGoThroughXform) {
  // Turned a quarter round z, the sun at (x, y) goes to (-y, x).
  const Scene s = parseText("!gensky 3 21 12 +s | xform -rz 90\n", "sky.rad", noShell());
  ASSERT_EQ(s.objects().size(), 3u);
  expectNear(reals(s.objects()[1]), {0.617254, 0.067850, 0.783832, 0.5});
}

std::string errorOf(const std::string& text) {
  try {
    parseText(text, "sky.rad", noShell());
  } catch (const rad::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(InlineSky, ErrorsNameTheCommand) {
  EXPECT_EQ(errorOf("!gensky 13 1 12\n"), "sky.rad:1: !gensky 13 1 12: Use error - bad month");
  EXPECT_EQ(errorOf("\n!gensky 3 21 12x\n"),
            "sky.rad:2: !gensky 3 21 12x: unknown time zone: x\nKnown time zones:\n\tYST YDT PST PDT MST MDT CST "
            "CDT EST EDT AST ADT NST NDT GMT BST CET CEST EET EEST GST GDT IST IDT JST NZST NZDT");
  EXPECT_EQ(errorOf("!gensky 3 21 +12EST\n"), "sky.rad:1: !gensky 3 21 +12EST: bad time format: +12EST");
  EXPECT_EQ(errorOf("!gensky 3 21 12 -a\n"), "sky.rad:1: !gensky 3 21 12 -a: Use error - missing value after -a");
  EXPECT_EQ(errorOf("!gendaylit 3 21 24 -W 1 1\n"), "sky.rad:1: !gendaylit 3 21 24 -W 1 1: Use error - bad hour");
  EXPECT_EQ(errorOf("!gendaylit 3 21 12 -W 800 100 -O 3\n"),
            "sky.rad:1: !gendaylit 3 21 12 -W 800 100 -O 3: Wrong output specification.");
}

TEST(Generators, WarningsAreKeptApart) {
  const GeneratorOutput g = gensky({"gensky", "-ang", "89", "0"});
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_EQ(g.warnings[0], "gensky: warning - sun too close to zenith, reducing altitude to 87 degrees");
  EXPECT_THAT(g.text, HasSubstr("\n# warning - sun too close to zenith"));
  // gendaylit's -w silences its own warnings.
  EXPECT_EQ(gendaylit({"gendaylit", "3", "21", "2", "-W", "800", "100"}).warnings.size(), 1u);
  EXPECT_TRUE(gendaylit({"gendaylit", "3", "21", "2", "-W", "800", "100", "-w"}).warnings.empty());
}

TEST(Generators, TheHeaderQuotesLikeRadiance) {
  EXPECT_EQ(gensky({"/usr/bin/gensky", "-ang", "30", "0", "-g", "0.2 "}).text.substr(0, 31),
            "# gensky -ang 30 0 -g \"0.2 \"\n# ");
  // gendaylit writes its words as given.
  EXPECT_EQ(gendaylit({"/x/gendaylit", "-ang", "30", "0", "-P", "3", "0.2"}).text.substr(0, 36),
            "# /x/gendaylit -ang 30 0 -P 3 0.2\n# ");
}

}  // namespace
}  // namespace parser
