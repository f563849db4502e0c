#include "bsdf/bsdf_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>

#include "bsdf/klems.h"
#include "rad/error.h"

namespace bsdf {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string testFile(const char* name) { return std::string(CAPICT_BSDF_TESTDATA) + "/" + name; }

Dir unit(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

// A minimal file over the quarter basis (41 x 41), every value `v`, one
// distribution; `count` values written (41 * 41 is right).
std::string quarterFile(const std::string& direction, double v, int count, const std::string& basis = "LBNL/Klems Quarter",
                        const std::string& definition = "", bool vary = false) {
  std::string data;
  for (int k = 0; k < count; ++k) data += (k % 41 ? ", " : "\n") + std::to_string(vary ? v * (1 + k % 7) : v);
  return "<?xml version='1.0'?>\n<WindowElement><FileType>BSDF</FileType><Optical><Layer>\n"
         "<DataDefinition><IncidentDataStructure>Columns</IncidentDataStructure>" +
         definition +
         "</DataDefinition>\n"
         "<WavelengthData><Wavelength>Visible</Wavelength><WavelengthDataBlock>\n"
         "<WavelengthDataDirection>" +
         direction + "</WavelengthDataDirection><ColumnAngleBasis>" + basis +
         "</ColumnAngleBasis><RowAngleBasis>" + basis + "</RowAngleBasis>\n<ScatteringData>" + data +
         "\n</ScatteringData></WavelengthDataBlock></WavelengthData></Layer></Optical></WindowElement>\n";
}

TEST(KlemsBasis, StandardBasesCoverTheHemisphere) {
  const auto& bases = standardBases();
  ASSERT_EQ(bases.size(), 3u);
  EXPECT_EQ(bases[0].count, 145);
  EXPECT_EQ(bases[1].count, 77);
  EXPECT_EQ(bases[2].count, 41);
  for (const auto& b : bases) {
    double sum = 0;
    for (int p = 0; p < b.count; ++p) sum += b.projectedSolidAngle(p);
    EXPECT_NEAR(sum, kPi, 1e-9) << b.name;
    EXPECT_LT(b.projectedSolidAngle(b.count), 0);
  }
}

TEST(KlemsBasis, EveryPatchHoldsTheDirectionsItGives) {
  for (const auto& b : standardBases())
    for (int p = 0; p < b.count; ++p)
      for (const double u : {0.02, 0.5, 0.97})
        for (const double v : {0.03, 0.5, 0.96}) {
          Dir d;
          ASSERT_TRUE(b.direction(p, u, v, d));
          EXPECT_EQ(b.index(d), p) << b.name << " patch " << p;
        }
  EXPECT_EQ(standardBases()[0].index({0, 0, -1}), -1);
}

TEST(KlemsMatrix, IncidentAndOutgoingSidesFollowTheDistribution) {
  const AngleBasis& q = standardBases()[2];
  const KlemsMatrix tf(Distribution::front_transmission, q, q, std::vector<float>(41 * 41, 1.f));
  EXPECT_GE(tf.incidentIndex(unit(0.3, 0.1, 1)), 0);
  EXPECT_EQ(tf.incidentIndex(unit(0.3, 0.1, -1)), -1);
  EXPECT_GE(tf.outgoingIndex(unit(0.3, 0.1, -1)), 0);
  EXPECT_EQ(tf.outgoingIndex(unit(0.3, 0.1, 1)), -1);
  // Straight through is the same patch on both sides.
  const Dir in = unit(0.5, 0.2, 0.6);
  EXPECT_EQ(tf.incidentIndex(in), tf.outgoingIndex({-in[0], -in[1], -in[2]}));
  const KlemsMatrix rf(Distribution::front_reflection, q, q, std::vector<float>(41 * 41, 1.f));
  EXPECT_EQ(rf.incidentIndex(in), rf.outgoingIndex({-in[0], -in[1], in[2]}));  // the mirror direction
}

TEST(BsdfFile, ClearGlazingReadsAllFourDistributions) {
  const Bsdf b = readBsdfFile(testFile("clear_glazing.xml"));
  ASSERT_TRUE(b.tf && b.tb && b.rf && b.rb);
  const auto& tf = dynamic_cast<const KlemsMatrix&>(*b.tf);
  EXPECT_EQ(tf.incidentCount(), 145);
  // The haze (0.004 everywhere) is the Lambertian part; reflection has none.
  EXPECT_NEAR(b.lamb_tf, kPi * 0.004, 1e-5);
  EXPECT_NEAR(b.lamb_tb, kPi * 0.004, 1e-5);
  EXPECT_EQ(b.lamb_rf, 0.0);
  // At normal incidence: 78% through, 8% mirrored, as written.
  const Dir normal{0, 0, 1};
  EXPECT_NEAR(b.specularHemispherical(normal, true), 0.78, 1e-4);
  EXPECT_NEAR(b.specularHemispherical(normal, false), 0.08, 1e-4);
  const double ohm0 = tf.incidentSolidAngle(0);
  EXPECT_NEAR(b.evaluate(normal, {0, 0, -1}), 0.004 + 0.78 / ohm0, 1e-3 * (0.78 / ohm0));
  EXPECT_NEAR(b.evaluate(normal, unit(0.5, 0, -1)), 0.004, 1e-6);  // off the through patch: the haze
  EXPECT_NEAR(b.minSolidAngle(normal, {0, 0, -1}), ohm0, 1e-12);
  double lo = 0, hi = 0;
  b.solidAngleRange(unit(0.8, 0.1, 0.2), lo, hi);
  EXPECT_GT(lo, 0);
  EXPECT_LE(lo, hi);
  // Light from the back sees the "Transmission Front" data.
  EXPECT_NEAR(b.specularHemispherical({0, 0, -1}, true), 0.78, 1e-4);
}

TEST(BsdfFile, SamplingFollowsTheCumulativeDistribution) {
  const Bsdf b = readBsdfFile(testFile("diffusing.xml"));
  ASSERT_TRUE(b.tf);
  const Dir in = unit(0.3, -0.2, 0.9);
  const auto& m = dynamic_cast<const KlemsMatrix&>(*b.tf);
  const auto c = m.cumulative(in);
  ASSERT_GT(c.total, 0);
  const int i = m.incidentIndex(in);
  // The share of samples per outgoing patch is its value times its solid angle.
  std::vector<int> hits(static_cast<std::size_t>(m.outgoingCount()), 0);
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    Dir d;
    ASSERT_TRUE(m.sample(c, (k + 0.5) / n, 0.5, 0.5, d));
    ASSERT_LT(d[2], 0);
    ++hits[static_cast<std::size_t>(m.outgoingIndex(d))];
  }
  for (int o = 0; o < m.outgoingCount(); ++o) {
    const double expected = n * m.raw(o, i) * m.outgoingSolidAngle(o) / c.total;
    EXPECT_NEAR(hits[static_cast<std::size_t>(o)], expected, 1.5) << "patch " << o;
  }
}

TEST(BsdfFile, RowsAndOneSidedTransmission) {
  const Bsdf b = readBsdfFile(testFile("quarter_rows.xml"));
  // "Transmission Front" is Radiance's back; the front reuses it.
  EXPECT_TRUE(b.tb);
  EXPECT_FALSE(b.tf);
  EXPECT_EQ(b.lamb_tf, b.lamb_tb);
  EXPECT_NEAR(b.lamb_tb, 0.1, 1e-4);
  EXPECT_TRUE(b.rf);
  // Rows: each line an incident patch. The file's lobe peaks straight through.
  const Dir in = unit(0.2, 0.4, -0.8);
  const Dir through{-in[0], -in[1], -in[2]};
  EXPECT_GT(b.evaluate(in, through), b.evaluate(in, unit(0.9, 0, 0.3)));
  // Reciprocity: the front's transmission from the back's data.
  EXPECT_NEAR(b.evaluate(through, in), b.evaluate(in, through), 1e-3 * b.evaluate(in, through));
}

TEST(BsdfFile, AFileDefinedBasisActsAsTheStandardOne) {
  std::string blocks;
  const auto& q = standardBases()[2];
  for (std::size_t k = 0; k + 1 < q.rings.size(); ++k)
    blocks += "<AngleBasisBlock><Theta>0</Theta><nPhis>" + std::to_string(q.rings[k].nphis) +
              "</nPhis><ThetaBounds><LowerTheta>" + std::to_string(q.rings[k].theta_min) +
              "</LowerTheta><UpperTheta>" + std::to_string(q.rings[k + 1].theta_min) +
              "</UpperTheta></ThetaBounds></AngleBasisBlock>";
  const std::string def = "<AngleBasis><AngleBasisName>mine</AngleBasisName>" + blocks + "</AngleBasis>";
  const Bsdf mine = readBsdf(quarterFile("Reflection Back", 0.05, 41 * 41, "mine", def, true), "mine.xml");
  const Bsdf standard = readBsdf(quarterFile("Reflection Back", 0.05, 41 * 41, q.name, "", true), "std.xml");
  ASSERT_TRUE(mine.rf && standard.rf);
  EXPECT_EQ(dynamic_cast<const KlemsMatrix&>(*mine.rf).incidentCount(), 41);
  EXPECT_NEAR(mine.lamb_rf, kPi * 0.05, 1e-4);
  for (const Dir& in : {unit(0, 0, 1), unit(0.4, 0.3, 0.5), unit(-0.9, 0.1, 0.2)})
    for (const Dir& out : {unit(0, 0.1, 1), unit(-0.4, 0.3, 0.5), unit(0.7, -0.6, 0.2)})
      EXPECT_EQ(mine.evaluate(in, out), standard.evaluate(in, out));
  // Everything equal is all Lambertian: the matrix drops out.
  const Bsdf flat = readBsdf(quarterFile("Reflection Back", 0.5, 41 * 41), "flat.xml");
  EXPECT_NEAR(flat.lamb_rf, kPi * 0.5, 1e-3);
  EXPECT_FALSE(flat.rf);
}

void expectRefused(const std::string& xml, const std::string& words) {
  try {
    (void)readBsdf(xml, "bad.xml");
    ADD_FAILURE() << "accepted: " << words;
  } catch (const rad::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.xml"), std::string::npos) << e.what();
  }
}

TEST(BsdfFile, BadInputIsRefusedWithTheReason) {
  expectRefused("void plastic p 0 0 5 1 1 1 0 0\n", "not a BSDF XML file");
  expectRefused("<WindowElement><Optical><Layer>", "not a BSDF XML file");
  expectRefused("<?xml version='1.0'?><Foo/>", "WindowElement");
  expectRefused("<WindowElement><FileType>Other</FileType></WindowElement>", "FileType");
  expectRefused("<WindowElement><Optical/></WindowElement>", "no optical layers");
  expectRefused(quarterFile("Reflection Back", 0.1, 41 * 41 - 3), "ScatteringData has 1678 values");
  expectRefused(quarterFile("Reflection Back", 0.1, 145 * 145), "more than the 1681 values");
  expectRefused(quarterFile("Reflection Back", 0.1, 41 * 41, "LBNL/Klems Eighth"), "undefined ColumnAngleBasis");
  expectRefused(quarterFile("Sideways", 0.1, 41 * 41), "unknown WavelengthDataDirection");
  expectRefused(quarterFile("Reflection Back", 0.1, 3), "too short for its bases (41 x 41 values)");
  std::string tree = quarterFile("Reflection Back", 0.1, 41 * 41);
  tree.replace(tree.find("Columns"), 7, "TensorTree3");
  expectRefused(tree, "tensor tree");
  std::string text = quarterFile("Reflection Back", 0.1, 41 * 41);
  text.replace(text.find("0.100000,"), 9, "0.1 zero,");
  expectRefused(text, "not a number");
}

TEST(BsdfFile, ParseErrorsGiveTheLine) {
  try {
    (void)readBsdf("<WindowElement>\n<Optical>\n<Layer>\n</Optical>\n", "lines.xml");
    FAIL();
  } catch (const rad::FormatError& e) {
    ASSERT_TRUE(e.location());
    EXPECT_GE(e.location()->line, 3);
  }
}

TEST(BsdfFile, AMissingFileIsAnIoError) {
  EXPECT_THROW((void)readBsdfFile(testFile("no_such_file.xml")), rad::IoError);
}

TEST(BsdfFile, NegativeValuesReadAsZero) {
  const Bsdf b = readBsdf(quarterFile("Reflection Back", -0.5, 41 * 41), "neg.xml");
  EXPECT_FALSE(b.rf);
  EXPECT_EQ(b.lamb_rf, 0.0);
  EXPECT_EQ(b.evaluate({0, 0, 1}, {0, 0, 1}), 0.0);
}

}  // namespace
}  // namespace bsdf
