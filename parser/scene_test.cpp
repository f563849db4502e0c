// Unit tests: words and numbers, the type table, the scene model, commands
// and every kind of bad input with its message.
#include "parser/scene.h"

#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "parser/error.h"
#include "parser/lexer.h"

namespace parser {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string errorOf(const std::string& text, const ParseOptions& options = {}) {
  try {
    parseText(text, "scene.rad", options);
  } catch (const rad::Error& e) {  // SceneError, or IoError for files
    return e.what();
  }
  return "no error";
}

// A fresh folder under the test temp dir.
fs::path tempFolder(const std::string& name) {
  fs::path dir = fs::path(::testing::TempDir()) / ("parser_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(Words, QuotesToggleAnywhereInAWord) {
  Input in("  \"a b\"c 'd\"e' plain\n");
  std::string w;
  ASSERT_TRUE(readWord(in, w));
  EXPECT_EQ(w, "a bc");
  ASSERT_TRUE(readWord(in, w));
  EXPECT_EQ(w, "d\"e");
  ASSERT_TRUE(readWord(in, w));
  EXPECT_EQ(w, "plain");
  EXPECT_FALSE(readWord(in, w));
}

TEST(Words, CommandLinesKeepEscapedNewlines) {
  Input in("genbox a b 1 \\\n 2 3\nnext");
  std::string line;
  readCommandLine(in, line);
  EXPECT_EQ(line, "genbox a b 1 \\\n 2 3");
  EXPECT_EQ(in.line(), 3);
}

TEST(Numbers, RealsAsRadianceAcceptsThem) {
  for (const char* ok : {".5", "1e-3", "-2.", "+4", "3E+2", "0", "-.25e1"}) EXPECT_TRUE(isRealWord(ok)) << ok;
  for (const char* bad : {"", ".", "e5", "1e", "inf", "nan", "0x10", "1.2.3", "--1", "1e+", "abc"})
    EXPECT_FALSE(isRealWord(bad)) << bad;
  EXPECT_DOUBLE_EQ(toReal(".5"), 0.5);
  EXPECT_DOUBLE_EQ(toReal("-2."), -2.0);
  EXPECT_DOUBLE_EQ(toReal("+1e-3"), 0.001);
  EXPECT_TRUE(isIntegerWord("-12"));
  EXPECT_FALSE(isIntegerWord("1.0"));
}

TEST(Numbers, FastDecimalsEqualStrtod) {
  // toReal() converts short decimals itself; it must give strtod's double.
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 33;
  };
  char buf[64];
  for (int i = 0; i < 200000; ++i) {
    const int decimals = static_cast<int>(next() % 16);
    const double v = static_cast<double>(next() % 2000000000) / 1000.0 - 1e6;
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    ASSERT_EQ(toReal(buf), std::strtod(buf, nullptr)) << buf;
  }
  for (const char* s : {"0.1", "0.3", "-0", "123456789012345", "1234567890123456", "0.000000000000000000000001",
                        "9007199254740993", ".1e1", "4.35"})
    EXPECT_EQ(toReal(s), std::strtod(s, nullptr)) << s;
}

TEST(Types, EveryRadianceTypeIsKnown) {
  int n = 0;
  for (const char* name :
       {"polygon", "cone", "sphere", "texfunc", "ring", "cylinder", "instance", "cup", "bubble", "tube", "mesh",
        "alias", "plastic", "metal", "glass", "trans", "dielectric", "plastic2", "metal2", "trans2", "interface",
        "plasfunc", "metfunc", "brightfunc", "brightdata", "brighttext", "colorpict", "glow", "source", "light",
        "illum", "spotlight", "mist", "mirror", "transfunc", "BRTDfunc", "BSDF", "aBSDF", "WGMDfunc", "plasdata",
        "metdata", "transdata", "colorfunc", "antimatter", "colordata", "colortext", "texdata", "mixfunc",
        "mixdata", "mixtext", "mixpict", "prism1", "prism2", "ashik2", "spectrum", "specfile", "specfunc",
        "specdata", "specpict"}) {
    const auto t = findType(name);
    ASSERT_TRUE(t) << name;
    EXPECT_EQ(typeName(*t), name);
    ++n;
  }
  EXPECT_EQ(n, kTypeCount);
  EXPECT_FALSE(findType("Plastic"));
}

TEST(Types, SchemasDescribeThemselves) {
  EXPECT_EQ(typeInfo(Type::plastic).reals.describe(), "5");
  EXPECT_EQ(typeInfo(Type::polygon).reals.describe(), "a multiple of 3 (at least 9)");
  EXPECT_EQ(typeInfo(Type::mist).reals.describe(), "0, 3, 6 or 7");
  EXPECT_EQ(typeInfo(Type::glass).reals.describe(), "3 or 4");
  EXPECT_TRUE(typeInfo(Type::polygon).reals.allows(12));
  EXPECT_FALSE(typeInfo(Type::polygon).reals.allows(10));
  EXPECT_FALSE(typeInfo(Type::polygon).reals.allows(6));
}

TEST(Scene, ModifiersResolveToTheMostRecentDefinition) {
  const Scene s = parseText(
      "# comment\n"
      "void plastic red 0 0 5 .7 .1 .1 0 0\n"
      "red polygon a 0 0 9 0 0 0 1 0 0 0 1 0\n"
      "void plastic red 0 0 5 .1 .1 .7 0 0\n"
      "red sphere b 0 0 4 0 0 0 1\n");
  ASSERT_EQ(s.objects().size(), 4u);
  EXPECT_EQ(s.objects()[1].modifier, 0);
  EXPECT_EQ(s.objects()[3].modifier, 2);
  EXPECT_EQ(s.objects()[3].material, 2);
  EXPECT_EQ(s.objects()[1].name, "a");
  EXPECT_EQ(s.location(s.objects()[3]), "input:5");
  EXPECT_EQ(s.objects()[3].reals[3], 1.0);
}

TEST(Scene, IdenticalRedefinitionKeepsTheFirst) {
  const Scene s = parseText(
      "void plastic red 0 0 5 .7 .1 .1 0 0\nvoid plastic red 0 0 5 .7 .1 .1 0 0\nred sphere b 0 0 4 0 0 0 1\n");
  EXPECT_EQ(s.objects()[2].modifier, 0);
}

TEST(Scene, SurfacesKnowTheirMaterialThroughPatternsAndAliases) {
  const Scene s = parseText(
      "void plastic paint 0 0 5 .5 .5 .5 0 0\n"      // 0
      "paint brightfunc dirt 2 d dirt.cal 0 0\n"     // 1
      "dirt polygon wall 0 0 9 0 0 0 1 0 0 0 1 0\n"  // 2
      "void alias copy paint\n"                      // 3: void = paint's modifier: pass-through
      "copy sphere s 0 0 4 0 0 0 1\n"                // 4
      "dirt alias dirty_copy paint\n"                // 5: paint with the dirt pattern
      "dirty_copy sphere t 0 0 4 0 0 0 1\n"          // 6
      "inherit alias same dirt\n"                    // 7
      "same ring r 0 0 8 0 0 0 0 0 1 0 1\n");        // 8
  const auto& o = s.objects();
  EXPECT_EQ(o[2].material, 0);
  EXPECT_EQ(o[3].modifier, 0);
  EXPECT_TRUE(o[3].strings.empty());
  EXPECT_EQ(o[4].material, 0);
  ASSERT_EQ(o[5].strings.size(), 1u);
  EXPECT_EQ(o[5].strings[0], "paint");
  EXPECT_EQ(o[5].modifier, 1);
  EXPECT_EQ(o[6].material, 0);
  EXPECT_EQ(o[7].modifier, 1);
  EXPECT_EQ(o[8].material, 0);
  EXPECT_EQ(s.modifierName(o[8].modifier), "same");
}

TEST(Scene, UnsupportedTypesAreReportedWithTheirFirstUse) {
  const Scene s = parseText("void plastic p 0 0 5 1 1 1 0 0\np brightfunc b 2 x f.cal 0 0\n", "scene.rad");
  const Type ok[] = {Type::plastic};
  EXPECT_EQ(s.firstUnsupported(ok).value_or(""), "type 'brightfunc' not supported yet: first used at scene.rad:2");
}

TEST(Scene, SeveralFilesAndCommands) {
  const fs::path dir = tempFolder("files");
  write(dir / "a.rad", "void plastic red 0 0 5 .7 .1 .1 0 0\n");
  write(dir / "b.rad",
        "!genbox red box 1 2 3 | xform -t 1 0 0\n"
        "!echo red sphere from_shell 0 0 4 0 0 0 1\n");
  ParseOptions opt;
  opt.commands.cwd = dir.string();
  const Scene s = parseFiles({"a.rad", "b.rad"}, opt);
  ASSERT_EQ(s.objects().size(), 8u);
  EXPECT_EQ(s.objects()[1].name, "box.1540");
  EXPECT_DOUBLE_EQ(s.objects()[1].reals[0], 2.0);  // vertex 1 at x = 1 + 1
  EXPECT_EQ(s.objects()[7].name, "from_shell");
  EXPECT_EQ(s.objects()[7].material, 0);
  EXPECT_THAT(s.location(s.objects()[1]), HasSubstr("b.rad:1: output of '!genbox red box"));
}

TEST(Scene, DashReadsStandardInput) {
  const fs::path dir = tempFolder("stdin");
  write(dir / "in.rad", "void plastic p 0 0 5 1 1 1 0 0\np sphere s 0 0 4 0 0 0 1\n");
  write(dir / "more.rad", "p ring r 0 0 8 0 0 0 0 0 1 0 1\n");
  // Point file descriptor 0 at a file for the duration of the parse.
  const int saved = ::dup(0);
  const int fd = ::open((dir / "in.rad").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ::dup2(fd, 0);
  ::close(fd);
  ParseOptions opt;
  opt.commands.cwd = dir.string();
  std::size_t count = 0;
  std::string where;
  try {
    const Scene s = parseFiles({"-", "more.rad"}, opt);
    count = s.objects().size();
    where = s.location(s.objects()[1]);
  } catch (...) {
  }
  ::dup2(saved, 0);
  ::close(saved);
  std::clearerr(stdin);
  EXPECT_EQ(count, 3u);
  EXPECT_EQ(where, "standard input:2");
}

// ---- bad input: each error names file, line and object -----------------

TEST(BadInput, WrongRealCount) {
  EXPECT_EQ(errorOf("\nvoid plastic red\n0\n0\n4 .7 .1 .1 0\n"),
            "scene.rad:2: plastic 'red': expected 5 real arguments, got 4");
  EXPECT_EQ(errorOf("void polygon p 0 0 10 1 2 3 4 5 6 7 8 9 10\n"),
            "scene.rad:1: polygon 'p': expected a multiple of 3 (at least 9) real arguments, got 10");
}

TEST(BadInput, WrongStringAndIntegerCounts) {
  EXPECT_EQ(errorOf("void plastic red 1 x 0 5 1 1 1 0 0\n"),
            "scene.rad:1: plastic 'red': expected 0 string arguments, got 1");
  EXPECT_EQ(errorOf("void plastic red 0 2 1 2 5 1 1 1 0 0\n"),
            "scene.rad:1: plastic 'red': expected 0 integer arguments, got 2");
  EXPECT_EQ(errorOf("void brightfunc b 1 x 0 0\n"),
            "scene.rad:1: brightfunc 'b': expected at least 2 string arguments, got 1");
}

TEST(BadInput, HugeCountsAreRejectedBeforeAllocating) {
  EXPECT_EQ(errorOf("void plastic red 0 0 99999999999 1\n"),
            "scene.rad:1: plastic 'red': expected 5 real arguments, got 99999999999");
  EXPECT_THAT(errorOf("void polygon p 0 0 300000000 1 2 3\n"),
              HasSubstr("polygon 'p': unterminated argument list: expected 300000000 real arguments, input ends after 3"));
  EXPECT_EQ(errorOf("void polygon p 0 0 999999999999999999999999 1\n"),
            "scene.rad:1: polygon 'p': bad real argument count '999999999999999999999999'");
}

TEST(BadInput, UnknownType) {
  EXPECT_EQ(errorOf("void plastik red 0 0 5 1 1 1 0 0\n"), "scene.rad:1: unknown type 'plastik' after modifier 'void'");
}

TEST(BadInput, UndefinedModifier) {
  EXPECT_EQ(errorOf("# x\nblue sphere s 0 0 4 0 0 0 1\n"), "scene.rad:2: sphere 's': undefined modifier 'blue'");
  EXPECT_EQ(errorOf("void alias a nothing\n"), "scene.rad:1: alias 'a': undefined alias target 'nothing'");
  EXPECT_EQ(errorOf("inherit sphere s 0 0 4 0 0 0 1\n"),
            "scene.rad:1: sphere 's': 'inherit' is only allowed as the modifier of an alias");
  EXPECT_EQ(errorOf("void plastic void 0 0 5 1 1 1 0 0\n"),
            "scene.rad:1: plastic 'void': a modifier may not be named 'void'");
}

TEST(BadInput, BadNumbers) {
  EXPECT_EQ(errorOf("void plastic red 0 0 5 .7 .1 x1 0 0\n"),
            "scene.rad:1: plastic 'red': real argument 3 of 5 is not a number: 'x1'");
  EXPECT_EQ(errorOf("void plastic red 0 0 five\n"), "scene.rad:1: plastic 'red': bad real argument count 'five'");
  EXPECT_EQ(errorOf("void plastic red 0 0 5 1 1 1 0 nan\n"),
            "scene.rad:1: plastic 'red': real argument 5 of 5 is not a number: 'nan'");
}

TEST(BadInput, UnterminatedArgumentLists) {
  EXPECT_EQ(errorOf("void plastic red 0 0 5 .7 .1\n"),
            "scene.rad:1: plastic 'red': unterminated argument list: expected 5 real arguments, input ends after 2");
  EXPECT_EQ(errorOf("void plastic red 0"),
            "scene.rad:1: plastic 'red': unterminated argument list: missing the integer argument count");
  EXPECT_EQ(errorOf("void brightfunc b 3 x y"),
            "scene.rad:1: brightfunc 'b': unterminated argument list: expected 3 string arguments, input ends after 2");
  EXPECT_EQ(errorOf("void plastic"), "scene.rad:1: plastic '': unexpected end of input: missing identifier");
}

TEST(BadInput, MissingFile) {
  // A file the system will not open is a system error, not bad input.
  try {
    parseFiles({"/nonexistent/scene.rad"});
    FAIL();
  } catch (const rad::IoError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.rad: cannot open file: No such file or directory");
    ASSERT_TRUE(e.location().has_value());
    EXPECT_EQ(e.location()->file, "/nonexistent/scene.rad");
    EXPECT_EQ(e.location()->line, 0);
    EXPECT_EQ(e.reason(), "cannot open file: No such file or directory");
  }
  EXPECT_EQ(errorOf("!xform nowhere.rad\n"), "scene.rad:1: !xform nowhere.rad: cannot find file \"nowhere.rad\"");
  try {
    parseText("void plastic p 0 0 5 1 1 1 0 0\n!xform nowhere.rad\n", "scene.rad");
    FAIL();
  } catch (const rad::IoError& e) {  // located at the command that named it
    EXPECT_EQ(e.location()->file, "scene.rad");
    EXPECT_EQ(e.location()->line, 2);
  }
}

TEST(BadInput, ErrorsCarryTheirFileAndLine) {
  try {
    parseText("void plastic red 0 0 5 1 1 1 0 0\n\nvoid plastic blue\n0\n0\n4 .1 .2 .3 0\n",
               "bad.rad");
    FAIL();
  } catch (const SceneError& e) {
    ASSERT_TRUE(e.location().has_value());
    EXPECT_EQ(e.location()->file, "bad.rad");
    EXPECT_EQ(e.location()->line, 3);
    EXPECT_EQ(e.reason(), "plastic 'blue': expected 5 real arguments, got 4");
  }
  // In a command's output: located at the command, the output's line in the reason.
  try {
    parseText("void plastic p 0 0 5 1 1 1 0 0\n!echo p sphere s 0 0 3 1 2 3\n", "scene.rad");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.location()->file, "scene.rad");
    EXPECT_EQ(e.location()->line, 2);
    EXPECT_EQ(e.reason(),
              "output of '!echo p sphere s 0 0 3 1 2 3', line 1: sphere 's': expected 4 real "
              "arguments, got 3");
  }
}

TEST(BadInput, FailedCommandsGiveTheirExitStatus) {
  EXPECT_EQ(errorOf("\n!exit 3\n"), "scene.rad:2: !exit 3: exited with status 3");
  EXPECT_EQ(errorOf("!kill -9 $$\n"), "scene.rad:1: !kill -9 $$: killed by signal 9");
  EXPECT_EQ(errorOf("!genbox m b 0 1 1\n"), "scene.rad:1: !genbox m b 0 1 1: box sizes must be positive numbers, got '0'");
  EXPECT_EQ(errorOf("!genbox m b 1 1 1 | xform -t 1 2\n"),
            "scene.rad:1: !genbox m b 1 1 1 | xform -t 1 2: command line error at '-t'");
}

TEST(BadInput, ErrorsInACommandsOutputNameTheCommand) {
  EXPECT_EQ(errorOf("void plastic p 0 0 5 1 1 1 0 0\n!echo p sphere s 0 0 3 1 2 3\n"),
            "scene.rad:2: output of '!echo p sphere s 0 0 3 1 2 3', line 1: sphere 's': expected 4 real arguments, got 3");
  // genbox writes "m polygon ..." and m is not defined.
  EXPECT_EQ(errorOf("!genbox m b 1 1 1\n"),
            "scene.rad:1: output of '!genbox m b 1 1 1', line 3: polygon 'b.1540': undefined modifier 'm'");
}

TEST(BadInput, NestingDepthIsLimited) {
  const fs::path dir = tempFolder("nest");
  write(dir / "self.rad", "void plastic p 0 0 5 1 1 1 0 0\n!xform self.rad\n");
  ParseOptions opt;
  opt.commands.cwd = dir.string();
  opt.commands.max_depth = 5;
  try {
    parseFiles({"self.rad"}, opt);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("self.rad:2: !xform self.rad: self.rad:2: !xform self.rad:"));
    EXPECT_THAT(e.what(), HasSubstr("inline commands nested deeper than 5 levels"));
  }
}

TEST(BadInput, ShellCommandsCanBeRefused) {
  ParseOptions opt;
  opt.commands.policy = CommandPolicy::no_shell;
  EXPECT_EQ(errorOf("!echo hi\n", opt),
            "scene.rad:1: !echo hi: shell commands are refused (only xform, genbox, genprism, genrev, genworm, gensurf, gensky and gendaylit run, in-process)");
  EXPECT_EQ(errorOf("!genbox m b 1 1 1 | sed s/m/n/\n", opt),
            "scene.rad:1: !genbox m b 1 1 1 | sed s/m/n/: shell command 'sed' refused (only xform, genbox, genprism, genrev, genworm, gensurf, gensky and gendaylit run, in-process)");
  // In-process commands still run.
  EXPECT_EQ(parseText("void plastic m 0 0 5 1 1 1 0 0\n!genbox m b 1 1 1 | xform -s 2\n", "x", opt).objects().size(), 7u);
}

TEST(Commands, PipelinesSplitLikeTheShell) {
  const auto s = splitPipeline("genbox m 'a b' 1 \"2\" 3 | xform -n x\\ y -rz 10");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0], (std::vector<std::string>{"genbox", "m", "a b", "1", "2", "3"}));
  EXPECT_EQ(s[1], (std::vector<std::string>{"xform", "-n", "x y", "-rz", "10"}));
  EXPECT_TRUE(splitPipeline("genbox m b 1 1 1 > out").empty());
  EXPECT_TRUE(splitPipeline("xform $HOME/x.rad").empty());
  EXPECT_TRUE(splitPipeline("a || b").empty());
  EXPECT_EQ(splitPipeline("genbox m b 1 \\\n 2 3")[0].size(), 6u);
}

TEST(Commands, MixedPipelinesFeedTheShellStage) {
  const Scene s = parseText("void plastic n 0 0 5 1 1 1 0 0\n!genbox m b 1 1 1 | sed s/^m/n/ | xform -t 0 0 1\n");
  ASSERT_EQ(s.objects().size(), 7u);
  EXPECT_EQ(s.objects()[1].modifier, 0);
  EXPECT_DOUBLE_EQ(s.objects()[1].reals[2], 1.0);
}

}  // namespace
}  // namespace parser
