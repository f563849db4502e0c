#include "rad/component_sheet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "rad/error.h"
#include "rad/exr.h"

namespace rad {
namespace {

// A small capict result: a gradient composite, the direct pass's radiance,
// an indirect_diffuse light with every third cell traced, and a buffer whose
// pass traced nothing.
CapictExr example(int w, int h) {
  CapictExr e;
  e.width = w, e.height = h;
  const size_t n = static_cast<size_t>(w) * h;
  e.composite.resize(n);
  SheetBuffer direct{"direct", false, LargeBuffer<Color>(n), std::vector<float>(n, 0.f)};
  SheetBuffer diffuse{"indirect_diffuse", true, LargeBuffer<Color>(n), std::vector<float>(n, 0.f)};
  SheetBuffer glass{"glass_reflection", true, LargeBuffer<Color>(n), std::vector<float>(n, 0.f)};
  for (size_t i = 0; i < n; ++i) {
    const auto v = static_cast<float>(i + 1) / static_cast<float>(n);
    direct.light[i] = Color(v, v * .5f, 0.f);
    diffuse.light[i] = Color(.02f, .03f, .04f * v);
    e.composite[i] = direct.light[i] + diffuse.light[i];
    direct.sampled[i] = i % 2 == 0 ? 1.f : 0.f;
    diffuse.sampled[i] = i % 3 == 0 ? 1.f : 0.f;
  }
  e.buffers.push_back(std::move(direct));
  e.buffers.push_back(std::move(glass));
  e.buffers.push_back(std::move(diffuse));
  return e;
}

const uint8_t* at(const Rgb8Image& image, int x, int y) {
  return image.rgb.data() + (static_cast<size_t>(y) * image.width + x) * 3;
}

const SheetTile& find(const Sheet& sheet, SheetTile::Kind kind, const std::string& buffer = "") {
  for (const SheetTile& t : sheet.tiles)
    if (t.kind == kind && t.buffer == buffer) return t;
  throw std::runtime_error("no such tile: " + buffer);
}

bool inkIn(const Rgb8Image& image, int x0, int y0, int x1, int y1) {
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x)
      if (at(image, x, y)[0] == 235) return true;
  return false;
}

TEST(ComponentSheet, ExposureIsTheLogAverage) {
  LargeBuffer<Color> flat(10, Color(.36f, .36f, .36f));
  EXPECT_NEAR(sheetExposure(flat), 0.5, 1e-6);
  flat[3] = Color();  // black cells do not count
  EXPECT_NEAR(sheetExposure(flat), 0.5, 1e-6);
  EXPECT_EQ(sheetExposure(LargeBuffer<Color>(4)), 1.0);
}

TEST(ComponentSheet, TilesHoldTheExposedBuffersAndTheSampleMaps) {
  const CapictExr e = example(12, 8);
  const Sheet sheet = makeComponentSheet(e);
  EXPECT_EQ(sheet.reduction, 1);
  ASSERT_EQ(sheet.absent, std::vector<std::string>{"glass_reflection"});
  // Composite and legend, then the two buffers whose pass traced cells.
  ASSERT_EQ(sheet.tiles.size(), 6u);
  EXPECT_EQ(sheet.canvas.rgb.size(), static_cast<size_t>(sheet.canvas.width) * sheet.canvas.height * 3);
  for (const SheetTile& t : sheet.tiles) {
    EXPECT_EQ(t.width, 12);
    EXPECT_EQ(t.height, 8);
    EXPECT_GE(t.x, 0);
    EXPECT_LE(t.x + t.width, sheet.canvas.width);
    EXPECT_LE(t.y + t.height, sheet.canvas.height);
    ASSERT_EQ(t.labels.size(), 2u);
    // The labels are drawn above the picture area.
    EXPECT_TRUE(inkIn(sheet.canvas, t.x, t.y - 20, sheet.canvas.width, t.y)) << t.labels[0];
  }
  const SheetTile& composite = find(sheet, SheetTile::Kind::kComposite);
  const SheetTile& direct = find(sheet, SheetTile::Kind::kLight, "direct");
  const SheetTile& diffuse = find(sheet, SheetTile::Kind::kLight, "indirect_diffuse");
  const SheetTile& diffuse_map = find(sheet, SheetTile::Kind::kSamples, "indirect_diffuse");
  const SheetTile& direct_map = find(sheet, SheetTile::Kind::kSamples, "direct");
  EXPECT_EQ(composite.labels[0], "composite");
  EXPECT_NEAR(composite.exposure, sheetExposure(e.composite), 1e-12);
  EXPECT_EQ(diffuse.labels[0], "indirect_diffuse");
  EXPECT_NE(diffuse.labels[1].find("light exposure"), std::string::npos) << diffuse.labels[1];
  EXPECT_NE(direct.labels[1].find("radiance exposure"), std::string::npos) << direct.labels[1];
  EXPECT_EQ(diffuse_map.labels[1], "33.3% traced");
  EXPECT_EQ(direct_map.labels[1], "50.0% traced");
  EXPECT_NEAR(diffuse_map.traced_fraction, 32.0 / 96.0, 1e-12);
  // Each buffer has its own exposure: the dim diffuse light is brightened.
  EXPECT_GT(diffuse.exposure, 3 * direct.exposure);
  // Columns left to right, rows top to bottom.
  EXPECT_LT(composite.x, direct.x);
  EXPECT_EQ(direct.x, direct_map.x);
  EXPECT_LT(direct.y, direct_map.y);

  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 12; ++x) {
      const size_t i = static_cast<size_t>(y) * 12 + x;
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(at(sheet.canvas, composite.x + x, composite.y + y)[k],
                  srgbByte(e.composite[i][k] * composite.exposure));
        ASSERT_EQ(at(sheet.canvas, direct.x + x, direct.y + y)[k], srgbByte(e.buffers[0].light[i][k] * direct.exposure));
        ASSERT_EQ(at(sheet.canvas, diffuse.x + x, diffuse.y + y)[k],
                  srgbByte(e.buffers[2].light[i][k] * diffuse.exposure));
        ASSERT_EQ(at(sheet.canvas, diffuse_map.x + x, diffuse_map.y + y)[k], i % 3 == 0 ? 0 : 255) << i;
      }
    }
}

TEST(ComponentSheet, LargePicturesAreBoxReduced) {
  const CapictExr e = example(50, 21);
  const Sheet sheet = makeComponentSheet(e, SheetOptions{20});
  EXPECT_EQ(sheet.reduction, 3);
  const SheetTile& direct = find(sheet, SheetTile::Kind::kLight, "direct");
  const SheetTile& map = find(sheet, SheetTile::Kind::kSamples, "direct");
  EXPECT_EQ(direct.width, 17);  // 50 / 3, the last column over 2 cells
  EXPECT_EQ(direct.height, 7);
  // Tile pixel (4, 2) is the mean of cells x 12..14, y 6..8.
  Color sum;
  int traced = 0;
  for (int y = 6; y < 9; ++y)
    for (int x = 12; x < 15; ++x) {
      sum += e.buffers[0].light[static_cast<size_t>(y) * 50 + x];
      traced += e.buffers[0].sampled[static_cast<size_t>(y) * 50 + x] > 0;
    }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(at(sheet.canvas, direct.x + 4, direct.y + 2)[k], srgbByte(sum[k] / 9 * direct.exposure));
  EXPECT_EQ(at(sheet.canvas, map.x + 4, map.y + 2)[0], std::lround(255.0 * (1.0 - traced / 9.0)));
  // The last, partial column averages the two cells it has.
  const Color last = e.buffers[0].light[48] + e.buffers[0].light[49] + e.buffers[0].light[98] +
                     e.buffers[0].light[99] + e.buffers[0].light[148] + e.buffers[0].light[149];
  EXPECT_EQ(at(sheet.canvas, direct.x + 16, direct.y)[0], srgbByte(last[0] / 6 * direct.exposure));
}

TEST(ComponentSheet, ReadsCapictsExr) {
  const CapictExr e = example(6, 4);
  std::vector<ExrLayer> layers{{"", e.composite}, {"direct", e.buffers[0].light},
                               {"indirect_diffuse", e.composite}, {"light.indirect_diffuse", e.buffers[2].light}};
  std::vector<ExrChannel> channels{{"samples.direct", e.buffers[0].sampled},
                                   {"samples.indirect_diffuse", e.buffers[2].sampled}};
  const CapictExr read = decodeCapictExr(encodeExr(6, 4, layers, channels), "x.exr");
  EXPECT_EQ(read.width, 6);
  EXPECT_EQ(read.height, 4);
  ASSERT_EQ(read.buffers.size(), 2u);
  EXPECT_EQ(read.buffers[0].name, "direct");
  EXPECT_FALSE(read.buffers[0].incoming_light);
  EXPECT_EQ(read.buffers[1].name, "indirect_diffuse");
  EXPECT_TRUE(read.buffers[1].incoming_light);  // light.NAME, not the radiance
  for (size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(read.composite[i], e.composite[i]);
    EXPECT_EQ(read.buffers[0].light[i], e.buffers[0].light[i]);
    EXPECT_EQ(read.buffers[1].light[i], e.buffers[2].light[i]);
    EXPECT_EQ(read.buffers[1].sampled[i], e.buffers[2].sampled[i]);
  }
}

std::string errorOf(const std::vector<uint8_t>& bytes) {
  try {
    decodeCapictExr(bytes, "bad.exr");
  } catch (const FormatError& err) {
    return err.what();
  }
  return "";
}

TEST(ComponentSheet, BadInputIsNamed) {
  const CapictExr e = example(6, 4);
  // Not an EXR at all.
  EXPECT_NE(errorOf({'#', '?', 'R', 'A', 'D'}).find("bad.exr: not a readable OpenEXR"), std::string::npos)
      << errorOf({'#', '?'});
  // An EXR that capict did not write: no sample maps.
  const std::string none = errorOf(encodeExr(6, 4, {{"", e.composite}}));
  EXPECT_NE(none.find("bad.exr: no samples.NAME channels"), std::string::npos) << none;
  // A sample map without its buffer.
  const std::string orphan =
      errorOf(encodeExr(6, 4, {{"", e.composite}}, {{"samples.indirect_glossy", e.buffers[0].sampled}}));
  EXPECT_NE(orphan.find("bad.exr: sample map samples.indirect_glossy has no buffer"), std::string::npos) << orphan;
  // No composite.
  EXPECT_FALSE(errorOf(encodeExr(6, 4, {{"direct", e.buffers[0].light}},
                                 {{"samples.direct", e.buffers[0].sampled}})).empty());
}

}  // namespace
}  // namespace rad
