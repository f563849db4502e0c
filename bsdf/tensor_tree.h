#pragma once
// Tensor-tree BSDFs ("TensorTree3", "TensorTree4" over "LBNL/Shirley-Chiu"),
// as genBSDF and rttree_reduce write them and Radiance's bsdf_t.c reads
// and uses them.
//
// A tree divides the unit hypercube of grid coordinates: each branch into
// 2^ndim equal children (child bit i: the upper half of dimension i), each
// leaf into a grid of 2^(ndim * k) values (dimension 0 the slowest). A
// 4-D tree's coordinates are the incident direction's (negated) and the
// outgoing direction's Shirley-Chiu squares; a 3-D (isotropic) tree's are
// .5 - .5 sin(incident polar angle) (the upper half of dimension 0 unused)
// and the outgoing direction's square after turning the incident azimuth
// to -x. A value is the BSDF in 1/sr at the cell a pair falls in (no
// interpolation, as Radiance), with Radiance's position-specific
// perturbation of a part in 10^4.
//
// Sampling goes over the cells of the tree's slice at the incident
// direction, each weighted by its value times its projected solid angle
// (pi times its area in the square: the map preserves area). Radiance
// orders those cells along a Hilbert curve and splits a random number
// between the cell and the position within it; here the cell comes from
// `x` and the position from `u`, `v`: the same distribution.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bsdf/component.h"
#include "bsdf/klems.h"

namespace bsdf {

// A malformed tree (the message says what; the caller adds the file).
class TreeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TensorTree final : public Component {
 public:
  // Cells may be no finer than 2^-16 of the square (Radiance's Hilbert
  // index resolution): deeper nesting is refused.
  static constexpr int kMaxDepth = 16;

  // Reads ScatteringData's text: `{` a branch of 2^ndim subtrees `}` or
  // `{` 2^(ndim k) values `}`, values and subtrees separated by white space
  // or commas; negative values read as 0. Throws TreeError.
  static TensorTree parse(std::string_view text, int ndim, Distribution d);

  int dimensions() const { return ndim_; }
  Distribution distribution() const { return distribution_; }
  // The stored value at grid coordinates `pos` (ndim of them, in [0, 1)),
  // and its cell's lower corner and width.
  float lookup(const double* pos, double* cell_min, double& cell_size) const;
  // The grid coordinates of a pair, false when it is not on this
  // distribution's sides (either way round for transmission).
  bool gridPosition(const Dir& in, const Dir& out, double* pos) const;
  // The average of the values over a box of grid coordinates.
  double average(const double* bmin, const double* bmax) const;

  double evaluate(const Dir& in, const Dir& out) const override;
  void minPairSolidAngle(const Dir& v1, const Dir& v2, double& psa) const override;
  void directionSolidAngles(const Dir& v, double& min_psa, double& max_psa) const override;
  double hemispherical(const Dir& in) const override;
  bool sample(const Dir& in, double x, double u, double v, Dir& out, double& total) const override;
  double minProjectedSolidAngle() const override { return min_psa_; }
  double maxHemispherical() const override { return max_hemi_; }
  double subtractMinimum() override;

 private:
  struct Node {
    int log2_grid = 0;        // < 0: a branch
    std::uint32_t first = 0;  // its first child in nodes_, or first value in values_
  };
  // The output cells of the slice at an incident direction (getCDist()).
  struct Cell {
    double min[2];
    double size;
    float value;
  };
  struct Slice {
    std::vector<Cell> cells;
    std::vector<double> cumulative;  // value times area, summed up to each cell
    double total = 0;                // cTotal
    double min_psa = 0, max_psa = 0;
    bool isotropic = false;
    bool emit_back = false;  // outgoing directions have z < 0
  };
  // The slice for `in`: a kept one, or built in `scratch`; null when `in`
  // is on a side this distribution does not take light from.
  const Slice* slice(const Dir& in, Slice& scratch) const;
  // Where a direction's slice is taken: the fixed coordinates and whether
  // they are the outgoing ones (reciprocity). False for the wrong side.
  bool sliceAt(const Dir& in, double* pos, bool& rev) const;
  void buildSlice(const double* pos, bool rev, Slice& s) const;
  // Slices are kept for every incident cell at the finest leaf size
  // (Radiance keeps a cache of them) unless there would be too many.
  void keepSlices();
  int sliceIndex(const double* pos, bool rev) const;
  void computeExtrema();

  int ndim_ = 4;
  Distribution distribution_ = Distribution::front_reflection;
  std::vector<Node> nodes_;  // nodes_[0] the root
  std::vector<float> values_;
  double min_psa_ = 0, max_hemi_ = 0;
  double quantum_ = 1. / 256.;  // incident coordinates are taken at the centre of their quantum
  double finest_ = 1;           // the smallest leaf cell's width
  int kept_resolution_ = 0;     // incident cells per dimension of the kept slices, 0: none kept
  std::vector<Slice> forward_, reverse_;

  friend class TreeParser;
  friend class TreeWalker;
};

}  // namespace bsdf
