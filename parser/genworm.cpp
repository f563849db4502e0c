#include "parser/genworm.h"

#include <cmath>

#include "parser/gen_functions.h"
#include "rad/maths.h"

namespace parser {
namespace {

constexpr double kTiny = 1e-6;  // genworm's FTINY

[[noreturn]] void usage(const std::string& prog) {
  throw GeneratorFailure("Usage: " + prog + " material name x(t) y(t) z(t) r(t) nseg [-e expr] [-f file]");
}

}  // namespace

GeneratorOutput genworm(const std::vector<std::string>& av, const GeneratorInput& in) {
  const std::string prog = av.empty() ? "genworm" : av[0];
  if (av.size() < 8) usage(prog);
  GeneratorFunctions f(prog);
  for (std::size_t i = 8; i < av.size(); ++i) {
    if (!f.takeOption(av, i, in)) usage(prog);
  }
  const int fx = f.defineFunction("x(t)", "t", av[3]);
  const int fy = f.defineFunction("y(t)", "t", av[4]);
  const int fz = f.defineFunction("z(t)", "t", av[5]);
  const int fr = f.defineFunction("r(t)", "t", av[6]);
  const int count = f.addValue("nseg", av[7]);
  f.build();
  GeneratorOutput out;
  const int nseg = rad::truncateLikeX86(f.value(count, out.warnings) + .5);
  if (nseg <= 0) usage(prog);
  checkWork(in, nseg + 1.0);

  std::string& text = out.text;
  text = commandHeader(av);
  const std::string& mat = av[1];
  const std::string& name = av[2];
  double last[3] = {0, 0, 0};
  double last_r = 0;
  for (int i = 0; i <= nseg; ++i) {
    const double t[1] = {static_cast<double>(i) / nseg};
    const double p[3] = {f.call(fx, t, out.warnings), f.call(fy, t, out.warnings), f.call(fz, t, out.warnings)};
    const double r = f.call(fr, t, out.warnings);
    if (i > 0) {
      if (last_r <= r + kTiny && last_r >= r - kTiny) {
        appendFormat(text, "\n%s cylinder %s.c%d\n0\n0\n7\n", mat.c_str(), name.c_str(), i);
        appendFormat(text, "%18.12g %18.12g %18.12g\n", last[0], last[1], last[2]);
        appendFormat(text, "%18.12g %18.12g %18.12g\n", p[0], p[1], p[2]);
        appendFormat(text, "%18.12g\n", r);
      } else {
        // A cone tangent to both spheres: its ends move along the axis by
        // the radii times the slope, and shrink by the cosine.
        appendFormat(text, "\n%s cone %s.c%d\n0\n0\n8\n", mat.c_str(), name.c_str(), i);
        const double d[3] = {p[0] - last[0], p[1] - last[1], p[2] - last[2]};
        double g = (last_r - r) / (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        appendFormat(text, "%18.12g %18.12g %18.12g\n", last[0] + g * last_r * (p[0] - last[0]),
                     last[1] + g * last_r * (p[1] - last[1]), last[2] + g * last_r * (p[2] - last[2]));
        appendFormat(text, "%18.12g %18.12g %18.12g\n", p[0] + g * r * (p[0] - last[0]),
                     p[1] + g * r * (p[1] - last[1]), p[2] + g * r * (p[2] - last[2]));
        g = 1.0 - (last_r - r) * g;
        g = g <= 0.0 ? 0.0 : std::sqrt(g);
        appendFormat(text, "%18.12g %18.12g\n", g * last_r, g * r);
      }
    }
    appendFormat(text, "\n%s sphere %s.s%d\n", mat.c_str(), name.c_str(), i);
    appendFormat(text, "0\n0\n4 %18.12g %18.12g %18.12g %18.12g\n", p[0], p[1], p[2], r);
    checkOutput(in, text);
    for (int k = 0; k < 3; ++k) last[k] = p[k];
    last_r = r;
  }
  return out;
}

}  // namespace parser
