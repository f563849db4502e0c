#pragma once
// Absolute luminance of a Radiance picture, which is what both the numeric
// figures and the VDP compare.
#include "pcompare/plane.h"
#include "rad/picture.h"

namespace pcompare {

// Luminance in cd/m^2: 179 * (0.265 R + 0.670 G + 0.065 B) of the stored values
// divided by the header's EXPOSURE (so that pictures saved at different exposures
// compare in absolute units). The coefficients are those of hdrcmp.py, the
// project's measuring stick, so that the figures agree with it. XYZE pictures
// use their Y channel, which is luminance already.
// Double precision, because the numeric figures are meant to equal hdrcmp.py's
// (numpy float64) to the last printed digit.
Plane<double> luminanceCdM2(const rad::Picture& pic);

// The lumens-per-watt factor from Radiance units to cd/m^2.
constexpr double kEfficacyLmPerW = 179.0;

}  // namespace pcompare
