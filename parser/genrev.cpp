#include "parser/genrev.h"

#include <cmath>

#include "parser/gen_functions.h"
#include "rad/maths.h"

namespace parser {
namespace {

constexpr double kTiny = 1e-9;  // genrev's own FTINY

[[noreturn]] void usage(const std::string& prog) {
  throw GeneratorFailure("Usage: " + prog + " material name z(t) r(t) nseg [-e expr] [-f file] [-s]");
}

// The unit normal (nz, nr) of the segment from (z0, r0) to (z1, r1).
void segmentNormal(double& nz, double& nr, double z0, double r0, double z1, double r1) {
  const double dz = r0 - r1;
  const double dr = z1 - z0;
  const double len = std::sqrt(dr * dr + dz * dz);
  nz = dz / len;
  nr = dr / len;
}

// Which way a segment goes.
constexpr int kOut = 1, kIn = 2, kUp = 4, kDown = 8;

}  // namespace

GeneratorOutput genrev(const std::vector<std::string>& av, const GeneratorInput& in) {
  const std::string prog = av.empty() ? "genrev" : av[0];
  if (av.size() < 6) usage(prog);
  GeneratorFunctions f(prog);
  bool smooth = false;
  for (std::size_t i = 6; i < av.size(); ++i) {
    if (f.takeOption(av, i, in)) {
      continue;
    }
    if (av[i] == "-s") {
      smooth = true;
    } else {
      usage(prog);
    }
  }
  const int fz = f.defineFunction("z(t)", "t", av[3]);
  const int fr = f.defineFunction("r(t)", "t", av[4]);
  const int count = f.addValue("nseg", av[5]);
  f.build();
  GeneratorOutput out;
  std::vector<std::string>& warn = out.warnings;
  const int nseg = rad::truncateLikeX86(f.value(count, warn) + .5);
  if (nseg <= 0) usage(prog);
  checkWork(in, nseg + 1.0);
  const std::string& mat = av[1];
  const std::string& name = av[2];
  const std::string& modifier = smooth ? std::string("Phong") : mat;

  std::string& text = out.text;
  text = commandHeader(av);
  const auto at = [&](int fn, double t) {
    const double arg[1] = {t};
    return f.call(fn, arg, warn);
  };
  double last_nz = 0, last_nr = 0;
  double last_z = at(fz, 0.0);
  double last_r = at(fr, 0.0);
  double t = 1.0 / nseg;
  double z = at(fz, t);
  double r = at(fr, t);
  double nz = 0, nr = 0;
  segmentNormal(nz, nr, last_z, last_r, z, r);
  for (int i = 1; i <= nseg; ++i) {
    double next_z = 0, next_r = 0, next_nz = 0, next_nr = 0;
    if (i < nseg) {
      t = static_cast<double>(i + 1) / nseg;
      next_z = at(fz, t);
      next_r = at(fr, t);
      segmentNormal(next_nz, next_nr, z, r, next_z, next_r);
    }
    int orient = 0;
    if (z < last_z - kTiny)
      orient |= kDown;
    else if (z > last_z + kTiny)
      orient |= kUp;
    if (r < last_r - kTiny)
      orient |= kIn;
    else if (r > last_r + kTiny)
      orient |= kOut;
    if (orient != 0) {
      if (smooth) {
        // The normal's z and r components as linear functions of z and r
        // over the segment, from the neighbouring segments' normals.
        appendFormat(text, "\n%s texfunc Phong\n4 rev_dx rev_dy rev_dz rev.cal\n0\n4\n", mat.c_str());
        if (orient & (kUp | kDown)) {
          const double slope = (next_nz - last_nz) / (z - last_z);
          appendFormat(text, "\t%18.12g\t%18.12g\n", slope, last_nz - slope * last_z);
        } else {
          appendFormat(text, "\t0\t%d\n", (orient & kIn) ? 1 : -1);
        }
        if (orient & (kOut | kIn)) {
          const double slope = (next_nr - last_nr) / (r - last_r);
          appendFormat(text, "\t%18.12g\t%18.12g\n", slope, last_nr - slope * last_r);
        } else {
          appendFormat(text, "\t0\t%d\n", (orient & kUp) ? 1 : -1);
        }
      }
      if (!(orient & (kIn | kOut))) {
        appendFormat(text, "\n%s %s %s.%d\n0\n0\n7\n", modifier.c_str(), (orient & kDown) ? "tube" : "cylinder",
                     name.c_str(), i);
        appendFormat(text, "\t0\t0\t%18.12g\n\t0\t0\t%18.12g\n\t%18.12g\n", last_z, z, r);
      } else if (!(orient & (kUp | kDown))) {
        appendFormat(text, "\n%s ring %s.%d\n0\n0\n8\n", modifier.c_str(), name.c_str(), i);
        appendFormat(text, "\t0\t0\t%18.12g\n\t0\t0\t%18.12g\n\t%18.12g\t%18.12g\n", z,
                     (orient & kIn) ? 1.0 : -1.0, last_r, r);
      } else {
        appendFormat(text, "\n%s %s %s.%d\n0\n0\n8\n", modifier.c_str(), (orient & kDown) ? "cup" : "cone",
                     name.c_str(), i);
        appendFormat(text, "\t0\t0\t%18.12g\n\t0\t0\t%18.12g\n\t%18.12g\t%18.12g\n", last_z, z, last_r, r);
      }
      checkOutput(in, text);
    }
    last_z = z;
    last_r = r;
    z = next_z;
    r = next_r;
    last_nz = nz;
    last_nr = nr;
    nz = next_nz;
    nr = next_nr;
  }
  return out;
}

}  // namespace parser
