// The conformance corpus of the function language (tests/data/cal): each
// case, run through our rcalc as make_expected.py ran real Radiance's, gives
// Radiance's values within 1e-9 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rcalc/rcalc.h"

namespace {

const std::string kDir = CAPICT_CAL_CORPUS_DIR;
// As in make_expected.py.
const std::string kPrelude = "x=$1;y=$2;t=$3;p=$4";
const std::string kRayPrelude =
    "arg(n)=select(n+1,10,x,y,t,p,x*2,y*2,t*2,p*2,x+y,x-y);"
    "Dx=x/3;Dy=y/3;Dz=t-.5;Nx=t-.5;Ny=.3;Nz=sqrt(1-Nx*Nx-Ny*Ny);"
    "Px=x;Py=y;Pz=p;NxP=Nx;NyP=Ny;NzP=Nz;RdotP=-(Dx*Nx+Dy*Ny+Dz*Nz)";

struct Case {
  std::string kind;
  std::string text;
  std::vector<double> expected;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<Case> readCases() {
  std::vector<Case> cases;
  std::istringstream expressions(readFile(kDir + "/expressions.txt"));
  std::istringstream expected(readFile(kDir + "/expected.txt"));
  std::string line;
  while (std::getline(expressions, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t tab = line.find('\t');
    Case c{line.substr(0, tab), line.substr(tab + 1), {}};
    std::string values;
    std::getline(expected, values);
    std::istringstream v(values);
    std::string word;
    while (v >> word) c.expected.push_back(std::strtod(word.c_str(), nullptr));
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<double> ours(const Case& c, const std::string& inputs) {
  std::vector<std::string> argv{"rcalc", "-od", "-w", "-e", kPrelude};
  if (c.kind != "rcalc") argv.insert(argv.end(), {"-f", "rayinit.cal"});
  if (c.kind == "rayinit") argv.insert(argv.end(), {"-e", kRayPrelude});
  argv.insert(argv.end(), {"-e", c.kind == "rtrace" ? "$1=" + c.text : c.text});
  const rcalc::Options options = rcalc::parseOptions(argv);
  rcalc::Environment env;
  env.raypath = CAPICT_LIB_DIR;  // our rayinit.cal, whatever is installed
  std::string in_copy = inputs;
  std::FILE* in = fmemopen(in_copy.data(), in_copy.size(), "r");
  char* buffer = nullptr;
  size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  rcalc::run(options, env, in, out);
  std::fclose(in);
  std::fclose(out);
  std::vector<double> values(size / sizeof(double));
  std::memcpy(values.data(), buffer, values.size() * sizeof(double));
  std::free(buffer);
  return values;
}

bool close(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;
  return std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b));
}

TEST(CalCorpus, EveryCaseEqualsRadiance) {
  const std::vector<Case> cases = readCases();
  const std::string inputs = readFile(kDir + "/inputs.txt");
  ASSERT_GE(cases.size(), 200u);
  int failures = 0;
  for (const Case& c : cases) {
    std::vector<double> got;
    try {
      got = ours(c, inputs);
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.kind << " " << c.text << ": " << e.what();
      ++failures;
      continue;
    }
    bool same = got.size() == c.expected.size();
    size_t bad = 0;
    for (size_t i = 0; same && i < got.size(); ++i) {
      if (!close(got[i], c.expected[i])) {
        same = false;
        bad = i;
      }
    }
    if (!same) {
      ++failures;
      if (got.size() != c.expected.size()) {
        ADD_FAILURE() << c.kind << " " << c.text << ": " << got.size() << " values, Radiance " << c.expected.size();
      } else {
        ADD_FAILURE() << c.kind << " " << c.text << ": value " << bad << " is " << got[bad] << ", Radiance "
                      << c.expected[bad];
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace
