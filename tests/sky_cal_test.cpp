// Our lib/skybright.cal, lib/perezlum.cal and lib/perezlum_c.cal, evaluated
// with our cal library over our lib/rayinit.cal as a brightfunc or colorfunc
// would (each file in its own context, Dx Dy Dz from the host, the
// primitive's real arguments as arg(n)), against what real rcalc gave for
// Radiance's own files on the same grid (tests/data/sky/*.values, made by
// make_cal_values.sh there): equal within 1e-6 relative.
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

// One evaluation: the direction, the arguments, the values real rcalc gave.
struct Row {
  double d[3] = {0, 0, 0};
  std::vector<double> args;
  std::vector<double> values;
};

std::vector<Row> readRows(const std::string& name, std::size_t outputs) {
  std::ifstream in(std::string(CAPICT_SKY_DATA) + "/" + name);
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    Row r;
    int n = 0;
    words >> r.d[0] >> r.d[1] >> r.d[2] >> n;
    r.args.resize(static_cast<std::size_t>(n));
    for (double& a : r.args) words >> a;
    r.values.resize(outputs);
    for (double& v : r.values) words >> v;
    if (!words) ADD_FAILURE() << name << ": bad row " << line;
    rows.push_back(std::move(r));
  }
  return rows;
}

// Evaluates `names` of the function file `file` on every row of `values`.
void checkFile(const std::string& file, const std::vector<std::string>& names, const std::string& values) {
  const std::vector<Row> rows = readRows(values, names.size());
  ASSERT_GE(rows.size(), 100u) << values;
  cal::ProgramBuilder b;
  for (const char* host : {"Dx", "Dy", "Dz"}) b.addHostVariable(host);
  b.addSource({"rayinit.cal", readFile(std::string(CAPICT_LIB_DIR) + "/rayinit.cal"), ""});
  const std::string context = cal::contextForFile(file);
  b.addSource({file, readFile(std::string(CAPICT_LIB_DIR) + "/" + file), context});
  std::vector<cal::ExpressionId> expressions;
  for (const std::string& name : names)
    expressions.push_back(b.addExpression(name, context, "brightfunc 'skyfunc'"));
  const cal::Program program = std::move(b).build();
  cal::Context c(program);
  int checked = 0;
  for (const Row& r : rows) {
    c.setHosts(r.d);
    c.setArguments(r.args);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const double ours = cal::evaluate(program, c, expressions[i]);
      const double theirs = r.values[i];
      EXPECT_LE(std::abs(ours - theirs), 1e-6 * std::max(std::abs(ours), std::abs(theirs)))
          << file << " " << names[i] << " at D = (" << r.d[0] << ", " << r.d[1] << ", " << r.d[2] << "), "
          << r.args.size() << " arguments: ours " << ours << ", Radiance's " << theirs;
      ++checked;
    }
  }
  EXPECT_EQ(checked, static_cast<int>(rows.size() * names.size()));
}

TEST(SkyFunctionFiles, SkybrightEqualsRadiance) { checkFile("skybright.cal", {"skybr"}, "skybright.values"); }

TEST(SkyFunctionFiles, PerezlumEqualsRadiance) { checkFile("perezlum.cal", {"skybright"}, "perezlum.values"); }

TEST(SkyFunctionFiles, PerezlumColourEqualsRadiance) {
  checkFile("perezlum_c.cal", {"skybright_r", "skybright_g", "skybright_b"}, "perezlum_c.values");
}

}  // namespace
