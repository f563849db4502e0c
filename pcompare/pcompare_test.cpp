#include "pcompare/pcompare.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "rad/error.h"
#include "rad/png.h"

namespace pcompare {
namespace {

rad::Picture flat(int w, int h, float value, double exposure = 1) {
  rad::Picture p;
  p.width = w, p.height = h;
  p.file_resolution = {rad::kStandardOrientation, w, h};
  p.pixels.assign(size_t(w) * h, rad::Color(value, value, value));
  p.header.lines = {"#?RADIANCE"};
  if (exposure != 1) p.header.add(rad::exposureLine(exposure));
  p.header.add("FORMAT=32-bit_rle_rgbe");
  return p;
}

TEST(PcompareOptions, RadianceAndGnuSpellings) {
  const Options o = parseOptions({"pcompare", "-tol", "0.1", "--rms", "0.02", "-rel", "0.01", "-max", "2",
                                  "-reduce", "16", "-ppd", "45", "-o", "m.hdr", "-png", "m.png", "a.hdr", "b.hdr"});
  EXPECT_EQ(o.tolerance, 0.1);
  EXPECT_EQ(*o.max_rel_rmse, 0.02);
  EXPECT_EQ(*o.max_mean_error, 0.01);
  EXPECT_EQ(*o.max_rel_diff, 2.0);
  EXPECT_EQ(o.reduce_cells, 16);
  EXPECT_EQ(o.vdp.pixels_per_degree, 45.0);
  EXPECT_EQ(o.map_hdr, "m.hdr");
  EXPECT_EQ(o.map_png, "m.png");
  EXPECT_EQ(o.path_a, "a.hdr");
  EXPECT_EQ(o.path_b, "b.hdr");
  EXPECT_FALSE(o.max_vdp_percent.has_value());
}

TEST(PcompareOptions, BadOptionsThrow) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"pcompare", "a.hdr"},
           {"pcompare", "a", "b", "c"},
           {"pcompare", "-tol", "abc", "a", "b"},
           {"pcompare", "-tol", "-1", "a", "b"},
           {"pcompare", "-bogus", "a", "b"},
           {"pcompare", "-adapt", "sideways", "a", "b"},
           {"pcompare", "-novdp", "-o", "m.hdr", "a", "b"},
           {"pcompare", "-", "-"}})
    EXPECT_THROW(parseOptions(args), rad::FormatError) << args[1];
  EXPECT_TRUE(parseOptions({"pcompare", "--help"}).help);
}

TEST(Pcompare, ExposureIsUndone) {
  // The same absolute picture saved at two exposures compares as identical.
  Options o;
  const Comparison c = compare(flat(16, 16, 0.5f), flat(16, 16, 1.0f, 2.0), o);
  EXPECT_NEAR(c.numeric.mean_ratio, 1.0, 1e-12);
  EXPECT_NEAR(c.numeric.mean_ref_cd_m2, 179 * 0.5, 1e-9);
  EXPECT_EQ(c.vdp->visible_percent, 0.0);
}

TEST(Pcompare, ThresholdsDecidePassOrFail) {
  Options o;
  o.run_vdp = false;
  o.max_mean_error = 0.05;
  EXPECT_TRUE(compare(flat(8, 8, 1.02f), flat(8, 8, 1.0f), o).failures.empty());
  o.max_rel_rmse = 0.01;  // 2% everywhere: rel_rmse 0.02
  const Comparison c = compare(flat(8, 8, 1.02f), flat(8, 8, 1.0f), o);
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_NE(c.failures[0].find("rel_rmse"), std::string::npos);
  EXPECT_NE(formatReport(c, o).find("result=fail"), std::string::npos);
}

TEST(Pcompare, DifferentSizesAreAnError) {
  Options o;
  o.path_a = "a.hdr", o.path_b = "b.hdr";
  try {
    compare(flat(8, 8, 1), flat(8, 9, 1), o);
    FAIL() << "no error";
  } catch (const rad::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("8x8"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("same size"), std::string::npos);
  }
}

TEST(Pcompare, MapsAreProbabilities) {
  Plane<float> p(3, 1);
  p.values = {0.0f, 0.5f, 1.0f};
  const std::vector<uint8_t> png = encodeMapPng(p);
  const rad::Rgb8Image img = rad::decodePng(png, "map.png");
  ASSERT_EQ(img.width, 3);
  EXPECT_EQ(img.rgb[0], 0);
  EXPECT_NEAR(img.rgb[3], 128, 1);
  EXPECT_EQ(img.rgb[6], 255);
  const std::vector<uint8_t> hdr = encodeMapPicture(p, {"pcompare", "a", "b"});
  rad::ByteInput in(hdr, "map.hdr");
  const rad::Picture back = rad::readPicture(in);
  EXPECT_NEAR(back.at(1, 0)[0], 0.5f, 0.01f);
  EXPECT_EQ(back.header.exposure(), 1.0);
}

}  // namespace
}  // namespace pcompare
