// Our gensky and gendaylit against what real Radiance's printed for the same
// command lines (tests/data/sky/*.expected, made by make_expected.sh there).
// Standard output and standard error must be the same text, numbers within
// 1e-4 relative. For a command line real Radiance refuses, the exit status
// and the message (the first line of standard error, without the program
// name) must be the same, and our standard output must be empty (real
// gendaylit prints its header before some of its errors).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Case {
  std::string program;
  std::string args;
  int status = 0;
  std::string out, err;
};

// GoogleTest names a failing case by this.
void PrintTo(const Case& c, std::ostream* os) { *os << c.program << " " << c.args; }

// The blocks of one .expected file.
std::vector<Case> loadCases(const std::string& program) {
  std::ifstream in(std::string(CAPICT_SKY_DATA) + "/" + program + ".expected");
  std::vector<Case> cases;
  std::string line;
  std::string* into = nullptr;
  while (std::getline(in, line)) {
    if (line.rfind("=== ", 0) == 0) {
      cases.push_back({program, line.substr(4), 0, {}, {}});
      into = nullptr;
    } else if (!cases.empty() && line.rfind("status ", 0) == 0 && into == nullptr) {
      cases.back().status = std::stoi(line.substr(7));
    } else if (!cases.empty() && line == "--- stdout") {
      into = &cases.back().out;
    } else if (!cases.empty() && line == "--- stderr") {
      into = &cases.back().err;
    } else if (into != nullptr) {
      *into += line + '\n';
    }
  }
  return cases;
}

struct Outcome {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs our program by name (its header names it as it was called) with the
// blank-separated words of `args`.
Outcome run(const std::string& program, const std::string& args) {
  const fs::path dir = fs::temp_directory_path() / ("sky_conformance_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string cmd = "env PATH='" + std::string(SKY_BIN_DIR) + "' " + program;
  std::istringstream words(args);
  for (std::string w; words >> w;) cmd += " '" + w + "'";  // no case has a quote
  cmd += " >'" + (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
  Outcome r;
  const int st = std::system(cmd.c_str());
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  fs::remove_all(dir);
  return r;
}

// Splits text into the stretches between numbers and the numbers.
void split(const std::string& text, std::vector<std::string>& words, std::vector<double>& numbers) {
  static const std::regex number_pattern(R"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?nan|[-+]?inf)");
  std::size_t at = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number_pattern); it != std::sregex_iterator(); ++it) {
    words.push_back(text.substr(at, static_cast<std::size_t>(it->position()) - at));
    numbers.push_back(std::strtod(it->str().c_str(), nullptr));
    at = static_cast<std::size_t>(it->position() + it->length());
  }
  words.push_back(text.substr(at));
}

// Empty when `ours` is `theirs` with every number within 1e-4 relative;
// else what differs.
std::string compareText(const std::string& ours, const std::string& theirs) {
  std::vector<std::string> ow, tw;
  std::vector<double> on, tn;
  split(ours, ow, on);
  split(theirs, tw, tn);
  if (ow != tw || on.size() != tn.size()) return "the text differs";
  for (std::size_t i = 0; i < on.size(); ++i) {
    const double a = on[i], b = tn[i];
    if (std::isnan(a) && std::isnan(b)) continue;
    if (!(std::abs(a - b) <= 1e-4 * std::max(std::abs(a), std::abs(b))))
      return "number " + std::to_string(i + 1) + ": " + std::to_string(a) + " against " + std::to_string(b);
  }
  return {};
}

// The first line of an error message without a leading "program: ".
std::string message(const std::string& err, const std::string& program) {
  std::string line = err.substr(0, err.find('\n'));
  if (line.rfind(program + ": ", 0) == 0) line.erase(0, program.size() + 2);
  return line;
}

class SkyConformance : public ::testing::TestWithParam<Case> {};

TEST_P(SkyConformance, SameOutput) {
  const Case& c = GetParam();
  const Outcome r = run(c.program, c.args);
  ASSERT_EQ(r.status, c.status) << c.program << " " << c.args << "\n" << r.err;
  if (c.status == 0) {
    EXPECT_EQ(compareText(r.out, c.out), "") << "standard output\nours:\n" << r.out << "real:\n" << c.out;
    EXPECT_EQ(compareText(r.err, c.err), "") << "standard error\nours:\n" << r.err << "real:\n" << c.err;
  } else {
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(message(r.err, c.program), message(c.err, c.program));
  }
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return info.param.program + "_" + std::to_string(info.index);
}

INSTANTIATE_TEST_SUITE_P(Gensky, SkyConformance, ::testing::ValuesIn(loadCases("gensky")), caseName);
INSTANTIATE_TEST_SUITE_P(Gendaylit, SkyConformance, ::testing::ValuesIn(loadCases("gendaylit")), caseName);

// Enough cases were loaded (a truncated data file would pass trivially).
TEST(SkyConformanceData, Complete) {
  EXPECT_GE(loadCases("gensky").size(), 100u);
  EXPECT_GE(loadCases("gendaylit").size(), 60u);
}

// Where real Radiance crashes (an option's value missing: it reads past its
// arguments), ours refuses with its usage and status 1.
TEST(SkyPrograms, MissingValueIsAUsageError) {
  for (const char* args : {"3 21 12 -a", "-ang 30 0 -g", "3 21 12 -y"}) {
    const Outcome r = run("gensky", args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_EQ(message(r.err, "gensky"), std::string("Use error - missing value after ") +
                                            std::string(args).substr(std::string(args).rfind(' ') + 1));
    EXPECT_NE(r.err.find("Usage: gensky"), std::string::npos);
  }
  for (const char* args : {"3 21 12 -W 800", "3 21 12 -P 3", "-ang 30 0 -l 1 2 3", "3 21 12 -O"}) {
    const Outcome r = run("gendaylit", args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_EQ(message(r.err, "gendaylit").rfind("Use error - missing value after -", 0), 0u) << r.err;
  }
}

}  // namespace
