#pragma once
// 8-bit sRGB PNG output of Radiance pictures, and the exposure that goes with it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rad/picture.h"

namespace rad {

// The sRGB transfer curve (IEC 61966-2-1) from linear [0,1] to encoded [0,1];
// values outside [0,1] are clamped first.
double srgbEncode(double linear);
// Linear [0,1] to an 8-bit code, rounding to nearest.
uint8_t srgbByte(double linear);

// Parses an exposure as Radiance's pfilt -e does: a value starting with '+' or
// '-' is in f-stops (multiplier 2^value), anything else is a multiplier, which
// must be positive. Throws FormatError mentioning `what` for bad text.
double parseExposure(const std::string& text, const std::string& what = "exposure");

// Automatic exposure, as a multiplier on the values stored in the picture: the
// log-average (geometric mean) brightness of the non-black pixels is mapped to
// 0.18, photographic middle grey (Reinhard et al.'s "key"). The log-average
// rather than the mean keeps a few very bright pixels (sky, light sources,
// windows in a room rendering) from darkening everything else; they clip
// instead. The header EXPOSURE does not matter: the result is relative to the
// stored values, so it is the same whatever exposure the picture was saved with.
// An all-black picture gets 1.
double autoExposure(const Picture& pic);

// Radiance RGB (XYZE pictures are converted with xyzToRgb first), times
// `multiplier`, as 8-bit sRGB rows: width*height*3 bytes, row 0 at the top.
// Radiance primaries are taken to be sRGB's (as Radiance's own ra_* tools do).
std::vector<uint8_t> toSrgb8(const Picture& pic, double multiplier);

// A PNG file (8-bit RGB, sRGB chunk) of `pic` times `multiplier`, in memory.
// Throws FormatError if libpng fails.
std::vector<uint8_t> encodePng(const Picture& pic, double multiplier);

// 8-bit sRGB pixels, as a PNG holds them.
struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width*height*3, row 0 at the top
};

// A PNG file (8-bit RGB, sRGB chunk) of already encoded pixels, in memory
// (what a picture made of several, such as capict_sheet's, is written with).
// Throws FormatError for an empty image, a wrong buffer size or if libpng fails.
std::vector<uint8_t> encodePng(const Rgb8Image& image);

// Decodes an 8-bit RGB PNG (any PNG libpng reads, converted to 8-bit RGB), for
// checking what was written. Throws FormatError naming `name`.
Rgb8Image decodePng(const std::vector<uint8_t>& bytes, const std::string& name);

}  // namespace rad
