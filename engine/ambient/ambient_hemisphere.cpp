#include "engine/ambient/ambient_hemisphere.h"

#include <algorithm>
#include <cmath>

namespace engine {

namespace {

constexpr int kMinCachedDivisions = 7;  // Radiance's MINADIV

double maxChannel(const rad::Color& c) { return std::max({c[0], c[1], c[2]}); }
double meanChannel(const rad::Color& c) { return (double(c[0]) + c[1] + c[2]) / 3.0; }

struct Cell {
  Vec3 hit_world = Vec3::Zero();  // first sample's hit point (far hits clipped)
  rad::Color radiance;            // mean radiance of the cell's samples
  int samples = 0;
  double inv_distance = 0.0;        // 1 / the nearest of the cell's sample distances
  double brightness_squares = 0.0;  // Σ brightness² of the cell's samples
};

// The sample grid and the frame it is mapped into. Cells are indexed
// (i, j) = (row along uy, column along ux) as i * n + j.
class Hemisphere {
 public:
  Hemisphere(const HemisphereSettings& settings, const AmbientQuery& query, int side_sign, int n,
             const rad::Color& ray_coefficient, Sampler& sampler, AmbientTraceFn trace)
      : settings_(settings), query_(query), n_(n), trace_(trace), sampler_(sampler), cells_(n * n) {
    normal_ = side_sign * query.surface_normal_world;
    transmitted_ = side_sign < 0;
    // A random rotation of the tangent frame about the normal, so that
    // neighbouring hemispheres do not share their stratification pattern.
    Vec3 a, b;
    orthonormalBasis(normal_, a, b);
    const double phi = 2.0 * kPi * sampler.next1D();
    ux_ = std::cos(phi) * a + std::sin(phi) * b;
    uy_ = normal_.cross(ux_);
    sample_ray_.coefficient = ray_coefficient;
    sample_ray_.parent_weight = query.ray_weight;
    sample_ray_.transmitted = transmitted_;
    sample_ray_.ambient_depth = query.ambient_depth + 1;
    sample_ray_.ray.origin_world = query.point_world;
  }

  int n() const { return n_; }
  Cell& cell(int i, int j) { return cells_[i * n_ + j]; }
  const std::vector<Cell>& cells() const { return cells_; }
  const Vec3& normal() const { return normal_; }
  const Vec3& ux() const { return ux_; }
  const Vec3& uy() const { return uy_; }

  // The k-th sample of cell (i, j); false when the tracer refused the ray.
  bool sample(int i, int j, int k) {
    const double s0 = sampler_.next1D(), s1 = sampler_.next1D();
    double x, y;
    squareToDisk((j + s1) / n_, (i + s0) / n_, x, y);
    const double z = std::sqrt(std::max(0.0, 1.0 - x * x - y * y));
    sample_ray_.ray.dir_world = (x * ux_ + y * uy_ + z * normal_).normalized();
    const AmbientSampleResult r = trace_(sample_ray_);
    if (!r.traced || !(r.distance_world > kTiny)) return false;
    Cell& c = cell(i, j);
    c.samples = k + 1;
    if (k == 0 || r.distance_world * c.inv_distance < 1.0) c.inv_distance = 1.0 / r.distance_world;
    const double bs = rad::brightness(r.radiance);
    c.brightness_squares = (k == 0 ? 0.0 : c.brightness_squares) + bs * bs;
    if (k == 0) {
      const double d = std::min(r.distance_world, settings_.clip_distance_world);
      c.hit_world = query_.point_world + d * sample_ray_.ray.dir_world;
      c.radiance = r.radiance;
    } else {  // running mean of the cell's samples
      c.radiance = c.radiance * static_cast<float>(double(k) / (k + 1)) +
                   r.radiance * static_cast<float>(1.0 / (k + 1));
    }
    return true;
  }

  rad::Color mean() const {
    double s[3] = {0, 0, 0};
    for (const Cell& c : cells_)
      for (int ch = 0; ch < 3; ++ch) s[ch] += c.radiance[ch];
    const double inv = 1.0 / (n_ * n_);
    return {static_cast<float>(s[0] * inv), static_cast<float>(s[1] * inv), static_cast<float>(s[2] * inv)};
  }

  void superSample(int count);
  double varianceOfMean() const;

 private:
  const HemisphereSettings& settings_;
  const AmbientQuery& query_;
  int n_;
  AmbientTraceFn trace_;
  Sampler& sampler_;
  std::vector<Cell> cells_;
  Vec3 normal_, ux_, uy_;
  bool transmitted_ = false;
  AmbientSampleRay sample_ray_;
};

// -as: `count` extra samples spread over the cells in proportion to a
// variance estimate from the differences between neighbouring cells
// (relative squared differences, as Radiance's getambdiffs, then a small
// blur so that lone outliers also pull samples into their neighbours).
void Hemisphere::superSample(int count) {
  const int n = n_;
  std::vector<double> raw(n * n, 0.0), terms(n * n, 0.0), est(n * n, 0.0);
  auto b = [&](int i, int j) { return rad::brightness(cells_[i * n + j].radiance); };
  auto pair = [&](int i0, int j0, int i1, int j1) {
    const double b0 = b(i0, j0), b1 = b(i1, j1), d = b0 - b1;
    const double e = d * d / (b0 + b1 + kTiny);
    raw[i0 * n + j0] += e, raw[i1 * n + j1] += e;
    terms[i0 * n + j0] += 1, terms[i1 * n + j1] += 1;
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i) pair(i, j, i - 1, j);
      if (j) pair(i, j, i, j - 1);
      if (i && j) pair(i, j, i - 1, j - 1);
    }
  // An interior cell has 6 neighbour terms; scale border cells up to match.
  for (int c = 0; c < n * n; ++c) raw[c] *= terms[c] > 0 ? 6.0 / terms[c] : 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double sum = 0.5 * raw[i * n + j], w = 0.5;
      const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
      for (int k = 0; k < 4; ++k) {
        const int ii = i + di[k], jj = j + dj[k];
        if (ii < 0 || jj < 0 || ii >= n || jj >= n) continue;
        sum += 0.125 * raw[ii * n + jj];
        w += 0.125;
      }
      est[i * n + j] = sum / w;
    }
  double remaining = 0.0;
  for (double e : est) remaining += e;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (remaining <= kTiny) return;
      const double e = est[i * n + j];
      // Stochastic rounding keeps the expected total equal to `count`.
      const int extra = static_cast<int>(e / remaining * count + sampler_.next1D());
      for (int k = 1; k <= extra; ++k) {
        if (!sample(i, j, k)) break;
        if (--count == 0) return;
      }
      remaining -= e;
    }
}

// The variance of mean()'s brightness, from the strata, which are
// independent. A super-sampled stratum knows its own spread: its samples'
// variance over their count. A stratum of one sample varies about as much as
// it differs from its neighbours (d² / (1 + 1/m) against a neighbour of m
// samples); neighbours also differ by the light's real variation across the
// hemisphere, so that part errs high where the variation is sharp (a lamp's
// edge). Strata whose every ray was refused count as black in the mean and
// add nothing here.
double Hemisphere::varianceOfMean() const {
  const int n = n_;
  auto b = [&](int i, int j) { return rad::brightness(cells_[i * n + j].radiance); };
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Cell& c = cells_[i * n + j];
      if (c.samples >= 2) {
        const double m = c.samples, mean = b(i, j);
        sum += std::max(0.0, c.brightness_squares - m * mean * mean) / (m - 1.0) / m;
        continue;
      }
      if (c.samples == 0) continue;
      double single = 0.0;
      int pairs = 0;
      const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
      for (int k = 0; k < 4; ++k) {
        const int ii = i + di[k], jj = j + dj[k];
        if (ii < 0 || jj < 0 || ii >= n || jj >= n) continue;
        const Cell& o = cells_[ii * n + jj];
        if (o.samples == 0) continue;
        const double d = b(i, j) - b(ii, jj);
        single += d * d / (1.0 + 1.0 / o.samples);
        ++pairs;
      }
      if (pairs > 0) sum += single / pairs;
    }
  const double strata = double(n) * n;
  return sum / (strata * strata);
}

// (a b^T + b a^T) / 2: the symmetric part of an outer product, which is all
// that survives in a Hessian (the antisymmetric parts cancel exactly).
Sym2 symOuter(const Vec2& a, const Vec2& b) {
  return {a.x() * b.x(), 0.5 * (a.x() * b.y() + a.y() * b.x()), a.y() * b.y()};
}

// Gradient (3D) and tangent-plane Hessian of Σ_triangles value × form
// factor, for the mesh of cell hit points (Radiance's construction), from
// the exact derivatives of the edge terms. Each edge is shared by two
// triangles, so it is evaluated once, weighted by the difference of the
// values on its two sides.
void meshDerivatives(const Hemisphere& h, const std::vector<double>& value, const Vec3& origin, Vec3& grad_out,
                     Sym2& hess_out) {
  const int n = h.n();
  const auto& cells = h.cells();
  auto idx = [n](int i, int j) { return i * n + j; };
  // Triangle value: its farthest vertex's (the one whose nearest sample is
  // farthest), as Radiance's back_ambval: a near occluder at one vertex
  // then does not pull the triangle's value, which keeps the Hessian from
  // shrinking radii for what is only a corner of the hemisphere.
  auto triangle = [&](int a, int b, int c) {
    const double da = cells[a].inv_distance, db = cells[b].inv_distance, dc = cells[c].inv_distance;
    if (da <= db) return da <= dc ? value[a] : value[c];
    return db <= dc ? value[b] : value[c];
  };
  Vec3 grad = Vec3::Zero();  // Σ weight × ∇(edge term)
  Sym2 hess;                 // Σ weight × H(edge term)
  double area = 0.0;         // Σ of the triangles' signed form factors × 2π, for the orientation
  auto add_edge = [&](int a, int b, double weight, double coverage) {
    if (weight == 0.0 && coverage == 0.0) return;
    const EdgeDerivatives ed =
        edgeTermDerivatives(cells[a].hit_world, cells[b].hit_world, origin, h.normal(), h.ux(), h.uy());
    area += coverage * ed.term;
    grad += weight * ed.grad;
    hess += weight * ed.hess;
  };
  // Triangles per grid square: T1 = (i,j)(i,j+1)(i+1,j), T2 = (i+1,j+1)(i+1,j)(i,j+1),
  // same orientation; 0 outside the mesh (its outline is fixed in space
  // like the rest, so the outline edges count too).
  auto inside = [n](int i, int j) { return i >= 0 && j >= 0 && i < n - 1 && j < n - 1; };
  auto t1 = [&](int i, int j) { return inside(i, j) ? triangle(idx(i, j), idx(i, j + 1), idx(i + 1, j)) : 0.0; };
  auto t2 = [&](int i, int j) {
    return inside(i, j) ? triangle(idx(i + 1, j + 1), idx(i + 1, j), idx(i, j + 1)) : 0.0;
  };
  auto in = [&](int i, int j) { return inside(i, j) ? 1.0 : 0.0; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // Horizontal edge (i,j)->(i,j+1): + in T1(i,j), - in T2(i-1,j).
      if (j < n - 1) add_edge(idx(i, j), idx(i, j + 1), t1(i, j) - t2(i - 1, j), in(i, j) - in(i - 1, j));
      // Vertical edge (i,j)->(i+1,j): - in T1(i,j), + in T2(i,j-1).
      if (i < n - 1) add_edge(idx(i, j), idx(i + 1, j), t2(i, j - 1) - t1(i, j), in(i, j - 1) - in(i, j));
      // Diagonal (i,j+1)->(i+1,j): + in T1(i,j), - in T2(i,j) (no coverage change).
      if (inside(i, j)) add_edge(idx(i, j + 1), idx(i + 1, j), t1(i, j) - t2(i, j), 0.0);
    }
  // Form factors are Σ edge terms / 2π, positive for the mesh's orientation.
  const double scale = (area < 0 ? -1.0 : 1.0) / (2.0 * kPi);
  grad_out = scale * grad;
  hess_out = scale * hess;
}

// Radiance 5's radii from the Hessian H of the relative irradiance: along
// each principal axis a quadratic error of 1 at radius r needs r⁴ = 4 / |λ|.
// Returns false when the surface is flat to within rounding (no curvature:
// the caller uses the largest radius). `axis` gets the unit direction, in
// the (ux, uy) frame, of the stronger curvature (the smaller radius).
bool hessianRadii(const Sym2& hs, double radius[2], Vec2& axis) {
  const double mean = 0.5 * (hs.xx + hs.yy), half_diff = 0.5 * (hs.xx - hs.yy);
  const double root = std::sqrt(half_diff * half_diff + hs.xy * hs.xy);
  double l0 = std::abs(mean + root), l1 = std::abs(mean - root);
  constexpr double kFlat = 1e-12;  // FTINY², as Radiance
  if (l0 <= kFlat || l1 <= kFlat) return false;
  // Eigenvector of the eigenvalue mean ± root: (xy, λ - xx), or the axes when diagonal.
  const double lambda_strong = l0 >= l1 ? mean + root : mean - root;
  if (l1 > l0) std::swap(l0, l1);
  radius[0] = std::sqrt(std::sqrt(4.0 / l0));
  radius[1] = std::sqrt(std::sqrt(4.0 / l1));
  if (std::abs(hs.xy) <= 1e-300) {
    // Diagonal: the stronger curvature lies along x or y.
    const bool x_strong = std::abs(hs.xx) >= std::abs(hs.yy);
    axis = x_strong ? Vec2(1, 0) : Vec2(0, 1);
    return true;
  }
  const double ax = hs.xy, ay = lambda_strong - hs.xx;
  const double len = std::hypot(ax, ay);
  axis = Vec2(ax / len, ay / len);
  return true;
}


// Radiance's leak guard (ambcomp.c's corral): the azimuths in which a sample
// on the hemisphere's rim hit something inside the record's reuse ellipse
// (radii r0, r1 scaled by -aa). A lookup from across such an occluder
// checks for a wall between itself and the record (AmbientCache). Nothing
// is flagged for coarse hemispheres, under a ceiling lower than the reach
// (every direction would be flagged) or when the hemisphere is nearly closed.
std::uint32_t corralFlags(const Hemisphere& h, const Vec3& origin, const Vec3& u, const Vec3& v, double r0,
                          double r1, double accuracy, double min_radius) {
  const int n = h.n();
  if (n < 8) return 0;
  const double max_inv_d = 1.0 / (min_radius * accuracy + 0.001);
  const double ang_res = 0.5 * kPi / n;
  const double ang_step = ang_res / (static_cast<int>(16.0 / kPi * ang_res) + 1.01);
  const auto& cells = h.cells();
  // Mean inverse distance straight overhead (the middle half of the grid,
  // normalised as Radiance does, by a quarter of all cells).
  double overhead = 0.0;
  for (int i = n / 4; i < n * 3 / 4; ++i)
    for (int j = n / 4; j < n * 3 / 4; ++j) overhead += cells[i * n + j].inv_distance;
  overhead *= 4.0 / (double(n) * n);
  if (overhead * r0 >= 1.0 || overhead >= max_inv_d) return 0;
  std::uint32_t flags = 0;
  for (int i = 0; i < n; ++i) {
    const int step = i == 0 || i == n - 1 ? 1 : n - 1;  // the rim: first and last rows whole, else both ends
    for (int j = 0; j < n; j += step) {
      const Cell& c = cells[i * n + j];
      if (c.inv_distance <= kTiny || c.inv_distance >= max_inv_d) continue;  // too far or too near
      const Vec3 d = c.hit_world - origin;
      const double du = d.dot(u), dv = d.dot(v);
      // Outside the reuse ellipse: (du/ρ0)² + (dv/ρ1)² >= distance², ρ = 1/r.
      if ((r0 * r0 * du * du + r1 * r1 * dv * dv) * c.inv_distance * c.inv_distance <= du * du + dv * dv) continue;
      const double angle = std::atan2(dv, du);
      for (double a = angle - ang_res; a <= angle + ang_res; a += ang_step)
        flags |= std::uint32_t{1} << static_cast<int>(16.0 / kPi * (a + (a < 0 ? 2.0 * kPi : 0.0)));
    }
  }
  return flags;
}

}  // namespace

EdgeDerivatives edgeTermDerivatives(const Vec3& a, const Vec3& b, const Vec3& x, const Vec3& nrm, const Vec3& u,
                                    const Vec3& v) {
  EdgeDerivatives out;
  const Vec3 ra = a - x, rb = b - x, e = b - a;
  const Vec3 c = ra.cross(rb);
  const double s = c.norm();
  if (s <= 0.0) return out;
  const double d = ra.dot(rb);
  const double q = ra.squaredNorm() * rb.squaredNorm();  // s² + d²
  const double theta = std::atan2(s, d);
  const double m = nrm.dot(c);
  const Vec3 gs = (c / s).cross(e);          // ∇s
  const Vec3 gd = -(ra + rb);                // ∇d (its Hessian is 2I)
  const Vec3 gtheta = (d * gs - s * gd) / q;  // ∇θ
  const Vec3 gm = nrm.cross(e);              // ∇m (m is linear in x)
  const double f = theta / s;
  const Vec3 gf = gtheta / s - (theta / (s * s)) * gs;
  out.term = f * m;
  out.grad = m * gf + f * gm;

  auto proj = [&](const Vec3& w) { return Vec2(w.dot(u), w.dot(v)); };
  const Vec2 gs2 = proj(gs), gtheta2 = proj(gtheta), gm2 = proj(gm), gf2 = proj(gf), e2 = proj(e);
  const Vec2 gq2 = proj(2.0 * s * gs + 2.0 * d * gd), g2 = proj(d * gs - s * gd);
  // s = |c| with c affine in x: H_s = (|e|² I - e e^T - ∇s ∇s^T) / s.
  const Sym2 hs = (1.0 / s) * (e.squaredNorm() * Sym2::identity() - symOuter(e2, e2) - symOuter(gs2, gs2));
  // θ: ∇θ = g / q with g = d ∇s - s ∇d.
  const Sym2 htheta = (1.0 / q) * (d * hs - (2.0 * s) * Sym2::identity()) - (1.0 / (q * q)) * symOuter(g2, gq2);
  // f = θ / s.
  const Sym2 hf = (1.0 / s) * htheta - (2.0 / (s * s)) * symOuter(gtheta2, gs2) - (theta / (s * s)) * hs +
                  (2.0 * theta / (s * s * s)) * symOuter(gs2, gs2);
  out.hess = m * hf + 2.0 * symOuter(gf2, gm2);
  return out;
}

void squareToDisk(double a, double b, double& x, double& y) {
  // Shirley & Chiu 1997: concentric squares to concentric circles, keeping
  // strata compact and the map area-preserving.
  const double sx = 2.0 * a - 1.0, sy = 2.0 * b - 1.0;
  if (sx == 0.0 && sy == 0.0) {
    x = y = 0.0;
    return;
  }
  double r, phi;
  if (std::abs(sx) > std::abs(sy)) {
    r = sx;
    phi = (kPi / 4) * (sy / sx);
  } else {
    r = sy;
    phi = kPi / 2 - (kPi / 4) * (sx / sy);
  }
  x = r * std::cos(phi);
  y = r * std::sin(phi);
}

HemisphereResult sampleHemisphere(const HemisphereSettings& s, const AmbientQuery& query, int side_sign,
                                  double weight, const rad::Color& significance, const rad::Color& ray_coefficient,
                                  bool want_record, bool want_rotation, Sampler& sampler, AmbientTraceFn trace) {
  HemisphereResult result;
  const double sig = maxChannel(significance);
  if (sig <= kTiny) return result;  // nothing worth computing
  double wt = std::abs(weight);
  const bool cached = s.accuracy > kTiny;
  // -aa 0: fewer divisions for light rays, so that each sample ray's weight
  // (ray weight × coefficient / n²) stays above -lw and is actually traced.
  if (!cached) {
    const double cap = sig * 0.8 * query.ray_weight / (s.divisions * s.min_weight + 1e-20);
    if (wt > cap) wt = cap;
  }
  int n = static_cast<int>(std::sqrt(s.divisions * wt) + 0.5);
  n = std::max(n, cached ? kMinCachedDivisions : 1);

  // -aa 0 hands the real coefficient / n² to each ray; cached values a fixed
  // average reflectance (they must not depend on the surface's colour).
  rad::Color coef = ray_coefficient;
  if (!cached) coef = ray_coefficient * static_cast<float>(1.0 / (double(n) * n));
  Hemisphere h(s, query, side_sign, n, coef, sampler, trace);
  int ok = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) ok += h.sample(i, j, 0);
  if (ok == 0) return result;
  const bool complete = ok == n * n;
  if (complete && ok > kMinCachedDivisions * kMinCachedDivisions) {
    const int extra = static_cast<int>(s.supersamples * wt + 0.5);
    if (extra >= 4 * n) h.superSample(extra);
  }
  // Refused samples count as black, as in Radiance (roulette keeps it unbiased).
  result.value = h.mean();
  result.variance = h.varianceOfMean();
  result.u_axis = h.ux();
  result.v_axis = h.uy();
  if ((!want_record && !want_rotation) || !complete || n < kMinCachedDivisions) {
    result.status = -1;
    return result;
  }
  result.status = 1;

  // Relative cell values (mean 0.99, plus 0.01 so that black areas still
  // shape the gradients), as Radiance normalises before its Hessian.
  const double mean_value = meanChannel(result.value);
  const bool gradients = mean_value > kTiny;
  std::vector<double> rel(n * n);
  {
    const double scale = gradients ? 0.99 / mean_value : 0.0, offset = gradients ? 0.01 : 1.0;
    for (int c = 0; c < n * n; ++c) rel[c] = meanChannel(h.cells()[c].radiance) * scale + offset;
  }
  const Vec3& origin = query.point_world;

  // The record's axes and radii from the Hessian (Radiance 5): u along the
  // stronger curvature; a flat neighbourhood gets the largest radius.
  Vec3 u = h.ux(), v = h.uy();
  double r0 = s.max_radius_world, r1 = s.max_radius_world;
  double pg[2] = {0.0, 0.0};
  if (want_record) {
    Vec3 grad;
    Sym2 hess;
    meshDerivatives(h, rel, origin, grad, hess);
    double radius[2];
    Vec2 axis;
    if (hessianRadii(hess, radius, axis)) {
      r0 = radius[0];
      r1 = radius[1];
      u = (axis.x() * h.ux() + axis.y() * h.uy()).normalized();
      v = h.normal().cross(u);
    }
    if (gradients) {
      pg[0] = grad.dot(u);
      pg[1] = grad.dot(v);
    }
  }
  result.u_axis = u;
  result.v_axis = v;

  if (want_rotation && gradients) {
    // Ward & Heckbert: d(value)/d(tilt) = Σ value × tan(θ) along the azimuth
    // 90° from the tilt axis, over cosine-weighted samples.
    double g0 = 0.0, g1 = 0.0;
    for (int c = 0; c < n * n; ++c) {
      const Vec3 d = h.cells()[c].hit_world - origin;
      const double f = rel[c] / h.normal().dot(d);
      g0 -= v.dot(d) * f;
      g1 += u.dot(d) * f;
    }
    result.direction_gradient[0] = g0 / (n * n);
    result.direction_gradient[1] = g1 / (n * n);
  }
  if (!want_record) return result;

  // Then Radiance's limits: no farther than the gradient predicts a change
  // of 100%, r0 <= r1, at least minarad, larger for less important values,
  // at most twice as long as wide, at most maxarad.
  if (r0 * std::abs(pg[0]) > 1.0) r0 = 1.0 / std::abs(pg[0]);
  if (r1 * std::abs(pg[1]) > 1.0) r1 = 1.0 / std::abs(pg[1]);
  r0 = std::min(r0, r1);
  if (r0 < s.min_radius_world) {
    r0 = s.min_radius_world;
    r1 = std::max(r1, s.min_radius_world);
  }
  const double inv_sqrt_w = 1.0 / std::sqrt(wt);
  r0 *= inv_sqrt_w;
  r1 = std::min(r1 * inv_sqrt_w, 2.0 * r0);
  if (r1 > s.max_radius_world) {
    r1 = s.max_radius_world;
    r0 = std::min(r0, s.max_radius_world);
  }
  // The gradient may not predict more than a 100% change across the record.
  const double change2 = pg[0] * pg[0] * r0 * r0 + pg[1] * pg[1] * r1 * r1;
  if (change2 > 1.0) {
    const double k = 1.0 / std::sqrt(change2);
    pg[0] *= k;
    pg[1] *= k;
  }
  if (gradients) result.corral = corralFlags(h, origin, u, v, r0 * s.accuracy, r1 * s.accuracy, s.accuracy, s.min_radius_world);
  result.radius_world[0] = r0;
  result.radius_world[1] = r1;
  result.position_gradient[0] = pg[0];
  result.position_gradient[1] = pg[1];
  return result;
}

}  // namespace engine
