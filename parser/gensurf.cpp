#include "parser/gensurf.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "parser/gen_functions.h"
#include "rad/maths.h"

namespace parser {
namespace {

constexpr double kTiny = 1e-6;  // gensurf's FTINY
// Rows longer than this are refused as the real one refuses rows it cannot
// allocate.
constexpr int kMaxColumns = 10'000'000;

using Vec = std::array<double, 3>;

[[noreturn]] void usage(const std::string& prog) {
  throw GeneratorFailure("Usage: " + prog + " material name x(s,t) y(s,t) z(s,t) m n [-s][-o][-e expr][-f file]");
}

Vec minus(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
// a + f b
Vec sum(const Vec& a, const Vec& b, double f) { return {a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2]}; }

// Radiance's normalize(): near unit length it divides by a first-order
// estimate of the length, as the real one does (the digits depend on it).
double normalize(Vec& v) {
  double d = dot(v, v);
  if (d == 0.0) return 0.0;
  double len;
  if (d <= 1.0 + kTiny && d >= 1.0 - kTiny) {
    len = 0.5 + 0.5 * d;
    d = 2.0 - len;
  } else {
    len = std::sqrt(d);
    d = 1.0 / len;
  }
  for (double& c : v) c *= d;
  return len;
}

// Radiance's invmat4: Gauss-Jordan with partial pivoting; false when a
// pivot is no bigger than FTINY.
bool invert(std::array<std::array<double, 4>, 4>& m) {
  std::array<std::array<double, 4>, 4> a = m;
  std::array<std::array<double, 4>, 4> inv{};
  for (int i = 0; i < 4; ++i) inv[i][i] = 1.0;
  for (int i = 0; i < 4; ++i) {
    double best = kTiny;
    int pivot = -1;
    for (int k = i; k < 4; ++k) {
      const double mag = a[k][i] >= 0 ? a[k][i] : -a[k][i];
      if (mag > best) {
        best = mag;
        pivot = k;
      }
    }
    if (pivot < 0) return false;
    if (pivot != i) {
      std::swap(a[i], a[pivot]);
      std::swap(inv[i], inv[pivot]);
    }
    const double p = a[i][i];
    for (int k = 0; k < 4; ++k) {
      a[i][k] /= p;
      inv[i][k] /= p;
    }
    for (int j = 0; j < 4; ++j) {
      if (j == i) continue;
      const double f = a[j][i];
      for (int k = 0; k < 4; ++k) {
        a[j][k] -= a[i][k] * f;
        inv[j][k] -= inv[i][k] * f;
      }
    }
  }
  m = inv;
  return true;
}

// Recorded values of a data file: (m+1) x (n+1) at the vertices (with a
// border) or m x n at the centres, s varying fastest; one value or a triplet
// per point.
struct DataGrid {
  bool border = true;
  bool triplets = false;
  int m = 0, n = 0;
  std::vector<double> values;

  // Component `c` (0 for single values) at (s, t), bilinear between the
  // recorded points, the nearest cell's interpolation beyond them.
  double at(int c, double u, double v) const {
    int i, j;
    if (border) {
      u *= m - 1;
      v *= n - 1;
    } else {
      u = u * m - .5;
      v = v * n - .5;
    }
    i = rad::truncateLikeX86(u);
    j = rad::truncateLikeX86(v);
    if (i < 0)
      i = 0;
    else if (i > m - 2)
      i = m - 2;
    if (j < 0)
      j = 0;
    else if (j > n - 2)
      j = n - 2;
    const int stride = triplets ? 3 : 1;
    const std::size_t base = static_cast<std::size_t>(stride) * (static_cast<std::size_t>(j) * m + i) + c;
    const std::size_t row = static_cast<std::size_t>(stride) * m;
    const double d00 = values[base], d01 = values[base + stride];
    const double d10 = values[base + row], d11 = values[base + row + stride];
    return (j + 1 - v) * ((i + 1 - u) * d00 + (u - i) * d01) + (v - j) * ((i + 1 - u) * d10 + (u - i) * d11);
  }
};

// Radiance's fgetword: a word up to 63 characters, quotes grouping blanks.
bool nextWord(const std::string& text, std::size_t& at, std::string& word) {
  word.clear();
  const auto get = [&]() -> int { return at < text.size() ? static_cast<unsigned char>(text[at++]) : EOF; };
  int c;
  do c = get();
  while (c != EOF && std::isspace(c));
  int quote = 0;
  if (c == '"' || c == '\'') {
    quote = c;
    c = get();
  }
  int room = 64;
  while (c != EOF) {
    if (c == quote) {
      quote = 0;
    } else if (quote == 0 && (c == '"' || c == '\'')) {
      quote = c;
    } else {
      if (quote == 0 && std::isspace(c)) break;
      if (--room <= 0) break;
      word.push_back(static_cast<char>(c));
    }
    c = get();
  }
  return !(c == EOF && word.empty());
}

// Radiance's isflt: optional blanks and sign, digits with an optional point,
// an exponent with digits; nothing after.
bool isFloatWord(const std::string& w) {
  const char* s = w.c_str();
  while (std::isspace(static_cast<unsigned char>(*s))) ++s;
  s += (*s == '-') | (*s == '+');
  const char* cp = s;
  while (std::isdigit(static_cast<unsigned char>(*cp))) ++cp;
  if (*cp == '.') {
    ++cp;
    ++s;
    while (std::isdigit(static_cast<unsigned char>(*cp))) ++cp;
  }
  if (cp == s) return false;
  if (*cp == 'e' || *cp == 'E') {
    ++cp;
    if (std::isspace(static_cast<unsigned char>(*cp))) return false;
    // iskip: optional blanks, sign, then digits
    while (std::isspace(static_cast<unsigned char>(*cp))) ++cp;
    cp += (*cp == '-') | (*cp == '+');
    if (!std::isdigit(static_cast<unsigned char>(*cp))) return false;
    while (std::isdigit(static_cast<unsigned char>(*cp))) ++cp;
  }
  return *cp == '\0';
}

DataGrid loadData(const GeneratorInput& in, const std::string& file, int m, int n, int point_size) {
  DataGrid g;
  g.triplets = point_size == 3;
  g.m = m + 1;
  g.n = n + 1;
  std::string text;
  std::string name = file;
  if (file == "-") {
    name = "<stdin>";
    text = standardInput(in);
  } else {
    std::optional<std::string> read = readFileText(in, file);
    if (!read) throw GeneratorFailure(file + ": cannot open");
    text = std::move(*read);
  }
  long long left = static_cast<long long>(g.m) * g.n * point_size;
  std::size_t at = 0;
  std::string word;
  while (left > 0 && nextWord(text, at, word)) {
    if (!isFloatWord(word)) throw GeneratorFailure(name + ": garbled data value: " + word);
    g.values.push_back(std::atof(word.c_str()));
    --left;
  }
  if (left == static_cast<long long>(m + n + 1) * point_size) {  // no border after all
    g.border = false;
    g.m = m;
    g.n = n;
    left = 0;
  }
  if (g.m < 2 || g.n < 2 || left != 0 || nextWord(text, at, word))
    throw GeneratorFailure(name + ": bad number of data points");
  return g;
}

struct Point {
  int valid = 0;   // 0, 1, or (OBJ output) the vertex's number
  int nvalid = 0;  // the OBJ normal's number, 0 for none
  Vec p{0, 0, 0};
  Vec n{0, 0, 0};
  double uv[2] = {0, 0};
};

// A row of points with one more at each end: index -1 .. size + 1.
class Row {
 public:
  explicit Row(int size) : points_(static_cast<std::size_t>(size) + 3) {}
  Point& operator[](int i) { return points_[static_cast<std::size_t>(i + 1)]; }

 private:
  std::vector<Point> points_;
};

class Surface {
 public:
  Surface(const std::vector<std::string>& av, GeneratorFunctions& f, GeneratorOutput& out)
      : mat_(av[1]), name_(av[2]), f_(f), out_(out) {}

  bool smooth = false, obj = false, reverse = false;
  int fx = -1, fy = -1, fz = -1;  // functions, or -1 for data
  const DataGrid* data = nullptr;
  bool check_valid = false;

  // The points of the row at s: one beyond each end when smoothing, and
  // none outside [0, 1] otherwise (the row keeps what it had).
  void computeRow(double s, Row& row, int size) {
    int i = 0, end = size;
    if (smooth) {
      i = -1;
      end = size + 1;
    } else if (s < -kTiny || s > 1.0 + kTiny) {
      return;
    }
    for (; i <= end; ++i) {
      const double st[2] = {s, static_cast<double>(i) / size};
      Point& pt = row[i];
      if (check_valid && f_.callNamed("valid", st, out_.warnings) <= 0.0) {
        pt.valid = 0;
        pt.p = {0, 0, 0};
        pt.uv[0] = pt.uv[1] = 0;
      } else {
        pt.valid = 1;
        pt.p[0] = coordinate(0, fx, st);
        pt.p[1] = coordinate(1, fy, st);
        pt.p[2] = coordinate(2, fz, st);
        pt.uv[0] = st[0];
        pt.uv[1] = st[1];
      }
    }
  }

  // The normals of row r1 from its neighbours (smoothing only); an invalid
  // point keeps the normal it had.
  void computeNormals(Row& r0, Row& r1, Row& r2, int size) const {
    if (!smooth) return;
    for (int j = 0; j <= size; ++j) {
      Point& pt = r1[j];
      if (!pt.valid) continue;
      Vec v1, v2;
      if (!r0[j].valid) {
        if (!r2[j].valid) {
          pt.n = {0, 0, 0};
          continue;
        }
        v1 = minus(r2[j].p, pt.p);
      } else if (!r2[j].valid) {
        v1 = minus(pt.p, r0[j].p);
      } else {
        v1 = minus(r2[j].p, r0[j].p);
      }
      if (!r1[j - 1].valid) {
        if (!r1[j + 1].valid) {
          pt.n = {0, 0, 0};
          continue;
        }
        v2 = minus(r1[j + 1].p, pt.p);
      } else if (!r1[j + 1].valid) {
        v2 = minus(pt.p, r1[j - 1].p);
      } else {
        v2 = minus(r1[j + 1].p, r1[j - 1].p);
      }
      pt.n = reverse ? cross(v2, v1) : cross(v1, v2);
      normalize(pt.n);
    }
  }

  void objHeader() {
    appendFormat(out_.text, "\nusemtl %s\n\no %s\n\n", mat_.c_str(), name_.c_str());
  }

  void objRow(Row& row, int size) {
    for (int j = 0; j <= size; ++j) {
      Point& pt = row[j];
      if (!pt.valid) continue;
      appendFormat(out_.text, "v %18.12g %18.12g %18.12g\n", pt.p[0], pt.p[1], pt.p[2]);
      pt.valid = ++vertices_;
      appendFormat(out_.text, "\tvt %.9g %.9g\n", pt.uv[0], pt.uv[1]);
      if (!smooth || dot(pt.n, pt.n) <= kTiny * kTiny) {
        pt.nvalid = 0;
      } else if (std::fabs(pt.n[0] - prev_normal_[0]) <= kTiny && std::fabs(pt.n[1] - prev_normal_[1]) <= kTiny &&
                 std::fabs(pt.n[2] - prev_normal_[2]) <= kTiny) {
        pt.nvalid = normals_;
      } else {
        appendFormat(out_.text, "\tvn %.9g %.9g %.9g\n", pt.n[0], pt.n[1], pt.n[2]);
        pt.nvalid = ++normals_;
        prev_normal_ = pt.n;
      }
    }
  }

  // One cell of the grid: a quadrilateral when its two triangles are
  // coplanar, else the triangles that are not degenerate.
  void square(const Point* p0, const Point* p1, const Point* p2, const Point* p3) {
    if (reverse) std::swap(p1, p2);
    Vec vc1{}, vc2{};
    bool ok1 = p0->valid && p1->valid && p2->valid;
    if (ok1) {
      vc1 = cross(minus(p1->p, p0->p), minus(p2->p, p0->p));
      ok1 = normalize(vc1) != 0.0;
    }
    bool ok2 = p1->valid && p2->valid && p3->valid;
    if (ok2) {
      vc2 = cross(minus(p2->p, p3->p), minus(p1->p, p3->p));
      ok2 = normalize(vc2) != 0.0;
    }
    if (!ok1 && !ok2) return;
    const bool flat = ok1 && ok2 && dot(vc1, vc2) >= 1.0 - kTiny * kTiny;
    if (obj) {
      if (flat) {
        face({p0, p1, p3, p2});
        return;
      }
      if (ok1) face({p0, p1, p2});
      if (ok2) face({p2, p1, p3});
      return;
    }
    std::array<Vec, 4> interp{};
    const int axis = normalInterpolation(interp, *p0, *p1, *p2, *p3);
    if (flat) {
      Vec last = sum(sum(interp[3], vc1, -0.5), vc2, -0.5);
      polygon(axis, interp, last, {p0, p1, p3, p2});
      return;
    }
    if (ok1) polygon(axis, interp, sum(interp[3], vc1, -1.0), {p0, p1, p2});
    if (ok2) polygon(axis, interp, sum(interp[3], vc2, -1.0), {p2, p1, p3});
  }

 private:
  double coordinate(int c, int fn, const double st[2]) {
    if (fn >= 0) return f_.call(fn, std::span<const double>(st, 2), out_.warnings);
    return data->at(data->triplets ? c : 0, st[0], st[1]);
  }

  void vec(const Vec& v) { appendFormat(out_.text, "%18.12g %18.12g %18.12g\n", v[0], v[1], v[2]); }

  void face(std::initializer_list<const Point*> pts) {
    out_.text += 'f';
    for (const Point* p : pts) {
      const int pi = p->valid ? p->valid - vertices_ - 1 : 0;
      const int ni = p->nvalid ? p->nvalid - normals_ - 1 : 0;
      appendFormat(out_.text, " %d/%d/%d", pi, pi, ni);
    }
    out_.text += '\n';
  }

  void polygon(int axis, const std::array<Vec, 4>& interp, const Vec& last, std::initializer_list<const Point*> pts) {
    appendFormat(out_.text, "\n%s ", mat_.c_str());
    if (axis != -1) {
      appendFormat(out_.text, "texfunc Phong\n4 surf_dx surf_dy surf_dz surf.cal\n0\n13\t%d\n", axis);
      vec(interp[0]);
      vec(interp[1]);
      vec(interp[2]);
      vec(last);
      out_.text += "\nPhong ";
    }
    appendFormat(out_.text, "polygon %s.%d\n0\n0\n%d\n", name_.c_str(), ++polygons_, static_cast<int>(pts.size() * 3));
    for (const Point* p : pts) vec(p->p);
  }

  // The coefficients of the normal as a bilinear function of the two
  // coordinates across the dominant axis (surf.cal's), from the four
  // corners' normals: the axis, or -1 when not smoothing or singular.
  int normalInterpolation(std::array<Vec, 4>& res, const Point& p0, const Point& p1, const Point& p2,
                          const Point& p3) const {
    if (!smooth) return -1;
    Vec v1 = sum(sum(sum(p0.n, p1.n, 1.0), p2.n, 1.0), p3.n, 1.0);
    const auto mag = [](double x) { return x >= 0 ? x : -x; };
    int ax = mag(v1[0]) > mag(v1[1]) ? 0 : 1;
    ax = mag(v1[ax]) > mag(v1[2]) ? ax : 2;
    const int u = (ax + 1) % 3, v = (ax + 2) % 3;
    std::array<std::array<double, 4>, 4> eq{};
    const Point* corners[4] = {&p0, &p1, &p2, &p3};
    for (int k = 0; k < 4; ++k) eq[k] = {corners[k]->p[u] * corners[k]->p[v], corners[k]->p[u], corners[k]->p[v], 1.0};
    if (!invert(eq)) return -1;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 3; ++i)
        res[j][i] = eq[j][0] * p0.n[i] + eq[j][1] * p1.n[i] + eq[j][2] * p2.n[i] + eq[j][3] * p3.n[i];
    return ax;
  }

  std::string mat_, name_;
  GeneratorFunctions& f_;
  GeneratorOutput& out_;
  int vertices_ = 0, normals_ = 0, polygons_ = 0;
  Vec prev_normal_{0, 0, 0};
};

}  // namespace

GeneratorOutput gensurf(const std::vector<std::string>& av, const GeneratorInput& in) {
  const std::string prog = av.empty() ? "gensurf" : av[0];
  if (av.size() < 8) usage(prog);
  GeneratorFunctions f(prog);
  GeneratorOutput out;
  Surface surf(av, f, out);
  for (std::size_t i = 8; i < av.size(); ++i) {
    if (f.takeOption(av, i, in)) {
      continue;
    }
    if (av[i] == "-s") {
      surf.smooth = true;
    } else if (av[i] == "-o") {
      surf.obj = true;
    } else if (av[i] == "-i") {
      surf.reverse = true;
    } else {
      usage(prog);
    }
  }
  const bool from_data = av[5] == "-" || isReadableFile(in, av[5]);
  const bool triplets = from_data && av[5] == av[3] && av[5] == av[4];
  if (!triplets) {
    surf.fx = f.defineFunction("x(s,t)", "s,t", av[3]);
    surf.fy = f.defineFunction("y(s,t)", "s,t", av[4]);
  }
  if (!from_data) surf.fz = f.defineFunction("z(s,t)", "s,t", av[5]);
  const int em = f.addValue("m", av[6]);
  const int en = f.addValue("n", av[7]);
  f.build();
  const int m = rad::truncateLikeX86(f.value(em, out.warnings) + .5);
  const int n = rad::truncateLikeX86(f.value(en, out.warnings) + .5);
  if (m <= 0 || n <= 0) usage(prog);
  checkWork(in, (m + 3.0) * (n + 3.0));
  DataGrid grid;
  if (from_data) {
    grid = loadData(in, av[5], m, n, triplets ? 3 : 1);
    surf.data = &grid;
  }
  if (n > kMaxColumns) throw GeneratorFailure(prog + ": out of memory");
  surf.check_valid = f.definesFunction("valid", 2);

  out.text = commandHeader(av);
  Row rows[3] = {Row(n), Row(n), Row(n)};
  Row* r0 = &rows[0];
  Row* r1 = &rows[1];
  Row* r2 = &rows[2];
  surf.computeRow(-1.0 / m, *r0, n);
  surf.computeRow(0.0, *r1, n);
  surf.computeRow(1.0 / m, *r2, n);
  surf.computeNormals(*r0, *r1, *r2, n);
  if (surf.obj) {
    surf.objHeader();
    surf.objRow(*r1, n);
  }
  for (int i = 0; i < m; ++i) {
    Row* const oldest = r0;
    r0 = r1;
    r1 = r2;
    r2 = oldest;
    surf.computeRow(static_cast<double>(i + 2) / m, *r2, n);
    surf.computeNormals(*r0, *r1, *r2, n);
    if (surf.obj) surf.objRow(*r1, n);
    for (int j = 0; j < n; ++j) {
      bool orient = (j & 1) != 0;
      Row& a = *r0;
      Row& b = *r1;
      if (!(a[j].valid && b[j + 1].valid))
        orient = true;
      else if (!(b[j].valid && a[j + 1].valid))
        orient = false;
      if (orient)
        surf.square(&a[j], &b[j], &a[j + 1], &b[j + 1]);
      else
        surf.square(&b[j], &b[j + 1], &a[j], &a[j + 1]);
    }
    checkOutput(in, out.text);
  }
  return out;
}

}  // namespace parser
