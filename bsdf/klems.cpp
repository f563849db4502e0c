#include "bsdf/klems.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace bsdf {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

AngleBasis makeBasis(const char* name, std::initializer_list<AngleBasis::Ring> rings) {
  AngleBasis b;
  b.name = name;
  b.rings = rings;
  for (const auto& r : b.rings) b.count += r.nphis;
  return b;
}

// Which hemisphere and azimuth mirroring a matrix's incident and outgoing
// directions have, relative to the basis's front hemisphere: the front
// incident side mirrors x and y, the back ones flip z (and the back
// incident side x and y too).
struct Mapping {
  bool flip_xy, flip_z;
};
constexpr Mapping kFrontIncident{true, false}, kBackIncident{true, true}, kFrontOutgoing{false, false},
    kBackOutgoing{false, true};

Mapping incidentMapping(Distribution d) {
  return d == Distribution::front_reflection || d == Distribution::front_transmission ? kFrontIncident
                                                                                         : kBackIncident;
}
Mapping outgoingMapping(Distribution d) {
  return d == Distribution::front_reflection || d == Distribution::back_transmission ? kFrontOutgoing
                                                                                       : kBackOutgoing;
}
Dir mapped(const Dir& v, Mapping m) {
  return {m.flip_xy ? -v[0] : v[0], m.flip_xy ? -v[1] : v[1], m.flip_z ? -v[2] : v[2]};
}

}  // namespace

const std::vector<AngleBasis>& standardBases() {
  static const std::vector<AngleBasis> bases{
      makeBasis("LBNL/Klems Full", {{0., 1}, {5., 8}, {15., 16}, {25., 20}, {35., 24}, {45., 24}, {55., 24},
                                    {65., 16}, {75., 12}, {90., 0}}),
      makeBasis("LBNL/Klems Half", {{0., 1}, {6.5, 8}, {19.5, 12}, {32.5, 16}, {45.5, 20}, {58.5, 12}, {71.5, 8},
                                    {90., 0}}),
      makeBasis("LBNL/Klems Quarter", {{0., 1}, {9., 8}, {27., 12}, {45., 12}, {63., 8}, {90., 0}}),
  };
  return bases;
}

int AngleBasis::index(const Dir& v) const {
  if (v[2] < 0 || v[2] > 1.00001 || rings.size() < 2) return -1;
  const double pol = std::acos(std::min(1.0, v[2])) / kDegree;
  double azi = std::atan2(v[1], v[0]) / kDegree;
  if (azi < 0) azi += 360.0;
  std::size_t li = 1;
  for (; li < rings.size() && rings[li].theta_min <= pol; ++li)
    if (rings[li].nphis == 0) return -1;
  if (li >= rings.size()) return -1;
  --li;
  int ndx = static_cast<int>(azi / 360.0 * rings[li].nphis + 0.5);
  if (ndx >= rings[li].nphis) ndx = 0;
  for (std::size_t k = 0; k < li; ++k) ndx += rings[k].nphis;
  return ndx;
}

int AngleBasis::ringOf(int patch) const {
  if (patch < 0 || patch >= count) return -1;
  std::size_t li = 0;
  while (patch >= rings[li].nphis) patch -= rings[li++].nphis;
  return static_cast<int>(li);
}

bool AngleBasis::direction(int patch, double u, double v, Dir& out) const {
  const int li = ringOf(patch);
  if (li < 0) return false;
  int within = patch;
  for (int k = 0; k < li; ++k) within -= rings[static_cast<std::size_t>(k)].nphis;
  const auto& lo = rings[static_cast<std::size_t>(li)];
  const auto& hi = rings[static_cast<std::size_t>(li) + 1];
  const double c0 = std::cos(kDegree * lo.theta_min), c1 = std::cos(kDegree * hi.theta_min);
  const double cos_pol = std::sqrt((1.0 - u) * c0 * c0 + u * c1 * c1);
  const double azi = 2.0 * kPi * (within + v - 0.5) / lo.nphis;
  const double sin_pol = std::sqrt(std::max(0.0, 1.0 - cos_pol * cos_pol));
  out = {std::cos(azi) * sin_pol, std::sin(azi) * sin_pol, cos_pol};
  return true;
}

double AngleBasis::projectedSolidAngle(int patch) const {
  const int li = ringOf(patch);
  if (li < 0) return -1.0;
  const auto& lo = rings[static_cast<std::size_t>(li)];
  const auto& hi = rings[static_cast<std::size_t>(li) + 1];
  const double c0 = std::cos(kDegree * lo.theta_min), c1 = std::cos(kDegree * hi.theta_min);
  return kPi * (c0 * c0 - c1 * c1) / lo.nphis;
}

KlemsMatrix::KlemsMatrix(Distribution d, AngleBasis incident, AngleBasis outgoing, std::vector<float> values)
    : distribution_(d), incident_(std::move(incident)), outgoing_(std::move(outgoing)), values_(std::move(values)) {
  values_.resize(static_cast<std::size_t>(incident_.count) * outgoing_.count, 0.f);
  computeExtrema();
  buildTables();
}

int KlemsMatrix::incidentIndex(const Dir& v) const { return incident_.index(mapped(v, incidentMapping(distribution_))); }
int KlemsMatrix::outgoingIndex(const Dir& v) const { return outgoing_.index(mapped(v, outgoingMapping(distribution_))); }

bool KlemsMatrix::incidentDirection(int patch, double u, double v, Dir& out) const {
  Dir d;
  if (!incident_.direction(patch, u, v, d)) return false;
  out = mapped(d, incidentMapping(distribution_));
  return true;
}
bool KlemsMatrix::outgoingDirection(int patch, double u, double v, Dir& out) const {
  Dir d;
  if (!outgoing_.direction(patch, u, v, d)) return false;
  out = mapped(d, outgoingMapping(distribution_));
  return true;
}

double KlemsMatrix::value(int i, int o) const {
  double d = 2.0 * incidentCount() / (i + .22545) + 4.0 * outgoingCount() / (o + .70281);
  d -= static_cast<int>(d);
  return static_cast<float>(raw(o, i) * (1. + 6e-4 * (d - .5)));
}

double KlemsMatrix::evaluate(const Dir& in, const Dir& out) const {
  int i = incidentIndex(in), o = outgoingIndex(out);
  if (i < 0 && o < 0) i = incidentIndex(out), o = outgoingIndex(in);
  if (i < 0 || o < 0) return 0;
  return value(i, o);
}

void KlemsMatrix::patchSolidAngles(const Dir& v1, const Dir& v2, double& out_psa, double& inc_psa) const {
  out_psa = outgoingSolidAngle(outgoingIndex(v1));
  inc_psa = incidentSolidAngle(incidentIndex(v2));
  if (&v1 != &v2 && out_psa <= 0 && inc_psa <= 0) {
    inc_psa = outgoingSolidAngle(outgoingIndex(v2));
    out_psa = incidentSolidAngle(incidentIndex(v1));
  }
}

void KlemsMatrix::minPairSolidAngle(const Dir& v1, const Dir& v2, double& psa) const {
  double out_psa = 0, inc_psa = 0;
  patchSolidAngles(v1, v2, out_psa, inc_psa);
  if (inc_psa > 0 && inc_psa < psa) psa = inc_psa;
  if (out_psa > 0 && out_psa < psa) psa = out_psa;
}

void KlemsMatrix::directionSolidAngles(const Dir& v, double& min_psa, double& max_psa) const {
  double out_psa = 0, inc_psa = 0;
  patchSolidAngles(v, v, out_psa, inc_psa);
  max_psa = std::max({max_psa, inc_psa, out_psa});
  if (inc_psa > 0 && inc_psa < min_psa) min_psa = inc_psa;
  if (out_psa > 0 && out_psa < min_psa) min_psa = out_psa;
}

bool KlemsMatrix::sample(const Dir& in, double x, double u, double v, Dir& out, double& total) const {
  const Cumulative c = cumulative(in);
  total = c.total;
  if (total <= 1e-6) return false;
  return sample(c, x, u, v, out);
}

void KlemsMatrix::computeExtrema() {
  min_psa_ = kPi;
  max_hemi_ = 0;
  for (int o = 0; o < outgoingCount(); ++o) min_psa_ = std::min(min_psa_, outgoingSolidAngle(o));
  for (int i = 0; i < incidentCount(); ++i) {
    double hemi = 0;
    for (int o = 0; o < outgoingCount(); ++o) hemi += outgoingSolidAngle(o) * raw(o, i);
    max_hemi_ = std::max(max_hemi_, hemi);
  }
  if (incident_.name != outgoing_.name)
    for (int i = 0; i < incidentCount(); ++i) min_psa_ = std::min(min_psa_, incidentSolidAngle(i));
}

void KlemsMatrix::buildTables() {
  forward_.assign(static_cast<std::size_t>(incidentCount()), {});
  for (int i = 0; i < incidentCount(); ++i) {
    auto& t = forward_[static_cast<std::size_t>(i)];
    t.assign(static_cast<std::size_t>(outgoingCount()) + 1, 0.0);
    for (int o = 0; o < outgoingCount(); ++o)
      t[static_cast<std::size_t>(o) + 1] = t[static_cast<std::size_t>(o)] + raw(o, i) * outgoingSolidAngle(o);
  }
  reverse_.assign(static_cast<std::size_t>(outgoingCount()), {});
  for (int o = 0; o < outgoingCount(); ++o) {
    auto& t = reverse_[static_cast<std::size_t>(o)];
    t.assign(static_cast<std::size_t>(incidentCount()) + 1, 0.0);
    for (int i = 0; i < incidentCount(); ++i)
      t[static_cast<std::size_t>(i) + 1] = t[static_cast<std::size_t>(i)] + raw(o, i) * incidentSolidAngle(i);
  }
}

KlemsMatrix::Cumulative KlemsMatrix::cumulative(const Dir& in) const {
  Cumulative c;
  if (const int i = incidentIndex(in); i >= 0) {
    c.table = &forward_[static_cast<std::size_t>(i)];
  } else if (const int o = outgoingIndex(in); o >= 0) {
    c.table = &reverse_[static_cast<std::size_t>(o)];
    c.reverse = true;
  } else {
    return c;
  }
  c.total = c.table->back();
  return c;
}

bool KlemsMatrix::sample(const Cumulative& c, double x, double u, double v, Dir& out) const {
  if (!c.table || c.total <= 0) return false;
  const auto& t = *c.table;
  const double target = x * c.total;
  // The last entry whose cumulative value is <= target, skipping empty patches.
  auto it = std::upper_bound(t.begin() + 1, t.end() - 1, target);
  auto patch = static_cast<int>(it - t.begin()) - 1;
  while (patch > 0 && t[static_cast<std::size_t>(patch) + 1] <= t[static_cast<std::size_t>(patch)]) --patch;
  return c.reverse ? incidentDirection(patch, u, v, out) : outgoingDirection(patch, u, v, out);
}

double KlemsMatrix::subtractMinimum() {
  double ymin = 1e30;
  for (int i = 0; i < incidentCount(); ++i)
    for (int o = 0; o < outgoingCount(); ++o) ymin = std::min(ymin, value(i, o));
  if (ymin <= .01 / kPi) return 0;
  for (float& f : values_) f = static_cast<float>(f - ymin);
  max_hemi_ -= kPi * ymin;
  buildTables();
  return kPi * ymin;
}

}  // namespace bsdf
