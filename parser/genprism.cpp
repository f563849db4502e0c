#include "parser/genprism.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace parser {
namespace {

constexpr std::size_t kMaxVertices = 1024;  // genprism's MAXVERT
constexpr double kTiny = 1e-6;              // its FTINY

struct Vertex {
  double x = 0, y = 0;
};

[[noreturn]] void usage(const std::string& prog) {
  throw GeneratorFailure("Usage: " + prog +
                         " material name { - | vfile | N v1 v2 .. vN } [-l lvect][-r radius][-c][-e]");
}

// Reads "x y" pairs as fscanf("%lf %lf") does until a pair is incomplete;
// anything but the end of the text after the last pair gets a warning.
std::vector<Vertex> readVertices(const std::string& text, const std::string& name, GeneratorOutput& out) {
  std::vector<Vertex> verts;
  const char* p = text.c_str();
  const char* const end = p + text.size();
  // One number as %lf reads it: blanks, then the longest number; nullptr if
  // there is none (stopping at the end of the text or at other characters).
  const auto number = [&](double& v) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p >= end) return false;
    char* after = nullptr;
    v = std::strtod(p, &after);
    if (after == p) return false;
    p = after;
    return true;
  };
  for (;;) {
    Vertex v;
    if (!number(v.x) || !number(v.y)) break;
    verts.push_back(v);
    if (verts.size() >= kMaxVertices) break;
  }
  if (p < end) {  // not at the end of the file (feof() false)
    if (verts.size() < kMaxVertices)
      out.warnings.push_back(name + ": warning - non-numerical data");
    else
      throw GeneratorFailure(name + ": too many vertices");
  }
  return verts;
}

class Prism {
 public:
  Prism(std::string material, std::string name, std::vector<Vertex> verts)
      : mat_(std::move(material)), name_(std::move(name)), v_(std::move(verts)) {}

  double length[3] = {0, 0, 1};
  int direction = 1;  // sign of the extrusion's z
  double length_norm = 1;
  bool ends = true;
  bool complete = false;
  bool rounded = false;
  double radius = 0;  // times direction once rounding is set up

  void write(std::string& out) {
    if (rounded) {
      computeRounding();
      if (ends) roundedEnds(out);
    } else if (ends) {
      plainEnds(out);
    }
    const std::size_t n = v_.size();
    for (std::size_t i = 0; i + 1 < n; ++i) sideOf(out, i, i + 1);
    if (!complete) sideOf(out, n - 1, 0);
  }

  // Unit edge vectors (from each vertex to the one before) and the trims
  // of the corners, whose sign tells convex from concave.
  void computeRounding() {
    const std::size_t n = v_.size();
    u_.assign(n, Vertex{});
    a_.assign(n, 0.0);
    const Vertex* prev = &v_[n - 1];
    for (std::size_t i = 0; i < n; ++i) {
      Vertex e{prev->x - v_[i].x, prev->y - v_[i].y};
      const double l = std::sqrt(e.x * e.x + e.y * e.y);
      if (l <= kTiny) throw GeneratorFailure("Degenerate side in prism");
      u_[i] = Vertex{e.x / l, e.y / l};
      prev = &v_[i];
    }
    const Vertex* next = &u_[0];
    for (std::size_t i = n; i-- > 0;) {
      const Vertex& w = u_[i];
      const double c = w.x * next->x + w.y * next->y;
      if (1 + c <= kTiny) throw GeneratorFailure("Overlapping sides in prism");
      if (1 - c <= 0.) {
        a_[i] = 0.;
      } else {
        a_[i] = std::sqrt((1 - c) / (1 + c));
        if (next->x * w.y - next->y * w.x < 0.) a_[i] = -a_[i];
      }
      next = &w;
    }
  }

 private:
  void head(std::string& out, const char* type, const std::string& suffix) const {
    out += '\n';
    out += mat_;
    out += ' ';
    out += type;
    out += ' ';
    out += name_;
    out += '.';
    out += suffix;
    out += '\n';
  }
  static void point(std::string& out, double x, double y, double z) {
    appendFormat(out, "\t%18.12g\t%18.12g\t%18.12g\n", x, y, z);
  }
  // Where the axis of the rounding at vertex i meets the bottom (or top)
  // plane, at height z; summed in the real one's order, digit for digit.
  std::array<double, 3> corner(std::size_t i, bool top, double z) const {
    const double ox = radius * (a_[i] * u_[i].x - u_[i].y);
    const double oy = radius * (a_[i] * u_[i].y + u_[i].x);
    if (top) return {v_[i].x + length[0] + ox, v_[i].y + length[1] + oy, z};
    return {v_[i].x + ox, v_[i].y + oy, z};
  }

  void plainEnds(std::string& out) const {
    const std::size_t n = v_.size();
    head(out, "polygon", "b");
    appendFormat(out, "0\n0\n%d\n", static_cast<int>(n * 3));
    for (std::size_t i = 0; i < n; ++i) point(out, v_[i].x, v_[i].y, 0.0);
    head(out, "polygon", "t");
    appendFormat(out, "0\n0\n%d\n", static_cast<int>(n * 3));
    for (std::size_t i = n; i-- > 0;) point(out, v_[i].x + length[0], v_[i].y + length[1], length[2]);
  }

  void roundedEnds(std::string& out) const {
    const std::size_t n = v_.size();
    head(out, "polygon", "b");
    appendFormat(out, "0\n0\n%d\n", static_cast<int>(n * 3));
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = corner(i, false, 0.0);
      point(out, c[0], c[1], c[2]);
    }
    head(out, "polygon", "t");
    appendFormat(out, "0\n0\n%d\n", static_cast<int>(n * 3));
    for (std::size_t i = n; i-- > 0;) {
      const auto c = corner(i, true, length[2]);
      point(out, c[0], c[1], c[2]);
    }
    edgesAndCorners(out, false);
    edgesAndCorners(out, true);
  }

  // The cylinders along one end's edges and the spheres at its convex
  // corners.
  void edgesAndCorners(std::string& out, bool top) const {
    const std::size_t n = v_.size();
    const double z = top ? length[2] - radius : radius;
    const char* end = top ? "t" : "b";
    const std::array<double, 3> last = corner(n - 1, top, z);
    std::array<double, 3> c0 = last;
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<double, 3> c1 = i + 1 < n ? corner(i, top, z) : last;
      if (direction * a_[i] > 0.) {
        head(out, "sphere", std::string(end) + "c" + std::to_string(i + 1));
        appendFormat(out, "0\n0\n4 %18.12g %18.12g %18.12g %18.12g\n", c1[0], c1[1], c1[2], direction * radius);
      }
      head(out, "cylinder", std::string(end) + "e" + std::to_string(i + 1));
      out += "0\n0\n7\n";
      point(out, c0[0], c0[1], c0[2]);
      point(out, c1[0], c1[1], c1[2]);
      appendFormat(out, "\t%18.12g\n", direction * radius);
      c0 = c1;
    }
  }

  void sideOf(std::string& out, std::size_t n0, std::size_t n1) const {
    if (rounded)
      roundedSide(out, n0, n1);
    else
      plainSide(out, n0, n1);
  }

  void plainSide(std::string& out, std::size_t n0, std::size_t n1) const {
    head(out, "polygon", std::to_string(n0 + 1));
    out += "0\n0\n12\n";
    point(out, v_[n0].x, v_[n0].y, 0.0);
    point(out, v_[n0].x + length[0], v_[n0].y + length[1], length[2]);
    point(out, v_[n1].x + length[0], v_[n1].y + length[1], length[2]);
    point(out, v_[n1].x, v_[n1].y, 0.0);
  }

  // A side set in by the rounding, and the cylinder along its far edge
  // when that corner is convex.
  void roundedSide(std::string& out, std::size_t n0, std::size_t n1) const {
    const Vertex& e = u_[n1];
    // The side's tilt: the sine of the extrusion's lean across the edge.
    const double s = direction * (length[1] * e.x - length[0] * e.y) / length_norm;
    double t[3] = {0., 0., 0.};
    if (s < -kTiny || s > kTiny) {
      const double c = std::sqrt(1. - s * s);
      t[0] = (c - 1.) * e.y;
      t[1] = (1. - c) * e.x;
      t[2] = s;
    }
    const Vertex& p0 = v_[n0];
    const Vertex& p1 = v_[n1];
    head(out, "polygon", std::to_string(n0 + 1));
    out += "0\n0\n12\n";
    point(out, p0.x + radius * (t[0] - a_[n0] * e.x), p0.y + radius * (t[1] - a_[n0] * e.y), radius * (t[2] + 1.));
    point(out, p0.x + length[0] + radius * (t[0] - a_[n0] * e.x), p0.y + length[1] + radius * (t[1] - a_[n0] * e.y),
          length[2] + radius * (t[2] - 1.));
    point(out, p1.x + length[0] + radius * (t[0] + a_[n1] * e.x), p1.y + length[1] + radius * (t[1] + a_[n1] * e.y),
          length[2] + radius * (t[2] - 1.));
    point(out, p1.x + radius * (t[0] + a_[n1] * e.x), p1.y + radius * (t[1] + a_[n1] * e.y), radius * (t[2] + 1.));
    if (direction * a_[n1] < 0.) return;
    head(out, "cylinder", "e" + std::to_string(n0 + 1));
    out += "0\n0\n7\n";
    point(out, p1.x + radius * (a_[n1] * e.x - e.y), p1.y + radius * (a_[n1] * e.y + e.x), radius);
    point(out, p1.x + length[0] + radius * (a_[n1] * e.x - e.y), p1.y + length[1] + radius * (a_[n1] * e.y + e.x),
          length[2] - radius);
    appendFormat(out, "\t%18.12g\n", direction * radius);
  }

  std::string mat_, name_;
  std::vector<Vertex> v_;
  std::vector<Vertex> u_;
  std::vector<double> a_;
};

}  // namespace

GeneratorOutput genprism(const std::vector<std::string>& av, const GeneratorInput& in) {
  const std::string prog = av.empty() ? "genprism" : av[0];
  if (av.size() < 4) usage(prog);
  GeneratorOutput result;
  std::vector<Vertex> verts;
  std::size_t an = 4;
  const std::string& source = av[3];
  if (source == "-") {
    verts = readVertices(standardInput(in), "<stdin>", result);
  } else if (std::isdigit(static_cast<unsigned char>(source[0]))) {
    const int count = std::max(leadingInt(source), 0);  // a negative one has too few
    // The real one checks for one word fewer than it reads, and crashes on
    // the last one missing; we refuse it with the usage.
    if (av.size() - 4 < 2 * static_cast<std::size_t>(count)) usage(prog);
    if (static_cast<std::size_t>(count) > kMaxVertices) throw GeneratorFailure(prog + ": too many vertices");
    for (int i = 0; i < count; ++i)
      verts.push_back({leadingReal(av[4 + 2 * static_cast<std::size_t>(i)]),
                       leadingReal(av[5 + 2 * static_cast<std::size_t>(i)])});
    an = 4 + 2 * static_cast<std::size_t>(count);
  } else {
    const std::optional<std::string> text = readFileText(in, source);
    if (!text) throw GeneratorFailure(source + ": cannot open");
    verts = readVertices(*text, source, result);
  }
  if (verts.size() < 3) throw GeneratorFailure(prog + ": not enough vertices");

  Prism prism(av[1], av[2], std::move(verts));
  // Values the real one would read past its last argument (it crashes):
  // refused with the usage.
  const auto value = [&](std::size_t i) -> double {
    if (i >= av.size()) usage(prog);
    return leadingReal(av[i]);
  };
  for (; an < av.size(); ++an) {
    const std::string& w = av[an];
    if (w[0] != '-') usage(prog);
    switch (w.size() > 1 ? w[1] : '\0') {
      case 'l':
        for (double& c : prism.length) c = value(++an);
        if (prism.length[2] < -kTiny) {
          prism.direction = -1;
        } else if (prism.length[2] > kTiny) {
          prism.direction = 1;
        } else {
          throw GeneratorFailure(prog + ": illegal extrusion vector");
        }
        prism.length_norm = std::sqrt(prism.length[0] * prism.length[0] + prism.length[1] * prism.length[1] +
                                      prism.length[2] * prism.length[2]);
        break;
      case 'r':
        prism.radius = value(++an);
        break;
      case 'e':
        prism.ends = !prism.ends;
        break;
      case 'c':
        prism.complete = !prism.complete;
        break;
      default:
        usage(prog);
    }
  }
  if (prism.radius > kTiny) {
    if (prism.radius > prism.direction * prism.length[2])
      throw GeneratorFailure(prog + ": rounding greater than height");
    prism.radius *= prism.direction;
    prism.rounded = true;
  }
  result.text = commandHeader(av);
  prism.write(result.text);
  checkOutput(in, result.text);
  return result;
}

}  // namespace parser
