// The .rif reader: name matching, value squeezing, merging rules, checks
// with their places, and -e's listing as real rad prints it.
#include "rif/variables.h"

#include <gtest/gtest.h>

namespace rif {
namespace {

Variables load(const std::string& text) {
  Variables v;
  loadRif(v, text, "t.rif");
  return v;
}

TEST(MatchVariable, PrefixAtLeastTheNickname) {
  EXPECT_EQ(matchVariable("QUAL"), Var::kQuality);
  EXPECT_EQ(matchVariable("QUA"), Var::kQuality);
  EXPECT_EQ(matchVariable("QU"), std::nullopt);
  EXPECT_EQ(matchVariable("QUALITY"), Var::kQuality);
  EXPECT_EQ(matchVariable("QUALITYX"), std::nullopt);
  EXPECT_EQ(matchVariable("qual"), std::nullopt);  // case as written
  EXPECT_EQ(matchVariable("vi"), Var::kViews);
  EXPECT_EQ(matchVariable("ZO"), Var::kZone);
  EXPECT_EQ(matchVariable("ZF"), Var::kZFile);
  EXPECT_EQ(matchVariable("PEN"), Var::kPenumbras);
  EXPECT_EQ(matchVariable("PC"), Var::kPcMap);
  EXPECT_EQ(matchVariable("sce"), Var::kScene);
}

TEST(LoadRif, SqueezesBlanksOutsideQuotes) {
  Variables v = load("render=  -ab   2\t -aa .1  \nscene = a.rad   'b  c.rad'  \n");
  // A tab after a word stays (it is the first blank of its run), as in real rad.
  EXPECT_EQ(v.value(Var::kRender), "-ab 2\t-aa .1");
  EXPECT_EQ(v.value(Var::kScene), "a.rad 'b  c.rad'");
}

TEST(LoadRif, CommentsEscapesAndContinuations) {
  Variables v = load("# a comment\nscene= a.rad \\\n  b.rad # trailing\nPICTURE= x\\#y\n\n   \nQUAL=\n");
  EXPECT_EQ(v.value(Var::kScene), "a.rad b.rad");
  EXPECT_EQ(v.value(Var::kPicture), "x#y");
  EXPECT_FALSE(v.defined(Var::kQuality));  // no value: ignored as rad does
}

TEST(LoadRif, UnknownVariableAtItsLine) {
  try {
    load("QUAL=H\n\nFOO= 3\n");
    FAIL();
  } catch (const rad::FormatError& e) {
    EXPECT_STREQ(e.what(), "t.rif:3: unknown variable 'FOO'");
  }
}

TEST(CheckValues, JoinsListsAndKeepsTheLastSingleValue) {
  Variables v = load("render= -ab 1\nview= a -vp 0 0 0\nrender= -aa 0\nQUAL=L\nQUAL=Hi\nview= X\n");
  const std::vector<std::string> w = checkValues(v);
  ASSERT_EQ(w.size(), 1U);
  EXPECT_EQ(w[0], "t.rif:5: warning - multiple assignment of variable 'QUALITY'");
  EXPECT_EQ(v.value(Var::kRender), "-ab 1 -aa 0");
  EXPECT_EQ(v.value(Var::kQuality), "Hi");
  EXPECT_EQ(v.letter(Var::kQuality), 'H');
  ASSERT_EQ(v.assignments(Var::kViews).size(), 2U);
  EXPECT_EQ(v.assignments(Var::kViews)[1].value, "X");
}

TEST(CheckValues, StringsLoseTheirQuotes) {
  Variables v = load("PICTURE= \"my pic\"\nAMB= 'a'\nOCTREE= \"\n");
  checkValues(v);
  EXPECT_EQ(v.value(Var::kPicture), "my pic");
  EXPECT_EQ(v.value(Var::kAmbFile), "a");
  EXPECT_EQ(v.value(Var::kOctree), "\"");
}

TEST(CheckValues, IllegalValuesAtTheirLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"QUAL= Lx\n", "t.rif:1: illegal value for qualitative variable 'QUALITY'"},
      {"\nDET= MEDIUMS\n", "t.rif:2: illegal value for qualitative variable 'DETAIL'"},
      {"PEN= yes\n", "t.rif:1: illegal value for boolean variable 'PENUMBRAS'"},
      {"IND= 1.5\n", "t.rif:1: illegal value for integer variable 'INDIRECT'"},
      {"EXP= +1 stop\n", "t.rif:1: illegal value for real variable 'EXPOSURE'"},
  };
  for (const auto& [text, message] : cases) {
    Variables v = load(text);
    try {
      checkValues(v);
      ADD_FAILURE() << text;
    } catch (const rad::FormatError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
  for (const char* ok : {"QUAL= l\n", "QUAL= medium\n", "PEN= true\n", "PEN= F\n", "IND= -2\n", "EXP= 1e-1\n"}) {
    Variables v = load(ok);
    EXPECT_NO_THROW(checkValues(v)) << ok;
  }
}

TEST(CheckValues, CommandLineAssignmentsHaveNoPlace) {
  Variables v;
  EXPECT_EQ(assign(v, "QUAL=Q", std::nullopt), AssignResult::kAssigned);
  EXPECT_EQ(assign(v, "BOGUS=1", std::nullopt), AssignResult::kUnknown);
  EXPECT_EQ(assign(v, "QUAL=", std::nullopt), AssignResult::kEmpty);
  try {
    checkValues(v);
    FAIL();
  } catch (const rad::FormatError& e) {
    EXPECT_STREQ(e.what(), "illegal value for qualitative variable 'QUALITY' (command line)");
  }
}

TEST(PrintVariables, AsRadPrintsThem) {
  Variables v = load("view= a -vp 1 1 1\nQUAL=H\nRES= 256\nrender= -dj .5\nrender= -u+\nEXP=+1\nview= X\n");
  checkValues(v);
  EXPECT_EQ(printVariables(v),
            "EXPOSURE=+1\nQUALITY=H\nrender= -dj .5 -u+\nRESOLUTION= 256\nview= a -vp 1 1 1\nview= X\n");
}

TEST(PrintVariables, LongListsSplitIntoSeveralAssignments) {
  std::string scene = "scene=";
  for (int i = 0; i < 12; ++i) scene += " file" + std::to_string(i) + ".rad";
  Variables v = load(scene + "\n");
  checkValues(v);
  // 64 - 5 characters, then the word is finished and a new "scene=" line starts.
  EXPECT_EQ(printVariables(v),
            "scene= file0.rad file1.rad file2.rad file3.rad file4.rad file5.rad\n"
            "scene= file6.rad file7.rad file8.rad file9.rad file10.rad file11.rad\n");
}

}  // namespace
}  // namespace rif
