#include "rad/component_sheet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "rad/error.h"
#include "rad/exr.h"
#include "rad/png.h"

namespace rad {

namespace {

constexpr const char* kSamplesPrefix = "samples.";
constexpr const char* kLightPrefix = "light.";
constexpr int kMargin = 8;
constexpr uint8_t kBackground = 40;
constexpr uint8_t kInk[3] = {235, 235, 235};

bool hasLayer(const std::vector<std::string>& channels, const std::string& layer) {
  return std::find(channels.begin(), channels.end(), layer + ".R") != channels.end();
}

std::string formatNumber(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

uint8_t* pixel(Rgb8Image& image, int x, int y) {
  return image.rgb.data() + (static_cast<size_t>(y) * image.width + x) * 3;
}

// The lines above a tile: text is at most this many lines.
constexpr int kLabelLines = 2;
int lineHeight(int scale) { return (kGlyphHeight + 3) * scale; }

// Box-reduces one tile's worth of cells: the mean over each reduction x
// reduction block (partial blocks at the right and bottom edges over the
// cells they have), as `fill(tile_x, tile_y, first cells...)` needs it.
template <typename Cell, typename Paint>
void paintReduced(int width, int height, int reduction, Cell cell, Paint paint) {
  const int tw = (width + reduction - 1) / reduction, th = (height + reduction - 1) / reduction;
  for (int ty = 0; ty < th; ++ty)
    for (int tx = 0; tx < tw; ++tx) {
      decltype(cell(0, 0)) sum{};
      int count = 0;
      for (int y = ty * reduction; y < std::min(height, (ty + 1) * reduction); ++y)
        for (int x = tx * reduction; x < std::min(width, (tx + 1) * reduction); ++x) {
          sum += cell(x, y);
          ++count;
        }
      paint(tx, ty, sum, count);
    }
}

void paintLight(Rgb8Image& canvas, const SheetTile& tile, const CapictExr& exr, int reduction,
                const LargeBuffer<Color>& pixels) {
  paintReduced(exr.width, exr.height, reduction,
               [&](int x, int y) { return pixels[static_cast<size_t>(y) * exr.width + x]; },
               [&](int tx, int ty, const Color& sum, int count) {
                 uint8_t* p = pixel(canvas, tile.x + tx, tile.y + ty);
                 for (int k = 0; k < 3; ++k) p[k] = srgbByte(sum[k] / count * tile.exposure);
               });
}

void paintSamples(Rgb8Image& canvas, const SheetTile& tile, const CapictExr& exr, int reduction,
                  const std::vector<float>& sampled) {
  paintReduced(exr.width, exr.height, reduction,
               [&](int x, int y) { return sampled[static_cast<size_t>(y) * exr.width + x] > 0.f ? 1.0 : 0.0; },
               [&](int tx, int ty, double sum, int count) {
                 // White where nothing was traced, black where every cell was.
                 const auto grey = static_cast<uint8_t>(std::lround(255.0 * (1.0 - sum / count)));
                 uint8_t* p = pixel(canvas, tile.x + tx, tile.y + ty);
                 p[0] = p[1] = p[2] = grey;
               });
}

}  // namespace

CapictExr decodeCapictExr(const std::vector<uint8_t>& bytes, const std::string& name) {
  ExrImage composite = decodeExr(bytes, name);  // not an EXR, or no R, G, B: its own error
  const std::vector<std::string>& channels = composite.channel_names;
  CapictExr out;
  out.width = composite.width, out.height = composite.height;
  out.composite = std::move(composite.pixels);
  const std::string prefix = kSamplesPrefix;
  for (const std::string& channel : channels) {
    if (channel.compare(0, prefix.size(), prefix) != 0) continue;
    SheetBuffer b;
    b.name = channel.substr(prefix.size());
    const std::string light = kLightPrefix + b.name;
    b.incoming_light = hasLayer(channels, light);
    if (!b.incoming_light && !hasLayer(channels, b.name))
      throw FormatError(FileLoc{name}, "sample map " + channel + " has no buffer (no layer " + b.name + ".R/G/B)");
    b.light = decodeExr(bytes, name, b.incoming_light ? light : b.name).pixels;
    b.sampled = decodeExrChannel(bytes, name, channel);
    out.buffers.push_back(std::move(b));
  }
  if (out.buffers.empty())
    throw FormatError(FileLoc{name}, "no samples.NAME channels: not an OpenEXR written by capict -oe");
  return out;
}

double sheetExposure(const LargeBuffer<Color>& pixels) {
  double sum = 0;
  size_t count = 0;
  for (const Color& c : pixels) {
    const double b = brightness(c);
    if (b > 0 && std::isfinite(b)) {
      sum += std::log(b);
      ++count;
    }
  }
  return count == 0 ? 1.0 : 0.18 / std::exp(sum / static_cast<double>(count));
}

Sheet makeComponentSheet(const CapictExr& exr, const SheetOptions& options) {
  if (exr.width <= 0 || exr.height <= 0) throw FormatError("capict sheet: empty picture");
  Sheet sheet;
  const int max_width = std::max(1, options.max_tile_width);
  sheet.reduction = (exr.width + max_width - 1) / max_width;
  const int tw = (exr.width + sheet.reduction - 1) / sheet.reduction;
  const int th = (exr.height + sheet.reduction - 1) / sheet.reduction;
  // Labels twice as large once the tiles are wide enough for them.
  sheet.text_scale = tw >= 200 ? 2 : 1;
  const int scale = sheet.text_scale;

  std::vector<const SheetBuffer*> shown;
  for (const SheetBuffer& b : exr.buffers) {
    if (std::any_of(b.sampled.begin(), b.sampled.end(), [](float v) { return v > 0.f; }))
      shown.push_back(&b);
    else
      sheet.absent.push_back(b.name);
  }

  const size_t cells = static_cast<size_t>(exr.width) * exr.height;
  // Column 0: the composite over the legend; then a column per buffer shown.
  std::vector<std::array<SheetTile, 2>> columns;
  {
    SheetTile c;
    c.kind = SheetTile::Kind::kComposite;
    c.exposure = sheetExposure(exr.composite);
    c.labels = {"composite", "exposure " + formatNumber("%.3g", c.exposure)};
    SheetTile legend;
    legend.kind = SheetTile::Kind::kLegend;
    legend.labels = {"capict " + std::to_string(exr.width) + "x" + std::to_string(exr.height),
                     sheet.reduction > 1 ? "tiles 1/" + std::to_string(sheet.reduction) : "tiles 1/1"};
    columns.push_back({c, legend});
  }
  for (const SheetBuffer* b : shown) {
    SheetTile light;
    light.kind = SheetTile::Kind::kLight;
    light.buffer = b->name;
    light.exposure = sheetExposure(b->light);
    light.labels = {b->name, std::string(b->incoming_light ? "light" : "radiance") + " exposure " +
                                 formatNumber("%.3g", light.exposure)};
    SheetTile samples;
    samples.kind = SheetTile::Kind::kSamples;
    samples.buffer = b->name;
    const auto traced = static_cast<size_t>(std::count_if(b->sampled.begin(), b->sampled.end(),
                                                          [](float v) { return v > 0.f; }));
    samples.traced_fraction = static_cast<double>(traced) / static_cast<double>(cells);
    samples.labels = {b->name + " pass", formatNumber("%.1f", 100.0 * samples.traced_fraction) + "% traced"};
    columns.push_back({light, samples});
  }
  // The legend's body: what the rows are, and the buffers left out.
  std::vector<std::string> legend_body = {"top: each buffer", "exposed alone", "bottom: its pass,",
                                          "traced cells black"};
  for (const std::string& name : sheet.absent) legend_body.push_back("no cells: " + name);

  // Each column as wide as its tiles and its widest label.
  const int label_band = kLabelLines * lineHeight(scale);
  int x = kMargin;
  for (auto& column : columns) {
    int width = tw;
    for (const SheetTile& t : column)
      for (const std::string& line : t.labels) width = std::max(width, bitmapTextWidth(line, scale));
    if (column[1].kind == SheetTile::Kind::kLegend)
      for (const std::string& line : legend_body) width = std::max(width, bitmapTextWidth(line, scale));
    for (int row = 0; row < 2; ++row) {
      SheetTile& t = column[static_cast<size_t>(row)];
      t.x = x;
      t.y = kMargin + row * (label_band + th + kMargin) + label_band;
      t.width = tw, t.height = th;
    }
    x += width + kMargin;
  }
  const int legend_height = static_cast<int>(legend_body.size()) * lineHeight(scale);
  const int height = kMargin + 2 * (label_band + th + kMargin) + std::max(0, legend_height - th);
  sheet.canvas.width = x, sheet.canvas.height = height;
  sheet.canvas.rgb.assign(static_cast<size_t>(x) * height * 3, kBackground);

  for (auto& column : columns)
    for (SheetTile& t : column) {
      for (size_t line = 0; line < t.labels.size(); ++line)
        drawBitmapText(sheet.canvas, t.x, t.y - label_band + static_cast<int>(line) * lineHeight(scale), t.labels[line],
                       scale, kInk);
      switch (t.kind) {
        case SheetTile::Kind::kComposite:
          paintLight(sheet.canvas, t, exr, sheet.reduction, exr.composite);
          break;
        case SheetTile::Kind::kLight:
          for (const SheetBuffer* b : shown)
            if (b->name == t.buffer) paintLight(sheet.canvas, t, exr, sheet.reduction, b->light);
          break;
        case SheetTile::Kind::kSamples:
          for (const SheetBuffer* b : shown)
            if (b->name == t.buffer) paintSamples(sheet.canvas, t, exr, sheet.reduction, b->sampled);
          break;
        case SheetTile::Kind::kLegend:
          for (size_t line = 0; line < legend_body.size(); ++line)
            drawBitmapText(sheet.canvas, t.x, t.y + static_cast<int>(line) * lineHeight(scale), legend_body[line],
                           scale, kInk);
          break;
      }
      sheet.tiles.push_back(t);
    }
  return sheet;
}

}  // namespace rad
