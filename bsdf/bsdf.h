#pragma once
// A BSDF as Radiance's bsdf.c holds one (SDData): up to four non-diffuse
// distributions (front and back reflection, transmission from the front
// and from the back) and the Lambertian part of each, separated at load as
// Radiance separates it (the smallest matrix value). Only what Radiance's
// m_bsdf.c asks of it: evaluation for a pair of directions, the projected
// solid angle of the patches a direction falls in, the directional-
// hemispherical scattering, and sampling a distribution.
//
// Each distribution is a Klems matrix or a tensor tree (component.h).
// Directions are in the BSDF's frame (+z the front normal). Values are grey
// (CIE Y): colour data (CIE-X, CIE-Z, CIE-u, CIE-v) is not read.
#include <memory>
#include <string>

#include "bsdf/component.h"

namespace bsdf {

struct Bsdf {
  std::string name;  // the file's name without its folder's path and suffix (Radiance's SDclipName)
  std::unique_ptr<Component> rf, rb, tf, tb;
  // The Lambertian parts (hemispherical, 0..1) of front and back reflection
  // and of transmission from the front and from the back.
  double lamb_rf = 0, lamb_rb = 0, lamb_tf = 0, lamb_tb = 0;

  bool transmits() const { return tf || tb; }
  // The transmission distribution for light arriving on the side of `v`
  // (Radiance takes the other one when that side has none).
  const Component* transmissionFrom(const Dir& v) const {
    if (v[2] > 0) return tf ? tf.get() : tb.get();
    return tb ? tb.get() : tf.get();
  }
  const Component* reflectionOn(const Dir& v) const { return v[2] > 0 ? rf.get() : rb.get(); }

  // SDevalBSDF(): the BSDF (1/sr) for incident `in` and scattered `out`,
  // the Lambertian part included.
  double evaluate(const Dir& in, const Dir& out) const;
  // SDsizeBSDF() with SDqueryMin: the smallest projected solid angle of the
  // patches the pair falls in (pi when nothing is non-diffuse there).
  double minSolidAngle(const Dir& v1, const Dir& v2) const;
  // SDsizeBSDF() with SDqueryMin+SDqueryMax for one direction, both ways.
  void solidAngleRange(const Dir& v, double& min_psa, double& max_psa) const;
  // SDdirectHemi() for the non-diffuse reflection or transmission only.
  double specularHemispherical(const Dir& in, bool transmission) const;
};

}  // namespace bsdf
