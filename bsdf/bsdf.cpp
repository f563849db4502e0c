#include "bsdf/bsdf.h"

#include <algorithm>

namespace bsdf {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

double Bsdf::evaluate(const Dir& in, const Dir& out) const {
  const bool in_front = in[2] > 0, out_front = out[2] > 0;
  double lamb = 0;
  const Component* m = nullptr;
  if (in_front && out_front) {
    lamb = lamb_rf, m = rf.get();
  } else if (!in_front && !out_front) {
    lamb = lamb_rb, m = rb.get();
  } else if (in_front) {
    lamb = lamb_tf, m = transmissionFrom(in);
  } else {
    lamb = lamb_tb, m = transmissionFrom(in);
  }
  double v = lamb / kPi;
  if (m) v += m->evaluate(in, out);
  return v;
}

double Bsdf::minSolidAngle(const Dir& v1, const Dir& v2) const {
  // Reflection when both are on one side, else transmission.
  const Component* m = (v1[2] > 0) == (v2[2] > 0) ? reflectionOn(v1) : transmissionFrom(v1);
  if (!m) return kPi;
  double psa = 10.0;
  m->minPairSolidAngle(v1, v2, psa);
  return psa;
}

void Bsdf::solidAngleRange(const Dir& v, double& min_psa, double& max_psa) const {
  min_psa = 10.0, max_psa = 0;
  bool any = false;
  for (const Component* m : {reflectionOn(v), transmissionFrom(v)}) {
    if (!m) continue;
    any = true;
    m->directionSolidAngles(v, min_psa, max_psa);
  }
  if (!any) {
    min_psa = max_psa = kPi;
  } else if (min_psa > max_psa) {
    min_psa = max_psa;
  }
}

double Bsdf::specularHemispherical(const Dir& in, bool transmission) const {
  const Component* m = transmission ? transmissionFrom(in) : reflectionOn(in);
  return m ? m->hemispherical(in) : 0.0;
}

}  // namespace bsdf
