#include "parser/parallel_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "parser/lexer.h"

namespace parser {
namespace {

// A statement as text, to compare readings.
std::string describe(const ReadStatement& s) {
  std::string out = std::to_string(static_cast<int>(s.kind)) + "@" + std::to_string(s.line) + " ";
  if (s.kind == StatementReader::Kind::command) return out + "!" + std::string(s.command);
  out += std::string(typeName(s.type)) + " [" + std::string(s.modifier) + "] [" + std::string(s.name) + "]";
  if (s.type == Type::alias) out += " -> [" + std::string(s.alias_target) + "]";
  else
    for (std::string_view w : s.strings) out += " s[" + std::string(w) + "]";
  for (double r : s.reals) out += " " + std::to_string(r);
  return out;
}

// What StatementReader gives, one statement after another; the error
// message last if there is one.
std::vector<std::string> serial(const std::string& text) {
  std::vector<std::string> out;
  Input in = Input::view(text, 1);
  StatementReader reader(in, StreamOrigin::file("t.rad"));
  try {
    for (;;) {
      const StatementReader::Kind kind = reader.next();
      if (kind == StatementReader::Kind::end) break;
      if (kind == StatementReader::Kind::comment) continue;
      ReadStatement s;
      s.kind = kind;
      if (kind == StatementReader::Kind::command) {
        s.line = reader.commandLine();
        s.command = reader.command();
        out.push_back(describe(s));
        continue;
      }
      const RawObject& o = reader.object();
      s.type = o.type;
      s.line = o.line;
      s.modifier = o.modifier;
      s.name = o.name;
      s.alias_target = o.alias_target;
      std::vector<std::string_view> strings(o.strings.begin(), o.strings.begin() + static_cast<long>(o.string_count));
      s.strings = strings;
      s.reals = o.reals;
      out.push_back(describe(s));
    }
  } catch (const SceneError& e) {
    out.push_back(std::string("error: ") + e.what());
  }
  return out;
}

std::vector<std::string> parallel(const std::string& text, std::size_t piece_bytes) {
  std::vector<std::string> out;
  ParallelStatements statements(text, StreamOrigin::file("t.rad"), piece_bytes);
  try {
    statements.forEach([&](const ReadStatement& s) { out.push_back(describe(s)); });
  } catch (const SceneError& e) {
    out.push_back(std::string("error: ") + e.what());
  }
  return out;
}

// Text whose line starts are often not statement starts: objects over
// several lines and several on a line, quoted strings across lines holding
// '#', '!' and newlines, comments and commands.
std::string awkwardScene() {
  std::string t = "# a comment\nvoid plastic red\n0\n0\n5 1 0 0 0 0\n";
  for (int i = 0; i < 40; ++i) {
    const std::string n = std::to_string(i);
    t += "red polygon p" + n + "\n0\n0\n9 0 0 " + n + "  1 0 " + n + "\n  0 1 " + n + "\n";
    t += "red sphere s" + n + " 0 0 4 1 2 3 .5 red ring r" + n + " 0 0 8 0 0 0 0 0 1 0 1\n";
    if (i % 7 == 0) t += "!xform -n x" + n + " other.rad\n";
    if (i % 5 == 0) t += "red brightfunc b" + n + " 5 \"#not a comment\n!not a command\n\" f x.cal -s 2 0 0\n";
    if (i % 6 == 0) t += "red alias a" + n + " red\n# a comment with \"a quote\n";
    if (i % 9 == 0) t += "void colorfunc 't" + n + "\n9 0 0\n' 4 'x' y z f.cal 0 0\n";
  }
  return t;
}

TEST(ParallelStatements, GivesWhatSerialReadingGivesForAnyPieceSize) {
  const std::string text = awkwardScene();
  const std::vector<std::string> expected = serial(text);
  ASSERT_GT(expected.size(), 140u) << expected.back();
  ASSERT_EQ(expected.back().rfind("error", 0), std::string::npos);
  for (std::size_t piece : {1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144, 1000, 100000})
    EXPECT_EQ(parallel(text, piece), expected) << "pieces of " << piece;
}

TEST(ParallelStatements, ThrowsTheFirstErrorAfterTheStatementsBeforeIt) {
  std::string text = awkwardScene();
  const std::size_t middle = text.find("red polygon p20");
  ASSERT_NE(middle, std::string::npos);
  text.insert(middle, "red polygon bad 0 0 9 1 2 x 4 5 6 7 8 9\n");
  text += "red nosuchtype later 0 0 0\n";  // a later error must not win
  const std::vector<std::string> expected = serial(text);
  ASSERT_NE(expected.back().find("t.rad:"), std::string::npos);
  ASSERT_NE(expected.back().find("'x'"), std::string::npos);
  for (std::size_t piece : {1, 4, 16, 64, 256, 100000})
    EXPECT_EQ(parallel(text, piece), expected) << "pieces of " << piece;
}

TEST(ParallelStatements, AnUnterminatedLastObjectIsTheError) {
  const std::string text = awkwardScene() + "red polygon cut\n0\n0\n9 1 2 3\n";
  const std::vector<std::string> expected = serial(text);
  ASSERT_EQ(expected.back().rfind("error", 0), 0u);
  for (std::size_t piece : {1, 7, 50, 100000}) EXPECT_EQ(parallel(text, piece), expected) << "pieces of " << piece;
}

TEST(ParallelStatements, EmptyAndBlankTexts) {
  for (const std::string text : {"", "\n\n  \n", "# only a comment", "  !cmd"})
    for (std::size_t piece : {1, 3, 100}) EXPECT_EQ(parallel(text, piece), serial(text)) << text;
}

}  // namespace
}  // namespace parser
