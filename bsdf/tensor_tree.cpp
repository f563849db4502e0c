#include "bsdf/tensor_tree.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "bsdf/shirley_chiu.h"

namespace bsdf {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTiny = 1e-6;  // Radiance's FTINY

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// The incident and outgoing directions a distribution takes, as Radiance's
// SDqueryTre() checks them; transmission pairs the other way round are
// swapped (reciprocity). False when the pair does not fit.
bool orient(Distribution d, const Dir*& in, const Dir*& out) {
  switch (d) {
    case Distribution::front_reflection:
      return !((*out)[2] < 0 || (*in)[2] < 0);
    case Distribution::back_reflection:
      return !((*out)[2] > 0 || (*in)[2] > 0);
    case Distribution::front_transmission:
      if ((*out)[2] > 0) {
        if ((*in)[2] > 0) return false;
        std::swap(in, out);
      } else if ((*in)[2] < 0) {
        return false;
      }
      return true;
    case Distribution::back_transmission:
      if ((*in)[2] > 0) {
        if ((*out)[2] > 0) return false;
        std::swap(in, out);
      } else if ((*out)[2] < 0) {
        return false;
      }
      return true;
  }
  return false;
}

// `v` turned by `angle` (radians, right-handed) around +z.
Dir spin(const Dir& v, double angle) {
  if (angle == 0) return v;
  const double c = std::cos(angle), s = std::sin(angle);
  return {v[0] * c - v[1] * s, v[1] * c + v[0] * s, v[2]};
}

// The isotropic tree's incident coordinate.
double isoCoordinate(const Dir& in) { return (.5 - kTiny) - .5 * std::sqrt(in[0] * in[0] + in[1] * in[1]); }

}  // namespace

// Reads the nested braces into a tree, counting a leaf's values before
// anything is stored for them.
class TreeParser {
 public:
  TreeParser(std::string_view text, TensorTree& tree) : p_(text.data()), end_(text.data() + text.size()), t_(tree) {}

  void read() {
    t_.nodes_.assign(1, {});
    node(0, 0);
    skipSpace();
    if (p_ != end_) throw TreeError("extra characters after the tensor tree");
  }

 private:
  void skipSpace() {
    while (p_ != end_ && isSpace(*p_)) ++p_;
  }
  bool eat(char c) {
    skipSpace();
    if (p_ == end_ || *p_ != c) return false;
    ++p_;
    return true;
  }
  static bool ends(char c) { return isSpace(c) || c == ',' || c == '}'; }

  // How many values from here to the leaf's '}' (Radiance's count_values()).
  std::size_t countValues() const {
    const char* q = p_;
    std::size_t n = 0;
    for (;;) {
      while (q != end_ && isSpace(*q)) ++q;
      if (q == end_ || *q == '}') return n;
      while (q != end_ && !ends(*q)) ++q;
      ++n;
      while (q != end_ && isSpace(*q)) ++q;
      if (q != end_ && *q == ',') ++q;
    }
  }

  void node(std::uint32_t slot, int depth) {
    const int nd = t_.ndim_;
    if (!eat('{')) throw TreeError("missing '{' in tensor tree");
    skipSpace();
    if (p_ != end_ && *p_ == '{') {
      if (depth + 1 > TensorTree::kMaxDepth)
        throw TreeError("tensor tree nested deeper than " + std::to_string(TensorTree::kMaxDepth) + " levels");
      const auto first = static_cast<std::uint32_t>(t_.nodes_.size());
      t_.nodes_[slot] = {-1, first};
      t_.nodes_.resize(t_.nodes_.size() + (std::size_t{1} << nd));
      for (std::uint32_t k = 0; k < (1u << nd); ++k) node(first + k, depth + 1);
    } else {
      const std::size_t n = countValues();
      int lg = 0;
      while (lg * nd < 62 && (std::size_t{1} << (lg * nd)) < n) ++lg;
      if (lg * nd >= 62 || (std::size_t{1} << (lg * nd)) != n)
        throw TreeError("tensor tree leaf with " + std::to_string(n) + " values (not 2^" + std::to_string(nd) +
                        "k)");
      if (depth + lg > TensorTree::kMaxDepth)
        throw TreeError("tensor tree finer than 2^-" + std::to_string(TensorTree::kMaxDepth));
      t_.nodes_[slot] = {lg, static_cast<std::uint32_t>(t_.values_.size())};
      t_.values_.reserve(t_.values_.size() + n);
      for (std::size_t k = 0; k < n; ++k) t_.values_.push_back(value());
    }
    if (!eat('}')) throw TreeError("missing '}' in tensor tree");
    eat(',');
  }

  float value() {
    skipSpace();
    const char* start = p_;
    while (p_ != end_ && !ends(*p_)) ++p_;
    const std::string token(start, p_);
    char* stop = nullptr;
    double v = std::strtod(token.c_str(), &stop);
    if (token.empty() || *stop != '\0' || !std::isfinite(v))
      throw TreeError("'" + token.substr(0, 40) + "' is not a number in tensor tree");
    eat(',');
    if (v < 0) v = 0;  // Radiance does not allow negative values
    return static_cast<float>(v);
  }

  const char* p_;
  const char* end_;
  TensorTree& t_;
};

// Visits the cells of a tree whose coordinates in the dimensions of `mask`
// hold `pos` (Radiance's SDtraverseTre()).
class TreeWalker {
 public:
  template <class F>
  static void walk(const TensorTree& t, std::uint32_t idx, const double* cmin, double csiz, const double* pos,
                   unsigned mask, F& f) {
    const int nd = t.ndim_;
    const TensorTree::Node n = t.nodes_[idx];
    if (n.log2_grid < 0) {
      const double half = .5 * csiz;
      for (unsigned k = 0; k < (1u << nd); ++k) {
        double sub[4];
        bool skip = false;
        for (int i = 0; i < nd; ++i) {
          const bool upper = (k >> i) & 1u;
          if ((mask >> i) & 1u && upper != (pos[i] >= cmin[i] + half)) skip = true;
          sub[i] = cmin[i] + (upper ? half : 0.0);
        }
        if (!skip) walk(t, n.first + k, sub, half, pos, mask, f);
      }
      return;
    }
    const int lg = n.log2_grid, res = 1 << lg;
    const double cell = csiz / res;
    int lo[4] = {0, 0, 0, 0}, hi[4] = {1, 1, 1, 1};
    for (int i = 0; i < nd; ++i) {
      if ((mask >> i) & 1u) {
        lo[i] = std::clamp(static_cast<int>((pos[i] - cmin[i]) / cell), 0, res - 1);
        hi[i] = lo[i] + 1;
      } else {
        hi[i] = res;
      }
    }
    int at[4] = {lo[0], lo[1], lo[2], lo[3]};
    for (;;) {
      std::size_t index = 0;
      double bmin[4];
      for (int i = 0; i < nd; ++i) {
        index = (index << lg) + static_cast<std::size_t>(at[i]);
        bmin[i] = cmin[i] + cell * at[i];
      }
      f(t.values_[n.first + index], bmin, cell);
      int i = nd - 1;
      while (i >= 0 && ++at[i] == hi[i]) at[i] = lo[i], --i;
      if (i < 0) break;
    }
  }

  static double smallestLeaf(const TensorTree& t, std::uint32_t idx) {
    const TensorTree::Node n = t.nodes_[idx];
    if (n.log2_grid >= 0) return 1.0 / (1 << n.log2_grid);
    double m = 1.0;
    for (unsigned k = 0; k < (1u << t.ndim_); ++k) m = std::min(m, smallestLeaf(t, n.first + k));
    return .5 * m;
  }

  // SDavgTreBox(): the children's averages weighted by their overlap with
  // the box; in a grid, the cells the box touches.
  static double average(const TensorTree& t, std::uint32_t idx, const double* bmin, const double* bmax) {
    const int nd = t.ndim_;
    for (int i = 0; i < nd; ++i)
      if (bmin[i] >= 1. || bmax[i] <= 0 || bmin[i] >= bmax[i]) return 0;
    const TensorTree::Node n = t.nodes_[idx];
    if (n.log2_grid < 0) {
      double sum = 0, wsum = 1e-20;
      for (unsigned k = 0; k < (1u << nd); ++k) {
        double smin[4], smax[4], w = 1;
        for (int i = 0; i < nd && w > 0; ++i) {
          const double shift = (k >> i) & 1u ? 1. : 0.;
          smin[i] = std::max(0.0, 2. * bmin[i] - shift);
          smax[i] = std::min(1.0, 2. * bmax[i] - shift);
          w = smin[i] >= smax[i] ? 0 : w * (smax[i] - smin[i]);
        }
        if (w > 1e-10) {
          sum += w * average(t, n.first + k, smin, smax);
          wsum += w;
        }
      }
      return sum / wsum;
    }
    const int res = 1 << n.log2_grid;
    int lo[4] = {0, 0, 0, 0}, hi[4] = {1, 1, 1, 1};
    std::size_t count = 1;
    for (int i = 0; i < nd; ++i) {
      lo[i] = bmin[i] <= 0 ? 0 : static_cast<int>(res * bmin[i]);
      hi[i] = bmax[i] >= 1. ? res : static_cast<int>(res * bmax[i] + .999999);
      count *= static_cast<std::size_t>(hi[i] - lo[i]);
    }
    if (!count) return 0;
    double sum = 0;
    int at[4] = {lo[0], lo[1], lo[2], lo[3]};
    for (;;) {
      std::size_t index = 0;
      for (int i = 0; i < nd; ++i) index = (index << n.log2_grid) + static_cast<std::size_t>(at[i]);
      sum += t.values_[n.first + index];
      int i = nd - 1;
      while (i >= 0 && ++at[i] == hi[i]) at[i] = lo[i], --i;
      if (i < 0) break;
    }
    return sum / static_cast<double>(count);
  }

  // The smallest value over the whole tree, or over the lower half of
  // dimension 0 only.
  static float minimum(const TensorTree& t, std::uint32_t idx, bool lower_half) {
    const TensorTree::Node n = t.nodes_[idx];
    float m = 1e30f;
    if (n.log2_grid < 0) {
      for (unsigned k = 0; k < (1u << t.ndim_); ++k)
        if (!lower_half || !(k & 1u)) m = std::min(m, minimum(t, n.first + k, false));
      return m;
    }
    std::size_t count = std::size_t{1} << (t.ndim_ * n.log2_grid);
    if (lower_half && n.log2_grid > 0) count /= 2;  // dimension 0 is the slowest
    for (std::size_t k = 0; k < count; ++k) m = std::min(m, t.values_[n.first + k]);
    return m;
  }
};

TensorTree TensorTree::parse(std::string_view text, int ndim, Distribution d) {
  if (ndim != 3 && ndim != 4) throw TreeError("tensor trees have 3 or 4 dimensions");
  TensorTree t;
  t.ndim_ = ndim;
  t.distribution_ = d;
  TreeParser(text, t).read();
  t.computeExtrema();
  t.keepSlices();
  return t;
}

float TensorTree::lookup(const double* pos, double* cell_min, double& cell_size) const {
  double p[4];
  for (int i = 0; i < ndim_; ++i) p[i] = pos[i], cell_min[i] = 0;
  cell_size = 1;
  Node n = nodes_[0];
  while (n.log2_grid < 0) {
    unsigned k = 0;
    cell_size *= .5;
    for (int i = 0; i < ndim_; ++i) {
      p[i] *= 2.;
      const bool upper = p[i] >= 1.;
      if (upper) {
        k |= 1u << i;
        p[i] -= 1.;
        cell_min[i] += cell_size;
      }
    }
    n = nodes_[n.first + k];
  }
  const int res = 1 << n.log2_grid;
  std::size_t index = 0;
  cell_size /= res;
  for (int i = 0; i < ndim_; ++i) {
    const int at = std::clamp(static_cast<int>(res * p[i]), 0, res - 1);
    index = (index << n.log2_grid) + static_cast<std::size_t>(at);
    cell_min[i] += cell_size * at;
  }
  return values_[n.first + index];
}

bool TensorTree::gridPosition(const Dir& in_dir, const Dir& out_dir, double* pos) const {
  const Dir* in = &in_dir;
  const Dir* out = &out_dir;
  if (!orient(distribution_, in, out)) return false;
  if (ndim_ == 3) {
    const Dir turned = spin(*out, -std::atan2(-(*in)[1], -(*in)[0]));
    pos[0] = isoCoordinate(*in);
    const auto sq = diskToSquare(turned[0], turned[1]);
    pos[1] = sq[0], pos[2] = sq[1];
  } else {
    const auto a = diskToSquare(-(*in)[0], -(*in)[1]);
    const auto b = diskToSquare((*out)[0], (*out)[1]);
    pos[0] = a[0], pos[1] = a[1], pos[2] = b[0], pos[3] = b[1];
  }
  return true;
}

double TensorTree::average(const double* bmin, const double* bmax) const {
  return TreeWalker::average(*this, 0, bmin, bmax);
}

double TensorTree::evaluate(const Dir& in, const Dir& out) const {
  double pos[4], cmin[4], size = 0;
  if (!gridPosition(in, out, pos)) return 0;
  auto y = lookup(pos, cmin, size);
  // The position-specific perturbation breaks ties between equal cells.
  double d = 0;
  for (int i = 0; i < ndim_; ++i) {
    const double f = static_cast<double>(2 << i) / (cmin[i] + .01687);
    d += f - static_cast<double>(static_cast<long long>(f)) - .5;
  }
  y = static_cast<float>(y * (1. + 1e-4 * d));
  return y;
}

void TensorTree::minPairSolidAngle(const Dir& v1, const Dir& v2, double& psa) const {
  double pos[4], cmin[4], size = 0;
  if (!gridPosition(v1, v2, pos)) return;
  (void)lookup(pos, cmin, size);
  const double p = kPi * size * size;
  if (p > 0 && p < psa) psa = p;
}

bool TensorTree::sliceAt(const Dir& in, double* pos, bool& rev) const {
  rev = false;
  switch (distribution_) {
    case Distribution::front_reflection:
      if (in[2] < 0) return false;
      break;
    case Distribution::back_reflection:
      if (in[2] > 0) return false;
      break;
    case Distribution::front_transmission:
      rev = in[2] < 0;
      break;
    case Distribution::back_transmission:
      rev = in[2] > 0;
      break;
  }
  double coord[2] = {0, 0};
  if (ndim_ == 3) {
    coord[0] = isoCoordinate(in);
  } else {
    const auto sq = rev ? diskToSquare(in[0], in[1]) : diskToSquare(-in[0], -in[1]);
    coord[0] = sq[0], coord[1] = sq[1];
  }
  const int nic = ndim_ - 2;
  for (int i = 0; i < 4; ++i) pos[i] = 0;
  for (int i = 0; i < nic; ++i) pos[i + 2 * rev] = std::floor(coord[i] / quantum_) * quantum_ + .5 * quantum_;
  return true;
}

void TensorTree::buildSlice(const double* pos, bool rev, Slice& s) const {
  s = Slice{};
  s.isotropic = ndim_ == 3;
  // Radiance's sides after reciprocity: outgoing to the back for back
  // reflection and for transmission from the front.
  const bool from_front = rev ? distribution_ != Distribution::front_transmission
                              : distribution_ == Distribution::front_transmission;
  s.emit_back = distribution_ == Distribution::back_reflection ||
                ((distribution_ == Distribution::front_transmission || distribution_ == Distribution::back_transmission) &&
                 from_front);
  if (ndim_ == 3 && rev) return;  // Radiance does not use reciprocity here: nothing to sample
  const int nic = ndim_ - 2;
  const unsigned mask = ((1u << nic) - 1u) << (2 * rev);
  double wmin = 1, wmax = 0, sum = 0;
  auto visit = [&](float value, const double* cmin, double csiz) {
    Cell c{};
    if (rev) {
      c.min[0] = 1. - cmin[0] - csiz, c.min[1] = 1. - cmin[1] - csiz;
    } else {
      c.min[0] = cmin[nic], c.min[1] = cmin[nic + 1];
    }
    c.size = csiz;
    c.value = value;
    wmin = std::min(wmin, csiz), wmax = std::max(wmax, csiz);
    sum += value * csiz * csiz;
    s.cells.push_back(c);
    s.cumulative.push_back(sum);
  };
  const double origin[4] = {0, 0, 0, 0};
  TreeWalker::walk(*this, 0, origin, 1.0, pos, mask, visit);
  s.total = kPi * (sum + 1e-20 / 65536. / 65536.);
  s.min_psa = kPi * wmin * wmin;
  s.max_psa = kPi * wmax * wmax;
}

int TensorTree::sliceIndex(const double* pos, bool rev) const {
  const int res = kept_resolution_;
  const auto at = [&](double p) { return std::clamp(static_cast<int>(p * res), 0, res - 1); };
  if (ndim_ == 3) return at(pos[0]);
  return at(pos[2 * rev]) * res + at(pos[2 * rev + 1]);
}

void TensorTree::keepSlices() {
  forward_.clear(), reverse_.clear();
  kept_resolution_ = 0;
  const int nic = ndim_ - 2;
  const double res = 1.0 / finest_;
  // At most 2^18 cells a side (every slice has up to res^2), about 10 MB.
  if (std::pow(res, nic + 2) > 262144.0) return;
  kept_resolution_ = static_cast<int>(res + .5);
  const int count = nic == 1 ? kept_resolution_ : kept_resolution_ * kept_resolution_;
  const bool transmits =
      distribution_ == Distribution::front_transmission || distribution_ == Distribution::back_transmission;
  for (const bool rev : {false, true}) {
    if (rev && (!transmits || ndim_ == 3)) continue;
    auto& kept = rev ? reverse_ : forward_;
    kept.resize(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
      double pos[4] = {0, 0, 0, 0};
      if (nic == 1) {
        pos[0] = (k + .5) / kept_resolution_;
      } else {
        pos[2 * rev] = (k / kept_resolution_ + .5) / kept_resolution_;
        pos[2 * rev + 1] = (k % kept_resolution_ + .5) / kept_resolution_;
      }
      buildSlice(pos, rev, kept[static_cast<std::size_t>(k)]);
    }
  }
}

const TensorTree::Slice* TensorTree::slice(const Dir& in, Slice& scratch) const {
  double pos[4];
  bool rev = false;
  if (!sliceAt(in, pos, rev)) return nullptr;
  const auto& kept = rev ? reverse_ : forward_;
  if (kept_resolution_ && !kept.empty()) return &kept[static_cast<std::size_t>(sliceIndex(pos, rev))];
  buildSlice(pos, rev, scratch);
  return &scratch;
}

void TensorTree::directionSolidAngles(const Dir& v, double& min_psa, double& max_psa) const {
  Slice scratch;
  const Slice* s = slice(v, scratch);
  if (!s) return;
  if (s->max_psa > max_psa) max_psa = s->max_psa;
  if (s->min_psa > 0 && s->min_psa < min_psa) min_psa = s->min_psa;
}

double TensorTree::hemispherical(const Dir& in) const {
  Slice scratch;
  const Slice* s = slice(in, scratch);
  return s ? s->total : 0.0;
}

bool TensorTree::sample(const Dir& in, double x, double u, double v, Dir& out, double& total) const {
  Slice scratch;
  const Slice* s = slice(in, scratch);
  total = 0;
  if (!s) return false;
  total = s->total;
  if (total <= 1e-6 || s->cells.empty()) return false;
  // The first cell whose running sum passes x times the whole (empty cells
  // never do).
  const double target = x * s->cumulative.back();
  auto it = std::upper_bound(s->cumulative.begin(), s->cumulative.end(), target);
  if (it == s->cumulative.end()) --it;
  auto k = static_cast<std::size_t>(it - s->cumulative.begin());
  while (k > 0 && s->cells[k].value <= 0) --k;
  const Cell& c = s->cells[k];
  const auto disk = squareToDisk(c.min[0] + u * c.size, c.min[1] + v * c.size);
  double z = 1. - disk[0] * disk[0] - disk[1] * disk[1];
  z = std::sqrt(std::max(0.0, z));
  Dir d{disk[0], disk[1], s->emit_back ? -z : z};
  if (s->isotropic) d = spin(d, std::atan2(-in[1], -in[0]));
  out = d;
  return true;
}

void TensorTree::computeExtrema() {
  double step = TreeWalker::smallestLeaf(*this, 0);
  finest_ = step;
  quantum_ = std::min(1. / 256., step);
  min_psa_ = kPi * step * step;
  step = std::max(step, 1. / 32.);  // a 1/32 resolution is good enough
  max_hemi_ = 0;
  const double limit = ndim_ == 3 ? .5 - kTiny : 1. - kTiny;
  double bmin[4] = {0, 0, 0, 0}, bmax[4] = {1, 1, 1, 1};
  for (bmin[0] = 0; bmin[0] < limit; bmin[0] += step) {
    bmax[0] = bmin[0] + step;
    if (ndim_ == 3) {
      max_hemi_ = std::max(max_hemi_, average(bmin, bmax));
      continue;
    }
    for (bmin[1] = 0; bmin[1] < limit; bmin[1] += step) {
      bmax[1] = bmin[1] + step;
      max_hemi_ = std::max(max_hemi_, average(bmin, bmax));
    }
  }
  max_hemi_ *= kPi;
}

double TensorTree::subtractMinimum() {
  const double vmaxmin = 1.5 / kPi;
  const float vmin = std::min(static_cast<float>(vmaxmin), TreeWalker::minimum(*this, 0, ndim_ == 3));
  if (vmin >= static_cast<float>(vmaxmin) || vmin <= .01 / kPi) return 0;  // not worth bothering about
  for (float& f : values_) f = std::max(0.f, f - vmin);
  max_hemi_ -= kPi * vmin;
  keepSlices();
  return kPi * vmin;
}

}  // namespace bsdf
