#include "rad/spectral_picture.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "rad/color.h"
#include "rad/error.h"
#include "rad/picture.h"
#include "rad/scanline.h"

namespace rad {

namespace {

bool startsWith(const std::string& s, const char* prefix) {
  return s.compare(0, std::strlen(prefix), prefix) == 0;
}

bool onlySpaceFrom(const char* p) {
  while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') ++p;
  return *p == '\0';
}

// The place of header line `index` (the "#?RADIANCE" line is line 1).
FileLoc headerLine(const std::string& name, std::size_t index) {
  return FileLoc{name, static_cast<int>(index) + 1};
}

void checkFormat(const Header& header, const std::string& name) {
  // Every FORMAT= line must name spectra (Radiance's getspec() refuses the
  // picture at the first that does not); none at all is accepted.
  for (std::size_t i = 0; i < header.lines.size(); ++i) {
    const std::string& l = header.lines[i];
    if (!startsWith(l, "FORMAT=")) continue;
    std::size_t b = 7, e = l.size();
    while (b < e && (l[b] == ' ' || l[b] == '\t')) ++b;
    while (e > b && (l[e - 1] == ' ' || l[e - 1] == '\t' || l[e - 1] == '\r')) --e;
    const std::string value = l.substr(b, e - b);
    if (value != kFormatSpectra)
      throw FormatError(headerLine(name, i), "not a hyperspectral picture (FORMAT=" + value + ", expected " +
                                                 kFormatSpectra + ")");
  }
}

// The data of a spectral picture with more than three components: flat bytes.
void readFlat(ByteInput& in, SpectralPicture& pic, std::size_t bytes) {
  // The size has been checked against the input when it is known; a stream of
  // unknown length grows the buffer with what arrives.
  const std::int64_t remaining = in.remainingHint();
  pic.samples.reserve(remaining >= 0 ? bytes : std::min<std::size_t>(bytes, std::size_t{1} << 20));
  std::vector<std::uint8_t> chunk(std::size_t{1} << 16);
  while (pic.samples.size() < bytes) {
    const std::size_t want = std::min(chunk.size(), bytes - pic.samples.size());
    const std::size_t got = in.read(chunk.data(), want);
    pic.samples.insert(pic.samples.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(got));
    if (got < want) {
      const std::size_t per_pixel = static_cast<std::size_t>(pic.components) + 1;
      const std::size_t per_scan = per_pixel * static_cast<std::size_t>(pic.resolution.scanLength());
      throw FormatError(FileLoc{in.name()}, "unexpected end of file in scanline " +
                                                std::to_string(pic.samples.size() / per_scan) + " (" +
                                                std::to_string(pic.samples.size()) + " of " +
                                                std::to_string(bytes) + " bytes of pixel data)");
    }
  }
}

}  // namespace

float SpectralPicture::value(std::size_t pixel, int component) const {
  const std::uint8_t* p = &samples[pixel * (static_cast<std::size_t>(components) + 1)];
  const int e = p[components];
  if (e == 0) return 0.f;
  return (static_cast<float>(p[component]) + 0.5f) * std::ldexp(1.f, e - 136);
}

int spectralComponents(const Header& header, const std::string& name) {
  int n = kMinSpectralComponents;
  for (std::size_t i = 0; i < header.lines.size(); ++i) {
    const std::string& l = header.lines[i];
    if (!startsWith(l, "NCOMP=")) continue;
    const char* start = l.c_str() + 6;
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(start, &end, 10);
    if (end == start || errno != 0 || !onlySpaceFrom(end))
      throw FormatError(headerLine(name, i), "bad NCOMP= line \"" + l + "\"");
    if (v < kMinSpectralComponents || v > kMaxSpectralComponents)
      throw FormatError(headerLine(name, i), "NCOMP=" + std::to_string(v) + ": a spectral picture has " +
                                                 std::to_string(kMinSpectralComponents) + " to " +
                                                 std::to_string(kMaxSpectralComponents) + " components");
    n = static_cast<int>(v);
  }
  return n;
}

std::optional<std::array<float, 4>> wavelengthSplits(const Header& header, const std::string& name) {
  std::optional<std::array<float, 4>> splits;
  for (std::size_t i = 0; i < header.lines.size(); ++i) {
    const std::string& l = header.lines[i];
    if (!startsWith(l, "WAVELENGTH_SPLITS=")) continue;
    std::array<float, 4> w{};
    const char* p = l.c_str() + 18;
    for (float& v : w) {
      char* end = nullptr;
      v = std::strtof(p, &end);
      if (end == p || !std::isfinite(v)) throw FormatError(headerLine(name, i), "bad WAVELENGTH_SPLITS= line \"" + l + "\"");
      p = end;
    }
    if (!onlySpaceFrom(p)) throw FormatError(headerLine(name, i), "bad WAVELENGTH_SPLITS= line \"" + l + "\"");
    splits = w;
  }
  return splits;
}

SpectralPicture readSpectralPicture(ByteInput& in) {
  SpectralPicture pic;
  pic.header = readHeader(in);
  checkFormat(pic.header, in.name());
  pic.components = spectralComponents(pic.header, in.name());
  pic.splits = wavelengthSplits(pic.header, in.name());
  std::string line;
  if (!in.readLine(line, 256)) throw FormatError(FileLoc{in.name()}, "missing resolution line");
  pic.resolution = parseResolution(line, in.name());
  const Resolution& r = pic.resolution;
  const std::int64_t pixels = static_cast<std::int64_t>(r.xres) * r.yres;
  const std::int64_t per_pixel = pic.components + 1;
  if (pixels > kMaxPicturePixels || pixels * per_pixel > kMaxSpectralPictureBytes)
    throw FormatError(FileLoc{in.name()}, "picture of " + std::to_string(r.xres) + "x" + std::to_string(r.yres) +
                                              " pixels of " + std::to_string(pic.components) +
                                              " components is larger than the limit of " +
                                              std::to_string(kMaxSpectralPictureBytes) + " bytes");
  if (pic.components == 3) {
    // Encoded as RGBE scanlines; readScanlines() bounds its own allocation.
    const LargeBuffer<Rgbe> scans = readScanlines(in, r);
    pic.samples.resize(scans.size() * 4);
    for (std::size_t k = 0; k < scans.size(); ++k) std::memcpy(&pic.samples[k * 4], scans[k].m, 4);
    return pic;
  }
  const std::int64_t bytes = pixels * per_pixel;
  const std::int64_t remaining = in.remainingHint();
  if (remaining >= 0 && remaining < bytes)
    throw FormatError(FileLoc{in.name()}, "declared size " + std::to_string(r.xres) + "x" + std::to_string(r.yres) +
                                              " with " + std::to_string(pic.components) + " components needs " +
                                              std::to_string(bytes) + " bytes of pixel data, but only " +
                                              std::to_string(remaining) + " remain (truncated file?)");
  readFlat(in, pic, static_cast<std::size_t>(bytes));
  return pic;
}

SpectralPicture readSpectralPictureFile(const std::string& path) {
  ByteInput in = ByteInput::open(path);
  return readSpectralPicture(in);
}

std::vector<std::uint8_t> encodeSpectralPicture(const SpectralPicture& pic) {
  const std::string head = formatHeader(pic.header) + formatResolution(pic.resolution);
  std::vector<std::uint8_t> out(head.begin(), head.end());
  if (pic.components != 3) {
    out.insert(out.end(), pic.samples.begin(), pic.samples.end());
    return out;
  }
  std::vector<Rgbe> scan(static_cast<std::size_t>(pic.resolution.scanLength()));
  for (int s = 0; s < pic.resolution.numScans(); ++s) {
    for (std::size_t p = 0; p < scan.size(); ++p)
      std::memcpy(scan[p].m, &pic.samples[(static_cast<std::size_t>(s) * scan.size() + p) * 4], 4);
    encodeScanline(scan.data(), static_cast<int>(scan.size()), out);
  }
  return out;
}

void encodeSpectralPixel(const float* samples, int components, std::uint8_t* out) {
  float peak = samples[0];
  for (int k = 1; k < components; ++k) peak = std::max(peak, samples[k]);
  if (!(peak > 1e-32f)) {
    std::fill(out, out + components + 1, std::uint8_t{0});
    return;
  }
  int e = 0;
  (void)std::frexp(peak, &e);  // peak = f * 2^e with f in [0.5, 1)
  if (e + 128 > 255) {         // beyond the format's range: the largest value it holds
    std::fill(out, out + components + 1, std::uint8_t{255});
    return;
  }
  const double to_mantissa = std::ldexp(1.0, 8 - e);
  for (int k = 0; k < components; ++k)
    out[k] = samples[k] > 0 ? static_cast<std::uint8_t>(std::min(255.0, samples[k] * to_mantissa)) : 0;
  out[components] = static_cast<std::uint8_t>(std::max(e + 128, 0));
}

}  // namespace rad
