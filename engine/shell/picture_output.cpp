#include "engine/shell/picture_output.h"

#include <ctime>

#include "rad/picture.h"
#include "rad/resolution.h"
#include "rad/scanline.h"

namespace engine {

rad::Header rendererHeader(const std::vector<std::string>& command_words, const rad::View& view,
                           double pixel_aspect, bool xyz) {
  rad::Header h;
  h.add("#?RADIANCE");
  h.add(rad::formatCommandLine(command_words));
  h.add(std::string("SOFTWARE= ") + rad::kSoftwareVersion);
  h.add(rad::formatViewLine(view));
  if (pixel_aspect < 0.995 || pixel_aspect > 1.005) h.add(rad::pixelAspectLine(pixel_aspect));
  const std::time_t now = std::time(nullptr);
  std::tm local{}, utc{};
  localtime_r(&now, &local);
  gmtime_r(&now, &utc);
  h.add(rad::dateLine("CAPDATE=", local));
  h.add(rad::dateLine("GMT=", utc));
  if (!xyz) {
    char buf[128];
    const auto& p = rad::kStandardPrimaries;
    std::snprintf(buf, sizeof buf, "PRIMARIES= %.4f %.4f %.4f %.4f %.4f %.4f %.4f %.4f", p[0], p[1],
                  p[2], p[3], p[4], p[5], p[6], p[7]);
    h.add(buf);
  }
  h.add(rad::formatLine(xyz ? rad::kFormatXyze : rad::kFormatRgbe));
  return h;
}

ScanlineWriter::ScanlineWriter(rad::ByteOutput& out, const rad::Header& header, int xres, int yres,
                               bool xyz)
    : out_(out), xres_(xres), yres_(yres), xyz_(xyz), line_(static_cast<size_t>(xres)) {
  out_.write(rad::formatHeader(header));
  out_.write(rad::formatResolution({rad::kStandardOrientation, xres, yres}));
}

void ScanlineWriter::writeRows(const rad::Color* rows, int count) {
  for (int r = 0; r < count; ++r) {
    const rad::Color* row = rows + static_cast<size_t>(r) * xres_;
    for (int x = 0; x < xres_; ++x)
      line_[x] = rad::encodeRgbe(xyz_ ? rad::rgbToXyz(row[x]) * static_cast<float>(rad::kWhiteEfficacy)
                                      : row[x]);
    encoded_.clear();
    rad::encodeScanline(line_.data(), xres_, encoded_);
    out_.write(encoded_.data(), encoded_.size());
  }
  rows_written_ += count;
  out_.flush();
}

void ScanlineWriter::writeRgbeRows(const rad::Rgbe* rows, int count) {
  for (int r = 0; r < count; ++r) {
    encoded_.clear();
    rad::encodeScanline(rows + static_cast<size_t>(r) * xres_, xres_, encoded_);
    out_.write(encoded_.data(), encoded_.size());
  }
  rows_written_ += count;
  out_.flush();
}

}  // namespace engine
