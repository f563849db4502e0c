#pragma once
// Radiance's data files (.dat), read by brightdata, colordata, texdata,
// mixdata, plasdata, metdata, transdata, specfile and specdata, and the value
// Radiance interpolates from them (datavalue() and datavector() in its
// data.c).
//
// The file: the number of dimensions N (1 to 6), then for each dimension
// either "begin end m" (m >= 2 evenly spaced points from begin to end; begin
// greater than end is a decreasing axis) or, when begin equals end (usually
// "0 0 m"), m explicit coordinates, increasing or decreasing; then the
// values, the last dimension varying fastest. '#' starts a comment to the end
// of a line; anything after the last value is ignored, as Radiance ignores it.
// Coordinates and values are kept in single precision, as Radiance keeps them.
//
// Interpolation is multilinear. Outside the grid an axis extrapolates
// linearly for up to one division beyond its end points, and beyond that the
// weights taper off harmonically towards zero (not a clamp): a coordinate far
// outside gives a value near zero.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rad {

inline constexpr int kMaxDataDimensions = 6;
// Largest number of values accepted (points times channels), to bound memory
// before anything is allocated.
inline constexpr long kMaxDataValues = 1L << 28;

struct DataAxis {
  float origin = 0.f;  // first coordinate
  float extent = 0.f;  // last coordinate minus the first (negative: decreasing)
  int count = 0;       // number of points, at least 2
  // The explicit coordinates (count of them), or empty when evenly spaced.
  std::vector<float> points;
};

// An N-dimensional grid of values. A data file has one channel; a picture
// read as data (picture_data.h) has three, interleaved per point.
struct DataSet {
  std::vector<DataAxis> axes;  // the first varies slowest
  int channels = 1;
  std::vector<float> values;  // points in row-major order, channels innermost
  // Set for a hyperspectral picture (picture_data.h), whose points share an
  // exponent: there Radiance's datavector() adds each grid point's vector to
  // the single-precision result on its own (one fused multiply-add and a
  // rounding per point, as its -mfma build does) and leaves out a point of
  // negligible weight; ours does the same, to the last bit.
  bool common_exponent = false;

  int dimensions() const { return static_cast<int>(axes.size()); }
};

// Parses a data file's text. `file_name` names it in errors, which are
// FormatError "file:line: what is wrong".
DataSet readDataFile(std::string_view text, const std::string& file_name);

// Reads and parses a file; IoError when it cannot be read.
DataSet readDataFilePath(const std::string& path);

// Radiance's datavalue(): the interpolated value of `channel` at `coords`,
// one coordinate per axis (more are ignored; fewer is a logic error, thrown
// as std::invalid_argument). Computed with Radiance's arithmetic, so the
// result equals rtrace's to the last bit of a float.
double dataValue(const DataSet& data, std::span<const double> coords, int channel = 0);

// Radiance's datavector(): interpolates over every axis but the last, at
// coords (dimensions() - 1 of them), and gives a one-dimensional data set on
// the last axis (as specdata uses it: a spectrum per point). Requires at least
// two dimensions (std::invalid_argument otherwise).
DataSet dataVector(const DataSet& data, std::span<const double> coords, int channel = 0);

}  // namespace rad
