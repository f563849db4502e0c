#include "rad/spectrum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "rad/error.h"
#include "rad/reference_test_support.h"

namespace rad {
namespace {

using rad::testing::radianceReference;
using rad::testing::readReferenceRows;
using rad::testing::readReferenceText;

// Radiance's reference build contracts multiply-adds into fused
// instructions (-mfma in its CMake), ours does not: its spectral results
// differ from ours by a few float roundings. Relative to the colour's
// largest component, since clipping leaves tiny residues near zero.
void expectNearRadiance(const Color& ours, const Color& radiance, const std::string& what) {
  const float scale = std::max({std::fabs(radiance[0]), std::fabs(radiance[1]), std::fabs(radiance[2])});
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(ours[c], radiance[c], 1e-6f * scale + 1e-12f) << what << " component " << c;
}

TEST(Spectrum, ObserverTablesSpanRadiancesRanges) {
  // Where each cumulative function leaves 0 and reaches 65535.
  const int first[3] = {362, 386, 359}, last[3] = {774, 760, 624};
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(cieCumulative(c, first[c]), 0) << c;
    EXPECT_GT(cieCumulative(c, first[c] + 1), 0) << c;
    EXPECT_LT(cieCumulative(c, last[c] - 1), 65535) << c;
    EXPECT_EQ(cieCumulative(c, last[c]), 65535) << c;
    EXPECT_EQ(cieCumulative(c, 200), 0);
    EXPECT_EQ(cieCumulative(c, 900), 65535);
  }
  // y-bar peaks at 555 nm: the steepest rise of its integral is near there
  // (the rise from nm to nm + 1 is y-bar at nm + 2, and flat at the top).
  int steepest = 0, at = 0;
  for (int nm = 400; nm < 700; ++nm) {
    const int rise = cieCumulative(1, nm + 1) - cieCumulative(1, nm);
    if (rise > steepest) steepest = rise, at = nm;
  }
  EXPECT_GE(at, 550);
  EXPECT_LE(at, 556);
}

TEST(Spectrum, EqualEnergyIsWhite) {
  const std::vector<float> flat(24, 1.f);
  const Color white = spectrumToRgb(flat, 780, 380);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(white[c], 1.f, 1e-3f);
}

TEST(Spectrum, ThreeSamplesLongFirstAreRgb) {
  const std::vector<float> rgb = {0.25f, 2.f, 7.f};
  EXPECT_EQ(spectrumToRgb(rgb, 700, 400), Color(0.25f, 2.f, 7.f));
}

TEST(Spectrum, GamutClipping) {
  EXPECT_EQ(cieToRgb(Color(0.5f, -0.1f, 0.5f)), Color());  // negative luminance: black
  // A saturated colour keeps its luminance, its negative component pulled to 0.
  const Color c = cieToRgb(Color(0.1f, 0.6f, 0.1f));
  EXPECT_GE(std::min({c[0], c[1], c[2]}), -1e-6f);
  EXPECT_NEAR(brightness(c), 0.6, 0.01);
}

TEST(Spectrum, PrimitiveNeedsFiveArguments) {
  const std::vector<double> four = {400, 700, 1, 1};
  EXPECT_THROW(spectrumPrimitiveRgb(four), FormatError);
}

TEST(Spectrum, FewSamplesOverAWideRangeAreBlack) {
  // Radiance resamples these into fewer than three bands and then reads
  // memory it never wrote (rtrace shows ~0); we give black.
  const std::vector<double> args = {380, 780, 1, 1, 1};
  EXPECT_EQ(spectrumPrimitiveRgb(args), Color());
}

TEST(Spectrum, SpecfileWantsOneDimension) {
  const DataSet d = readDataFile("2 0 1 2 0 1 2 1 2 3 4", "f.dat");
  EXPECT_THROW(specfileRgb(d), FormatError);
}

// spectrum and specfile through real rtrace (testdata/radiance/spectra.out):
// "spectrum args : r g b" or "specfile file : r g b".
TEST(Spectrum, EqualsRadiance) {
  std::istringstream lines(readReferenceText("spectra.out"));
  int spectra = 0, files = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string kind, word;
    words >> kind;
    std::vector<double> args;
    std::string file;
    while (words >> word && word != ":") {
      if (kind == "spectrum")
        args.push_back(std::stod(word));
      else
        file = word;
    }
    Color radiance;
    words >> radiance[0] >> radiance[1] >> radiance[2];
    ASSERT_TRUE(words) << line;
    if (kind == "spectrum") {
      expectNearRadiance(spectrumPrimitiveRgb(args), radiance, line);
      ++spectra;
    } else {
      expectNearRadiance(specfileRgb(readDataFilePath(radianceReference(file).string())), radiance, line);
      ++files;
    }
  }
  EXPECT_EQ(spectra, 17);
  EXPECT_EQ(files, 3);
}

// specdata with the identity function along x: dataVector, then the samples
// and edges sampleSpectrum gives, converted.
TEST(Spectrum, SpecdataEqualsRadiance) {
  const DataSet d = readDataFilePath(radianceReference("specdata2.dat").string());
  const auto rows = readReferenceRows("specdata.out");
  ASSERT_GT(rows.size(), 30u);
  for (const auto& row : rows) {
    const std::vector<double> x = {row[0]};
    const SpectrumSamples s = sampleSpectrum(dataVector(d, x));
    ASSERT_EQ(s.wavelengths.size(), 7u);
    EXPECT_DOUBLE_EQ(s.wavelengths[1], 450.0);
    std::vector<float> values(s.values.begin(), s.values.end());
    expectNearRadiance(spectrumToRgb(values, s.first_edge_nm, s.last_edge_nm),
                       Color(static_cast<float>(row[2]), static_cast<float>(row[3]), static_cast<float>(row[4])),
                       "specdata at x = " + std::to_string(row[0]));
  }
}

}  // namespace
}  // namespace rad
