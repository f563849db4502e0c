#pragma once
// One hemisphere of ambient samples (Radiance's samp_hemi/doambient): the
// stratified cosine-weighted estimate, its super-sampling, and what a cache
// record needs from it: radii, translational and rotational gradients.
//
// Radii: Ward's split-sphere rule (the harmonic mean of the sample
// distances) instead of Radiance 5's Hessian eigenvalues; the position
// gradient is the exact gradient of the form factors of the triangulated
// sample hit points (Radiance's mesh, with each triangle carrying the value
// of its farthest vertex), and the rotational gradient Ward & Heckbert's.
#include <cstdint>
#include <vector>

#include "engine/ambient.h"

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
  Vec3 u_axis = Vec3::Zero(), v_axis = Vec3::Zero();  // tangent axes of the radii
  double radius_world[2] = {0, 0};
  double position_gradient[2] = {0, 0};   // relative change per world unit along u, v
  double direction_gradient[2] = {0, 0};  // relative change per radian of normal tilt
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

// Shirley & Chiu's concentric map of [0,1)² onto the unit disk.
void squareToDisk(double a, double b, double& x, double& y);

}  // namespace engine
