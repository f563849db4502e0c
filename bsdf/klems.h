#pragma once
// Klems angle bases and the BSDF matrices over them, as LBNL's WINDOW and
// genBSDF write them and Radiance's bsdf_m.c reads them.
//
// A basis divides the hemisphere into rings of polar angle, each cut into
// `nphis` equal azimuth patches centred on multiples of 360/nphis degrees
// (the first ring, around the normal, is one patch). Directions are in the
// BSDF's local frame: +z the surface's front normal, +y its up vector.
// A matrix's value for (outgoing patch o, incident patch i) is a BSDF in
// 1/sr. Which hemisphere a matrix's incident and outgoing directions lie in,
// and the mirroring of the incident azimuth, depend on which of the four
// distributions (front/back reflection and transmission) it is: Radiance's
// fi/bi/fo/bo index functions, reproduced here.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bsdf/component.h"

namespace bsdf {

struct AngleBasis {
  struct Ring {
    double theta_min = 0;  // degrees, lower polar bound of the ring
    int nphis = 0;         // patches in the ring; 0 closes the list (theta_min 90)
  };
  std::string name;
  std::vector<Ring> rings;  // the last is {90, 0}
  int count = 0;            // patches in all

  // The patch of a direction in the front hemisphere (z >= 0), -1 outside.
  int index(const Dir& v) const;
  // A direction in patch `patch` (front hemisphere), at (u, v) in [0, 1)^2
  // across it: uniform in projected solid angle. False for a bad patch.
  bool direction(int patch, double u, double v, Dir& out) const;
  // The patch's projected solid angle (sr), -1 for a bad patch.
  double projectedSolidAngle(int patch) const;
  int ringOf(int patch) const;
};

// The bases Radiance knows by name: "LBNL/Klems Full" (145 patches),
// "LBNL/Klems Half" (77) and "LBNL/Klems Quarter" (41).
const std::vector<AngleBasis>& standardBases();

// Which distribution a matrix is: front (the +z side) or back reflection,
// and transmission from the front or from the back.
enum class Distribution : std::uint8_t { front_reflection, back_reflection, front_transmission, back_transmission };

class KlemsMatrix final : public Component {
 public:
  KlemsMatrix() = default;
  // `values` in Radiance's order: value(o, i) at [o * ninc + i].
  KlemsMatrix(Distribution d, AngleBasis incident, AngleBasis outgoing, std::vector<float> values);

  Distribution distribution() const { return distribution_; }
  int incidentCount() const { return incident_.count; }
  int outgoingCount() const { return outgoing_.count; }
  // The patch of an incident / outgoing direction, -1 when on the wrong side.
  int incidentIndex(const Dir& v) const;
  int outgoingIndex(const Dir& v) const;
  bool incidentDirection(int patch, double u, double v, Dir& out) const;
  bool outgoingDirection(int patch, double u, double v, Dir& out) const;
  double incidentSolidAngle(int patch) const { return incident_.projectedSolidAngle(patch); }
  double outgoingSolidAngle(int patch) const { return outgoing_.projectedSolidAngle(patch); }

  float raw(int o, int i) const { return values_[static_cast<std::size_t>(o) * incidentCount() + i]; }
  // The value with Radiance's position-specific perturbation (a few parts in
  // 10^4, which breaks ties between equal patches), as evaluated.
  double value(int i, int o) const;
  // The BSDF for a pair of directions (by reciprocity when the pair is the
  // other way round), 0 when neither way fits.
  double evaluate(const Dir& in, const Dir& out) const override;
  // SDqueryMtxProjSA(): the projected solid angles of the patches of v1 (as
  // outgoing) and v2 (as incident), or the other way round.
  void patchSolidAngles(const Dir& v1, const Dir& v2, double& out_psa, double& inc_psa) const;

  // The cumulative distribution over the patches scattered to from the
  // direction `in` (by reciprocity when it is an outgoing direction):
  // its total (the directional-hemispherical value) and its table.
  struct Cumulative {
    const std::vector<double>* table = nullptr;  // size n + 1, table[0] = 0, table[n] = total
    double total = 0;
    bool reverse = false;  // the patches are incident ones
  };
  Cumulative cumulative(const Dir& in) const;
  // SDsampMtxCDist(): the patch where `x` (in [0, 1)) falls, and a
  // direction in it at (u, v).
  bool sample(const Cumulative& c, double x, double u, double v, Dir& out) const;

  // Component: the smallest positive of patchSolidAngles() for a pair, and
  // for one direction both ways; cumulative() and sample() together.
  void minPairSolidAngle(const Dir& v1, const Dir& v2, double& psa) const override;
  void directionSolidAngles(const Dir& v, double& min_psa, double& max_psa) const override;
  double hemispherical(const Dir& in) const override { return cumulative(in).total; }
  bool sample(const Dir& in, double x, double u, double v, Dir& out, double& total) const override;
  double minProjectedSolidAngle() const override { return min_psa_; }
  double maxHemispherical() const override { return max_hemi_; }
  // extract_diffuse(): removes the smallest value (when above .01/pi) from
  // every entry and returns the Lambertian part it was (pi times it).
  double subtractMinimum() override;

 private:
  void computeExtrema();
  void buildTables();
  Distribution distribution_ = Distribution::front_reflection;
  AngleBasis incident_, outgoing_;
  std::vector<float> values_;
  std::vector<std::vector<double>> forward_, reverse_;  // per incident / outgoing patch
  double min_psa_ = 0, max_hemi_ = 0;
};

}  // namespace bsdf
