#pragma once
// Radiance 6's hyperspectral pictures (FORMAT=Radiance_spectra), as rtrace
// -co -cs N, rcontrib, pvsum and genssky write them, and reading them.
//
// The header carries NCOMP= (the number of spectral samples per pixel) and
// WAVELENGTH_SPLITS= (four wavelengths in nm: the band's first end, the
// red/green and green/blue boundaries, its other end; usually
// "780 588 480 380"), then comes the usual resolution line. Each pixel is
// NCOMP one-byte mantissas, the first for the band nearest the first split
// (the longest wavelengths), and a common exponent (excess 128, as RGBE's):
// sample k is (m_k + 0.5) * 2^(e - 136), and 0 when e is 0. The pixels are
// stored flat, with no run-length encoding; with three components the
// scanlines are encoded as an RGBE picture's are (Radiance's freadscolrs()).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rad/byte_io.h"
#include "rad/header.h"
#include "rad/resolution.h"

namespace rad {

inline constexpr const char* kFormatSpectra = "Radiance_spectra";

// Components accepted: Radiance's range at its default build (3 to MAXCSAMP).
inline constexpr int kMinSpectralComponents = 3;
inline constexpr int kMaxSpectralComponents = 24;
// Largest pixel data accepted, in bytes, to bound memory before reading it.
inline constexpr std::int64_t kMaxSpectralPictureBytes = std::int64_t{1} << 30;

struct SpectralPicture {
  Header header;
  Resolution resolution;  // as in the file (orientation remembered)
  int components = 0;     // NCOMP
  // WAVELENGTH_SPLITS, when the header has it.
  std::optional<std::array<float, 4>> splits;
  // The pixels in file order (scanline after scanline), components + 1 bytes
  // each: the mantissas, then the exponent.
  std::vector<std::uint8_t> samples;

  std::size_t pixelCount() const { return static_cast<std::size_t>(resolution.xres) * resolution.yres; }
  // Sample `component` of the pixel at `pixel` in file order.
  float value(std::size_t pixel, int component) const;
};

// The header's NCOMP= (the last one; 3 without any, as Radiance assumes).
// FormatError "name:line: ..." when it is not a whole number from 3 to 24.
int spectralComponents(const Header& header, const std::string& name);
// The header's WAVELENGTH_SPLITS= (the last one), if any. FormatError
// "name:line: ..." when it does not hold four numbers.
std::optional<std::array<float, 4>> wavelengthSplits(const Header& header, const std::string& name);

// Reads a hyperspectral picture: FORMAT= absent or Radiance_spectra, a size
// within limits and no larger than the input holds (checked before the pixel
// data is allocated). Throws FormatError/IoError naming the input.
SpectralPicture readSpectralPicture(ByteInput& in);
SpectralPicture readSpectralPictureFile(const std::string& path);  // "-" is stdin

// The header (written as given, ending with the empty line), the resolution
// line and the samples: a file readSpectralPicture() reads back.
std::vector<std::uint8_t> encodeSpectralPicture(const SpectralPicture& pic);

// Radiance's scolor2scolr(): one pixel's samples (components of them) into
// mantissas and a common exponent (components + 1 bytes at `out`); negative
// samples become 0.
void encodeSpectralPixel(const float* samples, int components, std::uint8_t* out);

}  // namespace rad
