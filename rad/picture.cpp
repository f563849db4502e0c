#include "rad/picture.h"

#include <fnmatch.h>

#include <algorithm>

#include "rad/error.h"
#include "rad/scanline.h"

namespace rad {

PictureStart readPictureStart(ByteInput& in) {
  PictureStart s;
  s.header = readHeader(in);
  const std::string fmt = s.header.format();
  if (!fmt.empty() && fnmatch("32-bit_rle_???e", fmt.c_str(), 0) != 0)
    throw FormatError(in.name() + ": unsupported picture format \"" + fmt +
                      "\" (expected 32-bit_rle_rgbe or 32-bit_rle_xyze)");
  std::string line;
  if (!in.readLine(line, 256)) throw FormatError(in.name() + ": missing resolution line");
  s.resolution = parseResolution(line, in.name());
  const long pixels = static_cast<long>(s.resolution.xres) * s.resolution.yres;
  if (pixels > kMaxPicturePixels)
    throw FormatError(in.name() + ": picture of " + std::to_string(s.resolution.xres) + "x" +
                      std::to_string(s.resolution.yres) + " pixels is larger than the limit of " +
                      std::to_string(kMaxPicturePixels) + " pixels");
  const int64_t remaining = in.remainingHint();
  const int64_t need =
      static_cast<int64_t>(s.resolution.numScans()) * minScanlineBytes(s.resolution.scanLength());
  if (remaining >= 0 && remaining < need)
    throw FormatError(in.name() + ": declared size " + std::to_string(s.resolution.xres) + "x" +
                      std::to_string(s.resolution.yres) + " needs at least " +
                      std::to_string(need) + " bytes of pixel data, but only " +
                      std::to_string(remaining) + " remain (truncated file?)");
  return s;
}

std::vector<Rgbe> readScanlines(ByteInput& in, const Resolution& res) {
  const int len = res.scanLength(), n = res.numScans();
  std::vector<Rgbe> out;
  // Grow with the data actually read rather than trusting the declared size, so
  // a short stream cannot make us allocate for a huge picture.
  out.reserve(std::min<size_t>(static_cast<size_t>(len) * n, size_t{1} << 20));
  std::vector<Rgbe> line(static_cast<size_t>(len));
  for (int s = 0; s < n; ++s) {
    readScanline(in, line.data(), len, s);
    out.insert(out.end(), line.begin(), line.end());
  }
  return out;
}

Picture readPicture(ByteInput& in) {
  PictureStart start = readPictureStart(in);
  std::vector<Rgbe> scans = readScanlines(in, start.resolution);
  Picture pic;
  pic.header = std::move(start.header);
  pic.file_resolution = start.resolution;
  pic.width = start.resolution.xres;
  pic.height = start.resolution.yres;
  pic.pixels.resize(scans.size());
  const Resolution& r = start.resolution;
  const int len = r.scanLength(), n = r.numScans();
  for (int s = 0; s < n; ++s)
    for (int p = 0; p < len; ++p)
      pic.pixels[r.canonicalIndex(s, p)] = decodeRgbe(scans[static_cast<size_t>(s) * len + p]);
  return pic;
}

Picture readPictureFile(const std::string& path) {
  ByteInput in = ByteInput::open(path);
  return readPicture(in);
}

std::vector<Color> toFileOrder(const Picture& pic, const Resolution& res) {
  std::vector<Color> out(pic.pixels.size());
  const int len = res.scanLength(), n = res.numScans();
  for (int s = 0; s < n; ++s)
    for (int p = 0; p < len; ++p)
      out[static_cast<size_t>(s) * len + p] = pic.pixels[res.canonicalIndex(s, p)];
  return out;
}

std::vector<uint8_t> encodePicture(const Header& header, const Resolution& res,
                                   const std::vector<Rgbe>& scan_pixels) {
  std::vector<uint8_t> out;
  const std::string head = formatHeader(header) + formatResolution(res);
  out.insert(out.end(), head.begin(), head.end());
  out.reserve(out.size() + scan_pixels.size() * 2);
  const int len = res.scanLength(), n = res.numScans();
  for (int s = 0; s < n; ++s) encodeScanline(scan_pixels.data() + static_cast<size_t>(s) * len, len, out);
  return out;
}

std::vector<uint8_t> encodePicture(const Picture& pic, const Header& header, int orientation) {
  Resolution res{orientation, pic.width, pic.height};
  std::vector<Color> ordered = toFileOrder(pic, res);
  std::vector<Rgbe> scans(ordered.size());
  for (size_t i = 0; i < ordered.size(); ++i) scans[i] = encodeRgbe(ordered[i]);
  return encodePicture(header, res, scans);
}

Header outputHeader(const Header& input, const std::vector<std::string>& argv,
                    const std::vector<std::string>& extra_lines, const std::string& format) {
  Header h = input.withoutFormat();
  if (h.lines.empty()) h.add("#?RADIANCE");
  if (!argv.empty()) h.add(formatCommandLine(argv));
  for (const auto& l : extra_lines) h.add(l);
  h.add(formatLine(format));
  return h;
}

}  // namespace rad
