// Our lib/surf.cal and lib/rev.cal (the normals of gensurf -s and genrev -s),
// evaluated with our cal library over our lib/rayinit.cal as a texfunc
// would (the file in its own context, Px Py Pz from the host, the
// texfunc's real arguments as arg(n)), against what real rcalc gave for
// Radiance's own files at the vertices of the smoothed surfaces of the
// generator corpus (tests/data/generators/cal, made by make_cal_values.sh
// there): equal within 1e-8 (rcalc prints 9 digits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cal/builder.h"
#include "cal/program.h"

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void checkFile(const std::string& file, const std::string& prefix) {
  cal::ProgramBuilder b;
  for (const char* host : {"Px", "Py", "Pz"}) b.addHostVariable(host);
  b.addSource({"rayinit.cal", readFile(std::string(CAPICT_LIB_DIR) + "/rayinit.cal"), ""});
  const std::string context = cal::contextForFile(file);
  b.addSource({file, readFile(std::string(CAPICT_LIB_DIR) + "/" + file), context});
  std::vector<cal::ExpressionId> expressions;
  for (const char* axis : {"_dx", "_dy", "_dz"})
    expressions.push_back(b.addExpression(prefix + axis, context, "texfunc 'Phong'"));
  const cal::Program program = std::move(b).build();
  cal::Context c(program);
  std::ifstream in(std::string(CAPICT_GENERATOR_DATA) + "/cal/" + prefix + ".values");
  int rows = 0, nonzero = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    double p[3];
    int n = 0;
    words >> p[0] >> p[1] >> p[2] >> n;
    std::vector<double> args(static_cast<std::size_t>(n));
    for (double& a : args) words >> a;
    double theirs[3];
    for (double& v : theirs) words >> v;
    ASSERT_TRUE(words) << "bad row " << line;
    c.setHosts(p);
    c.setArguments(args);
    for (int i = 0; i < 3; ++i) {
      const double ours = cal::evaluate(program, c, expressions[static_cast<std::size_t>(i)]);
      EXPECT_LE(std::abs(ours - theirs[i]), 1e-8 * std::max(1.0, std::abs(theirs[i]))) << file << ": " << line;
      nonzero += std::abs(theirs[i]) > 1e-3;
    }
    ++rows;
  }
  EXPECT_GE(rows, 300) << file;
  EXPECT_GE(nonzero, rows) << file;  // most values are real perturbations
}

TEST(GeneratorFunctionFiles, SurfEqualsRadiance) { checkFile("surf.cal", "surf"); }

TEST(GeneratorFunctionFiles, RevEqualsRadiance) { checkFile("rev.cal", "rev"); }

}  // namespace
