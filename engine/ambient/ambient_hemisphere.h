#pragma once
// One hemisphere of ambient samples (Radiance's samp_hemi/doambient): the
// stratified cosine-weighted estimate, its super-sampling, and what a cache
// record needs from it: radii, translational and rotational gradients.
//
// Radii and axes come from the eigenvalues of the Hessian of the relative
// irradiance, as Radiance 5 does; the Hessian and the position gradient are
// exact derivatives of the form factors of the triangulated sample hit
// points (Radiance's mesh, each triangle carrying its farthest vertex's
// value), and the rotational gradient is Ward & Heckbert's. The record's
// corral flags the directions of occluders inside its reach (the leak
// guard, ambientLeaks() in ambient_cache.h).
#include <cstdint>
#include <vector>

#include "engine/ambient/ambient.h"

namespace engine {

struct HemisphereSettings {
  int divisions;             // -ad
  int supersamples;          // -as
  double accuracy;           // -aa (0: pure Monte Carlo rules)
  double min_weight;         // -lw
  double min_radius_world;   // minarad
  double max_radius_world;   // maxarad
  double clip_distance_world;  // far hits are placed this far away (10·size + 1000)
};

// What doambient() gives back besides the value.
struct HemisphereResult {
  // 0: no sample could be traced (use the -av fallback); -1: the value only
  // (some samples refused, or too few divisions for gradients); 1: all.
  int status = 0;
  rad::Color value;                 // mean sample radiance: irradiance / π
  // The estimated variance of value's brightness (rad::brightness) as a
  // Monte Carlo estimate: what -aa 0 renders show as noise.
  double variance = 0.0;
  Vec3 u_axis = Vec3::Zero(), v_axis = Vec3::Zero();  // tangent axes of the radii
  double radius_world[2] = {0, 0};
  double position_gradient[2] = {0, 0};   // relative change per world unit along u, v
  double direction_gradient[2] = {0, 0};  // relative change per radian of normal tilt
  // Radiance's corral: bit k set when an occluder closer than the record's
  // reach was seen at azimuth [k, k+1) × π/16 from u_axis towards v_axis
  // (a wall the record might leak light through). 0 when not judged.
  std::uint32_t corral = 0;
};

// Samples the hemisphere around `side_sign` × query.surface_normal_world.
// `weight` is W for cached values (their divisions follow W) or the ray
// weight for -aa 0; `significance` is the coefficient whose largest channel
// decides whether anything is worth computing (and the -aa 0 -lw cap);
// `ray_coefficient` is handed to the tracer with each sample ray.
// `want_record` asks for radii and the position gradient, `want_rotation`
// for the direction gradient.
HemisphereResult sampleHemisphere(const HemisphereSettings& settings, const AmbientQuery& query, int side_sign,
                                  double weight, const rad::Color& significance, const rad::Color& ray_coefficient,
                                  bool want_record, bool want_rotation, Sampler& sampler, AmbientTraceFn trace);

// Building blocks of the record's radii and gradients, exposed for tests.
// A symmetric 2x2 matrix in a tangent frame (u, v), and a vector there.
struct Sym2 {
  double xx = 0, xy = 0, yy = 0;
  Sym2& operator+=(const Sym2& o) { return xx += o.xx, xy += o.xy, yy += o.yy, *this; }
  friend Sym2 operator*(double k, const Sym2& a) { return {k * a.xx, k * a.xy, k * a.yy}; }
  friend Sym2 operator+(const Sym2& a, const Sym2& b) { return {a.xx + b.xx, a.xy + b.xy, a.yy + b.yy}; }
  friend Sym2 operator-(const Sym2& a, const Sym2& b) { return {a.xx - b.xx, a.xy - b.xy, a.yy - b.yy}; }
  static Sym2 identity() { return {1, 0, 1}; }
};

// Lambert's polygon form factor seen from x with normal n is Σ over edges
// of the angle the edge subtends times the cosine of its plane, over 2π.
// The edge term T = θ m / s, with c = ra × rb, s = |c|, d = ra·rb,
// θ = atan2(s, d), m = n·c, and its derivatives with respect to the
// viewpoint x. With e = b - a, moving x by δ changes c by exactly e × δ and
// ra·rb by -δ·(ra + rb) + |δ|²; the rest is the chain rule. The gradient is
// returned in 3D, the Hessian projected onto the tangent frame (u, v).
struct EdgeDerivatives {
  double term = 0.0;
  Vec3 grad = Vec3::Zero();
  Sym2 hess;
};
EdgeDerivatives edgeTermDerivatives(const Vec3& a, const Vec3& b, const Vec3& x, const Vec3& nrm, const Vec3& u,
                                    const Vec3& v);

// Shirley & Chiu's concentric map of [0,1)² onto the unit disk.
void squareToDisk(double a, double b, double& x, double& y);

}  // namespace engine
