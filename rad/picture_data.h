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

namespace rad {

// `name` names the picture in errors (FormatError): a pixel aspect ratio
// that is not positive, or fewer than two pixels either way (which Radiance
// would read outside its array). An XYZE picture is converted to RGB with the
// standard primaries (Radiance refuses it).
DataSet pictureData(const Picture& pic, const std::string& name);

}  // namespace rad
