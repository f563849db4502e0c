// genprism, genrev, genworm and gensurf, in-process, against real Radiance's
// outputs for the same command lines (tests/data/generators, made by its
// make_references.sh): byte for byte where the real programs' floating
// point (built with fused multiply-adds) gives the same digits, otherwise
// object for object with numbers within 1e-6 (relative, absolute below 1)
// and the same layout, line for line. Failures give the real message.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "parser/command.h"
#include "parser/gen_input.h"
#include "parser/genprism.h"
#include "parser/genrev.h"
#include "parser/gensurf.h"
#include "parser/genworm.h"
#include "parser/scene.h"
#include "tests/scene_compare.h"

namespace {

const std::string kData = CAPICT_GENERATOR_DATA;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Case {
  std::string name, input, command;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  std::ifstream in(kData + "/cases.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('|');
    const auto b = line.find('|', a + 1);
    out.push_back({line.substr(0, a), line.substr(a + 1, b - a - 1), line.substr(b + 1)});
  }
  return out;
}

std::map<std::string, int> statuses() {
  std::map<std::string, int> out;
  std::ifstream in(kData + "/expected/status.txt");
  std::string name;
  int status = 0;
  while (in >> name >> status) out[name] = status;
  return out;
}

using Generator = parser::GeneratorOutput (*)(const std::vector<std::string>&, const parser::GeneratorInput&);
Generator generatorNamed(const std::string& name) {
  if (name == "genprism") return parser::genprism;
  if (name == "genrev") return parser::genrev;
  if (name == "genworm") return parser::genworm;
  if (name == "gensurf") return parser::gensurf;
  return nullptr;
}

// Whitespace-separated words, numbers compared within `rel` (the OBJ
// output, and the layout check): "" when equal, else the first difference.
std::string compareWords(const std::string& ours, const std::string& theirs, double rel) {
  std::istringstream a(ours), b(theirs);
  std::string la, lb;
  for (int line = 1; std::getline(b, lb); ++line) {
    if (!std::getline(a, la)) return "ours ends at line " + std::to_string(line);
    if (la == lb) continue;
    if (la.size() != lb.size()) return "line " + std::to_string(line) + " laid out differently:\n" + la + "\n" + lb;
    std::istringstream wa(la), wb(lb);
    std::string x, y;
    while (wb >> y) {
      if (!(wa >> x)) return "line " + std::to_string(line) + ": fewer words";
      if (!scene_compare::sameWord(x, y, rel)) return "line " + std::to_string(line) + ": " + x + " vs " + y;
    }
  }
  if (std::getline(a, la)) return "ours has more lines";
  return {};
}

// What a case gives in-process: the text, or the failure's message, and
// the warnings (standard error before it).
struct Result {
  std::string text, err;
  int status = 0;
};

Result runCase(const Case& c) {
  Result r;
  const std::string input = c.input.empty() ? std::string() : slurp(kData + "/inputs/" + c.input);
  const auto stages = parser::splitPipeline(c.command);
  EXPECT_FALSE(stages.empty()) << c.name;
  parser::GeneratorInput in;
  in.ctx.cwd = kData + "/inputs";
  in.ctx.raypath = ".";
  in.ctx.policy = parser::CommandPolicy::no_shell;
  in.read_stdin = [&input]() -> const std::string& { return input; };
  try {
    if (stages.size() == 1) {
      const Generator g = generatorNamed(stages[0][0]);
      EXPECT_NE(g, nullptr) << c.name;
      const parser::GeneratorOutput out = g(stages[0], in);
      r.text = out.text;
      for (const std::string& w : out.warnings) r.err += w + "\n";
    } else {
      r.text = parser::runCommand(c.command, in.ctx);  // pipelines run as inline commands do
    }
  } catch (const parser::SceneError& e) {
    r.err += std::string(e.what()) + "\n";
    r.status = 1;
  }
  return r;
}

TEST(GeneratorFixtures, MatchRealPrograms) {
  const auto all = cases();
  const auto status = statuses();
  ASSERT_GE(all.size(), 40u);
  int byte_equal = 0, numeric = 0, failures = 0;
  std::map<std::string, int> per_program;
  for (const Case& c : all) {
    SCOPED_TRACE(c.name + ": " + c.command);
    ASSERT_EQ(status.count(c.name), 1u);
    const Result r = runCase(c);
    const std::string want_out = slurp(kData + "/expected/" + c.name + ".out");
    const std::string want_err = slurp(kData + "/expected/" + c.name + ".err");
    EXPECT_EQ(r.status, status.at(c.name));
    // Messages of the function language are ours (file:line:col), so cal
    // error cases only check that it fails.
    if (c.name.find("calerror") == std::string::npos) {
      EXPECT_EQ(r.err, want_err);
    }
    if (r.status != 0) {
      ++failures;
      EXPECT_EQ(r.text, "");
      continue;
    }
    ASSERT_FALSE(want_out.empty());
    ++per_program[c.command.substr(0, c.command.find(' '))];
    if (r.text == want_out) {
      ++byte_equal;
      continue;
    }
    ++numeric;
    const bool obj = c.command.find(" -o") != std::string::npos;
    if (!obj) {
      EXPECT_EQ(scene_compare::compare(r.text, want_out, 1e-6), "");
    }
    EXPECT_EQ(compareWords(r.text, want_out, 1e-6), "");
  }
  std::printf("generator fixtures: %d outputs byte-equal, %d equal numerically, %d failures as the real ones\n",
              byte_equal, numeric, failures);
  for (const auto& [program, n] : per_program) std::printf("  %s: %d outputs\n", program.c_str(), n);
}

// An inline genprism | xform line parses to the objects of the real
// programs' text, with no shell.
TEST(GeneratorInline, PrismThroughXformParsesAsTheRealText) {
  const std::string mat = "void plastic m 0 0 5 .5 .5 .5 0 0\n";
  parser::ParseOptions opt;
  opt.commands.policy = parser::CommandPolicy::no_shell;
  opt.commands.cwd = kData + "/inputs";
  const parser::Scene ours =
      parser::parseText(mat + "!genprism m p 4 0 0 1 0 1 1 0 1 -r .1 | xform -rz 30\n", "scene.rad", opt);
  const parser::Scene theirs =
      parser::parseText(mat + slurp(kData + "/expected/inline_prism_xform.out"), "real.rad", opt);
  ASSERT_EQ(ours.objects().size(), theirs.objects().size());
  ASSERT_GT(ours.objects().size(), 10u);
  for (std::size_t i = 0; i < ours.objects().size(); ++i) {
    const auto& a = ours.objects()[i];
    const auto& b = theirs.objects()[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.type, b.type);
    ASSERT_EQ(a.reals.size(), b.reals.size());
    for (std::size_t k = 0; k < a.reals.size(); ++k)
      EXPECT_TRUE(scene_compare::close(a.reals[k], b.reals[k], 1e-6)) << a.name << " " << k;
  }
}

}  // namespace

namespace {

std::string failureOf(Generator g, const std::vector<std::string>& argv, const parser::GeneratorInput& in) {
  try {
    (void)g(argv, in);
  } catch (const parser::SceneError& e) {
    return e.what();
  }
  return "no error";
}

parser::GeneratorInput inInputs() {
  parser::GeneratorInput in;
  in.ctx.cwd = kData + "/inputs";
  in.ctx.raypath = ".";
  return in;
}

// Errors in the expressions are the cal library's, located in the command
// line's expression (the real ones print the definition they made of it).
TEST(GeneratorErrors, ExpressionErrorsNameTheArgument) {
  const parser::GeneratorInput in = inInputs();
  EXPECT_EQ(failureOf(parser::genworm, {"genworm", "m", "w", "sin(", "0", "0", ".1", "4"}, in),
            "x(t): column 5: unexpected ';' in an expression");
  EXPECT_EQ(failureOf(parser::genworm, {"genworm", "m", "w", "t", "foo(t)", "0", ".1", "4"}, in),
            "y(t): column 1: undefined function 'foo'");
  EXPECT_EQ(failureOf(parser::genrev, {"genrev", "m", "r", "t", "1", "k"}, in),
            "nseg: column 1: undefined variable 'k'");
  EXPECT_EQ(failureOf(parser::gensurf, {"gensurf", "m", "s", "s", "t", "0", "2", "2", "-e", "a=("}, in),
            "-e:1:4: unexpected end of input in an expression");
}

// In-process, the context decides what may be read and how much may be
// computed: a scene parsed without file reads gets no vertex, data or
// function file, and a command whose points exceed the output bound stops
// before computing them.
TEST(GeneratorErrors, ContextBoundsReadsAndWork) {
  parser::GeneratorInput in = inInputs();
  in.ctx.allow_file_reads = false;
  EXPECT_EQ(failureOf(parser::genprism, {"genprism", "m", "p", "tri.txt"}, in),
            "cannot read \"tri.txt\": reading files is refused");
  EXPECT_EQ(failureOf(parser::genworm, {"genworm", "m", "w", "t", "0", "0", ".1", "4", "-f", "wave.cal"}, in),
            "cannot read \"wave.cal\": reading files is refused");
  // Without reads a data file is not seen as one (access() fails): the
  // name is an expression, and an undefined one.
  EXPECT_NE(failureOf(parser::gensurf, {"gensurf", "m", "s", "s", "t", "height.dat", "2", "3"}, in).find("undefined"),
            std::string::npos);
  in = inInputs();
  in.ctx.max_output = 4096;
  EXPECT_EQ(failureOf(parser::genworm, {"genworm", "m", "w", "t", "0", "0", ".1", "300"}, in),
            "output exceeds 4096 bytes");
  // Holes everywhere: no output, but a million points.
  EXPECT_EQ(failureOf(parser::gensurf,
                      {"gensurf", "m", "s", "s", "t", "0", "1000", "1000", "-e", "valid(s,t)=-1"}, in),
            "more points to compute than the output limit of 4096 bytes allows");
  EXPECT_EQ(failureOf(parser::genrev, {"genrev", "m", "r", "1", "1", "1e6"}, in),
            "more points to compute than the output limit of 4096 bytes allows");
}

// Inline commands with generators parse with no shell, and their failures
// are located at the command's line.
TEST(GeneratorInline, FailuresAreLocatedAtTheCommand) {
  parser::ParseOptions opt;
  opt.commands.policy = parser::CommandPolicy::no_shell;
  opt.commands.cwd = kData + "/inputs";
  try {
    (void)parser::parseText("void plastic m 0 0 5 .5 .5 .5 0 0\n!genprism m p 2 0 0 1 0\n", "scene.rad", opt);
    ADD_FAILURE() << "no error";
  } catch (const parser::SceneError& e) {
    EXPECT_STREQ(e.what(), "scene.rad:2: !genprism m p 2 0 0 1 0: genprism: not enough vertices");
  }
  const parser::Scene s = parser::parseText(
      "void plastic m 0 0 5 .5 .5 .5 0 0\n!gensurf m g s t height.dat 2 3 | xform -t 0 0 1\n"
      "!genworm m w t 0 0 .1 2\n!genrev m r t 1 2\n",
      "scene.rad", opt);
  // 12 polygons of the 2 x 3 grid, 3 spheres and 2 cylinders, 2 cylinders.
  EXPECT_EQ(s.objects().size(), 1u + 12u + 5u + 2u);
}

}  // namespace
