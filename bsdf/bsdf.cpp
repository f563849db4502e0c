#include "bsdf/bsdf.h"

#include <algorithm>

namespace bsdf {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

double Bsdf::evaluate(const Dir& in, const Dir& out) const {
  const bool in_front = in[2] > 0, out_front = out[2] > 0;
  double lamb = 0;
  const KlemsMatrix* m = nullptr;
  if (in_front && out_front) {
    lamb = lamb_rf, m = rf ? &*rf : nullptr;
  } else if (!in_front && !out_front) {
    lamb = lamb_rb, m = rb ? &*rb : nullptr;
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
  const KlemsMatrix* m = (v1[2] > 0) == (v2[2] > 0) ? reflectionOn(v1) : transmissionFrom(v1);
  if (!m) return kPi;
  double psa = 10.0, out_psa = 0, inc_psa = 0;
  m->patchSolidAngles(v1, v2, out_psa, inc_psa);
  if (inc_psa > 0 && inc_psa < psa) psa = inc_psa;
  if (out_psa > 0 && out_psa < psa) psa = out_psa;
  return psa;
}

void Bsdf::solidAngleRange(const Dir& v, double& min_psa, double& max_psa) const {
  min_psa = 10.0, max_psa = 0;
  bool any = false;
  for (const KlemsMatrix* m : {reflectionOn(v), transmissionFrom(v)}) {
    if (!m) continue;
    any = true;
    double out_psa = 0, inc_psa = 0;
    m->patchSolidAngles(v, v, out_psa, inc_psa);
    max_psa = std::max({max_psa, inc_psa, out_psa});
    if (inc_psa > 0 && inc_psa < min_psa) min_psa = inc_psa;
    if (out_psa > 0 && out_psa < min_psa) min_psa = out_psa;
  }
  if (!any) {
    min_psa = max_psa = kPi;
  } else if (min_psa > max_psa) {
    min_psa = max_psa;
  }
}

double Bsdf::specularHemispherical(const Dir& in, bool transmission) const {
  const KlemsMatrix* m = transmission ? transmissionFrom(in) : reflectionOn(in);
  return m ? m->cumulative(in).total : 0.0;
}

}  // namespace bsdf
