#pragma once
// Spectra to RGB as Radiance 6 converts them when it renders with three
// components (rpict and rtrace without -cs): the spectral primitives
// spectrum, specfile and specdata give RGB factors computed here.
//
// A spectrum is a list of samples, each the mean over an equal band, between
// two outer band edges (in nm, either way round). Radiance integrates it
// against the CIE 1931 observer (tabulated cumulatively at 1 nm, with the
// exact quantisation Radiance uses) and converts XYZ to its standard RGB
// primaries (equal-energy white), clipping negative components towards grey.
// Two shortcuts of Radiance's are kept: a three-sample spectrum whose first
// edge is the longer wavelength is taken as RGB directly, and one given from
// short to long wavelengths is first resampled into bands over 380..780 nm
// (three such bands, again, are taken as RGB).
#include <span>
#include <vector>

#include "rad/color.h"
#include "rad/data_file.h"

namespace rad {

// Radiance's largest number of spectral samples (MAXCSAMP).
inline constexpr int kMaxSpectralSamples = 24;

// convertscolorcol(): `samples` from `first_edge_nm` to `last_edge_nm`.
Color spectrumToRgb(std::span<const float> samples, double first_edge_nm, double last_edge_nm);

// The spectrum primitive: real arguments "nmA nmB s1 s2 s3 ...", sample
// centres evenly from nmA to nmB. FormatError ("bad # arguments") for fewer
// than five.
Color spectrumPrimitiveRgb(std::span<const double> real_args);

// specfile: a one-dimensional data file of values over wavelength
// (FormatError "data file must be 1-dimensional" otherwise). Kept from
// Radiance: for a file with explicit wavelengths it samples the range at
// twice as many points but converts only the first half of them, spread over
// the whole range.
Color specfileRgb(const DataSet& spectrum);

// What specdata and specpict evaluate their function at: the wavelengths
// evenly over the last axis of a one-dimensional data set (dataVector()'s
// result), the value at each, and the outer band edges to give
// spectrumToRgb() with the function's results. specdata interpolates the
// value at each wavelength (datavalue()); specpict takes the points' own.
struct SpectrumSamples {
  std::vector<double> wavelengths;
  std::vector<double> values;
  double first_edge_nm = 0, last_edge_nm = 0;
};
enum class SpectrumValues { interpolated, points };
SpectrumSamples sampleSpectrum(const DataSet& spectrum, SpectrumValues values = SpectrumValues::interpolated);

// Building blocks, exposed for tests.
// spec_cie-style cumulative observer: 65535 times the integral of x-bar
// (component 0), y-bar (1) or z-bar (2) up to `nm`, rounded, as Radiance
// tabulates it (0 below its first entry, 65535 from its last).
int cieCumulative(int component, int nm);
// XYZ (each observer integrating to 1 over the visible range) to Radiance's
// standard RGB, with its gamut clipping; float arithmetic as Radiance's.
Color cieToRgb(const Color& xyz);

}  // namespace rad
