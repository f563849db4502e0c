#include "engine/shell/recover.h"

#include <cstdio>
#include <memory>

#include "rad/byte_io.h"
#include "rad/error.h"
#include "rad/picture.h"
#include "rad/resolution.h"
#include "rad/scanline.h"

namespace engine {

SalvageResult salvagePicture(const std::string& path, const rad::View& view, bool xyz,
                             const std::string& own_program) {
  SalvageResult result;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    result.warning = "cannot open recover file \"" + path + "\"";
    return result;
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(f, &std::fclose);  // outlives `in`
  rad::ByteInput in(f, path);
  SalvagedPicture pic;
  std::string line;
  try {
    pic.header = rad::readHeader(in);
    if (!in.readLine(line, 256)) throw rad::FormatError("missing resolution line");
  } catch (const rad::FormatError&) {
    result.warning = "bad recover file \"" + path + "\" - not removed";
    return result;
  }
  rad::Resolution res;
  try {
    res = rad::parseResolution(line, path);
  } catch (const rad::FormatError&) {
    result.warning = "bad recover file \"" + path + "\" - not removed";
    return result;
  }
  auto refuse = [&](const std::string& why) {
    throw rad::FormatError(rad::FileLoc{path}, "cannot recover: " + why);
  };
  if (res.orientation != rad::kStandardOrientation) refuse("scanlines not in rpict's order (-Y N +X M)");
  if (res.xres <= 0 || res.yres <= 0 || static_cast<long>(res.xres) * res.yres > rad::kMaxPicturePixels)
    refuse("picture size " + std::to_string(res.xres) + "x" + std::to_string(res.yres) + " out of range");
  if (pic.header.isXyze() != xyz)
    refuse(std::string("an ") + (pic.header.isXyze() ? "XYZE" : "RGBE") + " picture, but the output is " +
           (xyz ? "XYZE (-pXYZ)" : "RGBE (-pRGB)"));
  pic.view = view;
  for (const std::string& text : pic.header.viewStrings(own_program)) rad::scanViewOptions(pic.view, text);
  pic.xres = res.xres;
  pic.yres = res.yres;
  pic.pixels = rad::LargeBuffer<rad::Rgbe>(static_cast<std::size_t>(res.xres) * res.yres);
  for (; pic.rows < res.yres; ++pic.rows) {
    try {
      rad::readScanline(in, pic.pixels.data() + static_cast<std::size_t>(pic.rows) * res.xres, res.xres, pic.rows);
    } catch (const rad::FormatError&) {
      break;  // cut short by the interruption: this row and the rest are rendered again
    }
  }
  result.picture = std::move(pic);
  return result;
}

}  // namespace engine
