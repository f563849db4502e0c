#include "bsdf/tensor_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bsdf/bsdf_file.h"
#include "bsdf/shirley_chiu.h"
#include "rad/error.h"

namespace bsdf {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string testFile(const char* name) { return std::string(CAPICT_BSDF_TESTDATA) + "/" + name; }

// A direction on the front (z > 0) or back side through a point of the disk.
Dir fromDisk(std::array<double, 2> d, bool front) {
  const double z = std::sqrt(std::max(0.0, 1 - d[0] * d[0] - d[1] * d[1]));
  return {d[0], d[1], front ? z : -z};
}

// A one-block tensor-tree file.
std::string treeFile(const std::string& structure, const std::string& tree,
                     const std::string& direction = "Reflection Back", const std::string& basis = "LBNL/Shirley-Chiu") {
  return "<?xml version='1.0'?>\n<WindowElement><FileType>BSDF</FileType><Optical><Layer>\n"
         "<DataDefinition><IncidentDataStructure>" +
         structure +
         "</IncidentDataStructure></DataDefinition>\n"
         "<WavelengthData><Wavelength>Visible</Wavelength><WavelengthDataBlock>\n"
         "<WavelengthDataDirection>" +
         direction + "</WavelengthDataDirection><AngleBasis>" + basis + "</AngleBasis>\n<ScatteringData>\n" + tree +
         "\n</ScatteringData></WavelengthDataBlock></WavelengthData></Layer></Optical></WindowElement>\n";
}

// A grid of 2^(nd lg) values, value k at index k (times `scale`).
std::string gridText(int nd, int lg, double scale) {
  std::string s = "{";
  for (int k = 0; k < 1 << (nd * lg); ++k) s += " " + std::to_string(scale * (k + 1));
  return s + " }";
}

TEST(ShirleyChiu, SquareAndDiskMapBothWays) {
  for (double x = 0.03; x < 1; x += 0.1)
    for (double y = 0.05; y < 1; y += 0.1) {
      const auto d = squareToDisk(x, y);
      EXPECT_LE(d[0] * d[0] + d[1] * d[1], 1.0);
      const auto s = diskToSquare(d[0], d[1]);
      EXPECT_NEAR(s[0], x, 1e-9);
      EXPECT_NEAR(s[1], y, 1e-9);
    }
  const auto c = squareToDisk(0.5, 0.5);
  EXPECT_NEAR(c[0], 0, 1e-12);
  EXPECT_NEAR(c[1], 0, 1e-12);
}

TEST(TensorTree, LambertianTreeIntegratesToItsAlbedo) {
  for (const int nd : {3, 4}) {
    // A branch of single values and grids, every value albedo / pi.
    const double albedo = 0.37;
    const std::string v = std::to_string(albedo / kPi);
    std::string tree = "{";
    for (int k = 0; k < 1 << nd; ++k) {
      if (k % 3 == 0) {
        tree += "{" + v + "}";
      } else {
        tree += "{";
        for (int j = 0; j < 1 << nd; ++j) tree += " " + v;
        tree += "}";
      }
    }
    tree += "}";
    const TensorTree t = TensorTree::parse(tree, nd, Distribution::front_reflection);
    for (const Dir& in : {Dir{0, 0, 1}, fromDisk({0.6, 0.2}, true), fromDisk({-0.1, -0.95}, true)}) {
      EXPECT_NEAR(t.hemispherical(in), albedo, 1e-5) << nd;
      EXPECT_NEAR(t.evaluate(in, fromDisk({0.3, -0.4}, true)), albedo / kPi, 1e-3 * albedo) << nd;
      EXPECT_EQ(t.hemispherical(fromDisk({0.1, 0.1}, false)), 0.0);  // the wrong side
    }
    EXPECT_NEAR(t.maxHemispherical(), albedo, 1e-5);
    EXPECT_NEAR(t.minProjectedSolidAngle(), kPi / 16, 1e-12);  // the grids' cells are 1/4 wide
  }
}

TEST(TensorTree, LambertianFileIsPlasticsClosedForm) {
  const Bsdf b = readBsdfFile(testFile("lambert_tt3.xml"));
  EXPECT_NEAR(b.lamb_rf, 0.5, 1e-5);
  EXPECT_NEAR(b.lamb_rb, 0.5, 1e-5);
  EXPECT_FALSE(b.rf);  // nothing left once the Lambertian part is out
  EXPECT_FALSE(b.transmits());
  const Dir in = fromDisk({0.4, 0.3}, true);
  EXPECT_NEAR(b.evaluate(in, fromDisk({-0.7, 0.1}, true)), 0.5 / kPi, 1e-6);
  EXPECT_EQ(b.minSolidAngle(in, in), kPi);  // all diffuse, as Radiance's SDsizeBSDF()
}

TEST(TensorTree, LookupsAtCellCentresReturnTheStoredValues) {
  // TensorTree4 over a 4 x 4 x 4 x 4 grid: value k at grid index k.
  const TensorTree t = TensorTree::parse(gridText(4, 2, 0.001), 4, Distribution::front_reflection);
  for (int k = 0; k < 256; ++k) {
    double pos[4], cmin[4], size = 0;
    for (int i = 0; i < 4; ++i) pos[i] = (((k >> (2 * (3 - i))) & 3) + 0.5) / 4;
    EXPECT_FLOAT_EQ(t.lookup(pos, cmin, size), 0.001f * static_cast<float>(k + 1));
    EXPECT_EQ(size, 0.25);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(cmin[i], pos[i] - 0.125);
    // The same through directions: the incident one's square is of its opposite.
    const auto a = squareToDisk(pos[0], pos[1]), o = squareToDisk(pos[2], pos[3]);
    const double v = t.evaluate(fromDisk({-a[0], -a[1]}, true), fromDisk(o, true));
    EXPECT_NEAR(v, 0.001 * (k + 1), 2e-4 * 0.001 * (k + 1));  // Radiance's perturbation, a part in 10^4
  }
  // A branch: child bit i is the upper half of dimension i.
  std::string tree = "{";
  for (int k = 0; k < 8; ++k) tree += "{" + std::to_string(k + 1) + "}";
  const TensorTree b = TensorTree::parse(tree + "}", 3, Distribution::front_reflection);
  for (int k = 0; k < 8; ++k) {
    const double pos[3] = {k & 1 ? .75 : .25, k & 2 ? .75 : .25, k & 4 ? .75 : .25};
    double cmin[3], size = 0;
    EXPECT_EQ(b.lookup(pos, cmin, size), static_cast<float>(k + 1));
    EXPECT_EQ(size, 0.5);
  }
}

TEST(TensorTree, IsotropicTreeTurnsWithTheIncidentAzimuth) {
  // Radial incident coordinate 16 cells (lower half used); the output
  // square's cells at the mirror direction (+x after the turn, on the
  // boundary between two cells) hold 5.
  std::string grid = "{";
  const int n = 16;
  const double sin_in = 0.6;
  const auto mirror = diskToSquare(sin_in, 0);
  const int x0 = static_cast<int>(n * (0.5 - 0.5 * sin_in)), x1 = static_cast<int>(n * mirror[0]),
            x2 = static_cast<int>(n * mirror[1]);
  for (int k = 0; k < n * n * n; ++k)
    grid += k == (x0 * n + x1) * n + x2 || k == (x0 * n + x1) * n + x2 - 1 ? " 5" : " 0.01";
  const TensorTree iso = TensorTree::parse(grid + " }", 3, Distribution::front_reflection);
  for (double azi = 0; azi < 6.2; azi += 0.7) {
    const Dir in{sin_in * std::cos(azi), sin_in * std::sin(azi), 0.8};
    EXPECT_NEAR(iso.evaluate(in, {-in[0], -in[1], in[2]}), 5.0, 5e-3) << azi;
    EXPECT_NEAR(iso.evaluate(in, {in[0], in[1], in[2]}), 0.01, 1e-5) << azi;  // back towards the source
    // Sampling lands at the mirror direction nearly always (5 * its area
    // against 0.01 * the rest).
    Dir out{};
    double total = 0;
    ASSERT_TRUE(iso.sample(in, 0.5, 0.5, 0.5, out, total));
    EXPECT_NEAR(out[0], -in[0], 0.15);
    EXPECT_NEAR(out[1], -in[1], 0.15);
    EXPECT_GT(out[2], 0);
  }
}

TEST(TensorTree, SamplesFollowValueTimesSolidAngle) {
  // Transmission from the front over a 2^4 grid: the outgoing quadrant's
  // weight is its value (all cells are a quarter of the square).
  const TensorTree t = TensorTree::parse(gridText(4, 1, 0.1), 4, Distribution::front_transmission);
  const Dir in = fromDisk(squareToDisk(0.2, 0.7), true);  // incident square (0.8, 0.3) -> cells 1, 0
  const double expected_total = kPi * 0.25 * 0.1 * ((9 + 10 + 11 + 12));
  EXPECT_NEAR(t.hemispherical(in), expected_total, 1e-6);  // values are floats
  int counts[4] = {0, 0, 0, 0};
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    Dir out{};
    double total = 0;
    ASSERT_TRUE(t.sample(in, (k + 0.5) / n, 0.3, 0.6, out, total));
    EXPECT_LT(out[2], 0);  // through to the back
    const auto sq = diskToSquare(out[0], out[1]);
    ++counts[(sq[0] >= 0.5 ? 2 : 0) + (sq[1] >= 0.5 ? 1 : 0)];
  }
  for (int q = 0; q < 4; ++q) EXPECT_NEAR(counts[q] / double(n), (9 + q) / 42.0, 1e-3) << q;
  // From the back, by reciprocity: the incident square is looked up among
  // the outgoing coordinates, and light leaves at the front.
  Dir out{};
  double total = 0;
  ASSERT_TRUE(t.sample(fromDisk({0.2, 0.3}, false), 0.5, 0.5, 0.5, out, total));
  EXPECT_GT(out[2], 0);
}

TEST(TensorTree, LambertianPartIsTheSmallestValue) {
  const TensorTree lobe = TensorTree::parse(gridText(4, 1, 0.1), 4, Distribution::front_reflection);
  TensorTree t = lobe;
  const double hemi = t.maxHemispherical();
  EXPECT_NEAR(t.subtractMinimum(), kPi * 0.1, 1e-6);
  EXPECT_NEAR(t.maxHemispherical(), hemi - kPi * 0.1, 1e-6);
  EXPECT_NEAR(t.evaluate({0, 0, 1}, {0, 0, 1}) + 0.1, lobe.evaluate({0, 0, 1}, {0, 0, 1}), 1e-3);
}

void expectRefused(const std::string& xml, const std::string& what) {
  try {
    (void)readBsdf(xml, "tree.xml");
    ADD_FAILURE() << "accepted; expected: " << what;
  } catch (const rad::FormatError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("tree.xml"), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

TEST(TensorTree, MalformedTreesAreRefusedNamingTheFile) {
  expectRefused(treeFile("TensorTree3", "{ 1 2 3 }"), "leaf with 3 values");
  expectRefused(treeFile("TensorTree4", "{ 1 2 3 4 5 6 7 8 }"), "leaf with 8 values");
  expectRefused(treeFile("TensorTree3", "{ }"), "leaf with 0 values");
  expectRefused(treeFile("TensorTree3", "{ {1} {2} }"), "missing '{'");  // a branch of 2, not 8
  expectRefused(treeFile("TensorTree3", "{ 1 "), "missing '}'");
  expectRefused(treeFile("TensorTree3", "{ 1 } }"), "extra characters");
  expectRefused(treeFile("TensorTree3", "{ 1 x 3 4 5 6 7 8 }"), "'x' is not a number");
  expectRefused(treeFile("TensorTree3", "{ 1 {2} 3 4 5 6 7 8 }"), "leaf with 2 values");  // counted to the first '}'
  expectRefused(treeFile("TensorTree3", "{ 1 {2 3 4 5 6 7 8 }"), "'{2' is not a number");
  expectRefused(treeFile("TensorTree3", ""), "missing ScatteringData");
  expectRefused(treeFile("TensorTree3", "{1}", "Reflection Back", "LBNL/Klems Full"), "unsupported angle basis");
  expectRefused(treeFile("TensorTree3", "{1}", "Reflection Back", ""), "missing AngleBasis");
  expectRefused(treeFile("TensorTree3", "{1}", "Sideways"), "no visible-light tensor tree");
  // A depth bomb: nesting beyond 2^-16 is refused before it is followed far.
  expectRefused(treeFile("TensorTree4", std::string(100000, '{')), "nested deeper than 16");
  // A grid that would make cells finer than 2^-16 below a deep branch.
  std::string deep;
  for (int i = 0; i < 15; ++i) deep += "{";
  expectRefused(treeFile("TensorTree3", deep + gridText(3, 2, 1.0)), "finer than 2^-16");
}

TEST(TensorTree, NegativeValuesReadAsZero) {
  const TensorTree t = TensorTree::parse("{ -1, 2, 3, 4, 5, 6, 7, 8 }", 3, Distribution::front_reflection);
  const double pos[3] = {0.1, 0.1, 0.1};
  double cmin[3], size = 0;
  EXPECT_EQ(t.lookup(pos, cmin, size), 0.f);
}

}  // namespace
}  // namespace bsdf
