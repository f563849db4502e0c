// The function language's evaluation speed, per core: expressions of about
// ten operations evaluated once per "ray" after setting the ~27 host
// variables the engine sets, as a pattern is evaluated in rendering; and
// rcalc-like evaluation of output columns. Items/s is evaluations/s.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "cal/builder.h"
#include "cal/program.h"

namespace {

const std::vector<std::string> kRayVariables = {"Dx", "Dy", "Dz", "Nx", "Ny", "Nz", "Px", "Py", "Pz",
                                                "T",  "Ts", "Rdot", "S", "Tx", "Ty", "Tz", "Ix", "Iy",
                                                "Iz", "Jx", "Jy", "Jz", "Kx", "Ky", "Kz", "Lu", "Lv"};

struct Setup {
  cal::Program program;
  cal::ExpressionId expression;
};

Setup build(const std::string& file, const std::string& expression) {
  cal::ProgramBuilder b;
  for (const std::string& v : kRayVariables) b.addHostVariable(v);
  b.addSource({"bench.cal", file, "bench"});
  const cal::ExpressionId e = b.addExpression(expression, "bench", "bench");
  return {std::move(b).build(), e};
}

void evaluatePerRay(benchmark::State& state, const std::string& file, const std::string& expression) {
  const Setup s = build(file, expression);
  cal::Context context(s.program);
  std::vector<double> hosts(kRayVariables.size(), 0.5);
  double sum = 0;
  long ray = 0;
  for (auto _ : state) {
    hosts[6] = static_cast<double>(ray % 1000) * 0.01;  // Px
    hosts[7] = static_cast<double>(ray % 977) * 0.013;  // Py
    ++ray;
    context.setHosts(hosts);
    sum += cal::evaluate(s.program, context, s.expression);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}

// Ten operations on ray variables, written out (a checker-like colorfunc).
void BM_TenOperations(benchmark::State& state) {
  evaluatePerRay(state, "", "if(sin(Px*8)*sin(Py*8), .8, .2) * (1 + .1*Dz) + Nx*.01");
}
BENCHMARK(BM_TenOperations);

// The same through variables and a function of a file (skybright-like:
// cached variables, a user function call).
void BM_FileFunctionsAndVariables(benchmark::State& state) {
  evaluatePerRay(state,
                 "check(u, v) = if(sin(u)*sin(v), .8, .2);\n"
                 "u = Px*8; v = Py*8; shade = 1 + .1*Dz;\n"
                 "value = check(u, v)*shade + Nx*.01;\n",
                 "value");
}
BENCHMARK(BM_FileFunctionsAndVariables);

// A CIE-sky-like brightness (skybright.cal's shape: acos, exp, cos^2, a
// few variables), about twenty operations.
void BM_SkyLike(benchmark::State& state) {
  evaluatePerRay(state,
                 "A1 : 2.0; A2 : 0.3; A3 : 0.4; A4 : 0.8;\n"
                 "cosgamma = Dx*A2 + Dy*A3 + Dz*A4;\n"
                 "gamma = acos(if(cosgamma - 1, 1, if(-1 - cosgamma, -1, cosgamma)));\n"
                 "skybr = (0.91 + 10*exp(-3*gamma) + 0.45*cosgamma*cosgamma)*(1 - exp(-0.32/(Dz + 0.01)));\n",
                 "skybr * A1");
}
BENCHMARK(BM_SkyLike);

// Noise: noise3 and fnoise3 (turbulence-like textures).
void BM_Noise(benchmark::State& state) {
  evaluatePerRay(state, "", "noise3(Px, Py, Pz) + .5*fnoise3(Px*3, Py*3, Pz*3)");
}
BENCHMARK(BM_Noise);

}  // namespace

BENCHMARK_MAIN();
