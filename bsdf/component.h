#pragma once
// One non-diffuse distribution of a BSDF (front or back reflection,
// transmission from the front or the back), as Radiance's SDFunc methods
// see one: a Klems matrix (klems.h) or a tensor tree (tensor_tree.h). Only
// what bsdf.h and the BSDF material ask of it.
//
// Directions are unit vectors in the BSDF's frame (+z the front normal),
// both pointing away from the surface.
#include <array>

namespace bsdf {

using Dir = std::array<double, 3>;

class Component {
 public:
  Component() = default;
  Component(const Component&) = default;
  Component& operator=(const Component&) = default;
  Component(Component&&) = default;
  Component& operator=(Component&&) = default;
  virtual ~Component() = default;

  // getBSDFs(): the BSDF (1/sr) for the pair, 0 when it does not fit.
  virtual double evaluate(const Dir& in, const Dir& out) const = 0;
  // queryProjSA() for a pair, folded into `psa` with SDqueryMin (kept when
  // nothing smaller and positive is found).
  virtual void minPairSolidAngle(const Dir& v1, const Dir& v2, double& psa) const = 0;
  // queryProjSA() for one direction with SDqueryMin+SDqueryMax.
  virtual void directionSolidAngles(const Dir& v, double& min_psa, double& max_psa) const = 0;
  // The cumulative distribution's total for `in` (getCDist()->cTotal): the
  // directional-hemispherical value.
  virtual double hemispherical(const Dir& in) const = 0;
  // SDsampComponent(): the total for `in` and, when it is above 1e-6, an
  // outgoing direction chosen by `x` (the cumulative distribution) and
  // placed by `u`, `v` (all in [0, 1)) within its cell. False when nothing
  // was sampled.
  virtual bool sample(const Dir& in, double x, double u, double v, Dir& out, double& total) const = 0;
  virtual double minProjectedSolidAngle() const = 0;
  virtual double maxHemispherical() const = 0;
  // extract_diffuse(): removes the Lambertian part and returns it
  // (hemispherical, pi times the BSDF value taken away).
  virtual double subtractMinimum() = 0;
};

}  // namespace bsdf
