#pragma once
// A picture read as a two-dimensional data set, as colorpict, mixpict and
// the other picture primitives see it (Radiance's getpict()).
//
// Axis 0 is the picture's vertical (its first point the bottom row), axis 1
// its horizontal (the left column); the three channels are the pixel's RGB as
// stored (EXPOSURE is not undone). Each axis puts its first and last pixel
// centres at its ends, and the coordinates follow picture.cal's convention:
// the shorter dimension runs from 0 to 1, the longer from 0 to its length in
// units of the shorter one, counting the pixel aspect ratio (PIXASPECT).
// Query with dataValue(data, {v, u}, channel): vertical first.
#include <string>

#include "rad/data_file.h"
#include "rad/picture.h"
#include "rad/spectral_picture.h"

namespace rad {

// `name` names the picture in errors (FormatError): a pixel aspect ratio
// that is not positive, or fewer than two pixels either way (which Radiance
// would read outside its array). An XYZE picture is converted to RGB with the
// standard primaries (Radiance refuses it).
DataSet pictureData(const Picture& pic, const std::string& name);

// A hyperspectral picture read as a three-dimensional data set, as specpict
// sees it (Radiance's getspec()): axes 0 and 1 as pictureData()'s (vertical
// from the bottom row, horizontal from the left column, picture.cal's
// coordinates with PIXASPECT), axis 2 the wavelength, one point per sample at
// the centre of its band, the NCOMP bands dividing WAVELENGTH_SPLITS' first
// to last wavelength equally (so with the usual splits the axis runs from
// 780 - 200/NCOMP down to 380 + 200/NCOMP nm). One channel; dataVector() at
// {v, u} gives a pixel's interpolated spectrum, with Radiance's arithmetic
// (DataSet::common_exponent).
//
// FormatError naming `name`, where Radiance refuses the picture too: three
// components or fewer, no WAVELENGTH_SPLITS= (or its last value below 1 nm),
// an orientation other than the standard one (Radiance reads the scanlines
// as rows from the top, without looking at the resolution line's signs);
// and, as pictureData(), a pixel aspect ratio that is not positive or fewer
// than two pixels either way.
DataSet spectralPictureData(const SpectralPicture& pic, const std::string& name);

}  // namespace rad
