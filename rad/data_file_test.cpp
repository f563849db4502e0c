#include "rad/data_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "rad/error.h"
#include "rad/reference_test_support.h"

namespace rad {
namespace {

using rad::testing::readReferenceRows;
using rad::testing::readReferenceText;

std::string errorOf(const std::string& text) {
  return rad::testing::formatErrorOf([](std::string_view t, const std::string& n) { return readDataFile(t, n); }, text, "f.dat");
}

TEST(DataFile, ReadsEvenAndExplicitAxes) {
  const DataSet d = readDataFile(
      "# comment\n2\n 3 1 2   # decreasing\n0 0 3  -1 0.5 4\n1 2 3\n4 5 6#tail\n", "f.dat");
  ASSERT_EQ(d.dimensions(), 2);
  EXPECT_EQ(d.channels, 1);
  EXPECT_EQ(d.axes[0].origin, 3.f);
  EXPECT_EQ(d.axes[0].extent, -2.f);
  EXPECT_EQ(d.axes[0].count, 2);
  EXPECT_TRUE(d.axes[0].points.empty());
  EXPECT_EQ(d.axes[1].origin, -1.f);
  EXPECT_EQ(d.axes[1].extent, 5.f);
  EXPECT_EQ(d.axes[1].points, (std::vector<float>{-1.f, 0.5f, 4.f}));
  EXPECT_EQ(d.values, (std::vector<float>{1, 2, 3, 4, 5, 6}));
}

TEST(DataFile, ExplicitCoordinatesWheneverTheEndsAreEqual) {
  // Not only "0 0 m": any begin equal to its end announces the coordinates.
  const DataSet d = readDataFile("1  2.5 2.5 3  1 2 4  10 20 30\n", "f.dat");
  EXPECT_EQ(d.axes[0].points, (std::vector<float>{1.f, 2.f, 4.f}));
  EXPECT_DOUBLE_EQ(dataValue(d, std::vector<double>{3.0}), 25.0);
}

TEST(DataFile, AnythingAfterTheValuesIsIgnored) {
  const DataSet d = readDataFile("1 0 1 2  5 7  and then some words 1 2\n", "f.dat");
  EXPECT_EQ(d.values, (std::vector<float>{5, 7}));
}

TEST(DataFile, DecreasingCoordinatesMayRepeatIncreasingMayNot) {
  // Radiance's test compares each step with the next: equal steps pass only
  // where both comparisons are false, i.e. in a decreasing list.
  EXPECT_NO_THROW(readDataFile("1 0 0 4  3 2 2 1  1 2 3 4", "f.dat"));
  EXPECT_EQ(errorOf("1 0 0 4  1 2 2 3  1 2 3 4"),
            "f.dat:1: the coordinates of dimension 1 neither increase nor decrease (at coordinate 2)");
  EXPECT_EQ(errorOf("1 0 0 3\n1\n3\n2\n 1 2 3"),
            "f.dat:4: the coordinates of dimension 1 neither increase nor decrease (at coordinate 2)");
}

TEST(DataFile, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(errorOf("0\n"), "f.dat:1: bad number of dimensions 0 (1 to 6)");
  EXPECT_EQ(errorOf("\n\n7\n"), "f.dat:3: bad number of dimensions 7 (1 to 6)");
  EXPECT_EQ(errorOf("1.0\n"), "f.dat:1: expected the number of dimensions (an integer), found '1.0'");
  EXPECT_EQ(errorOf(""), "f.dat:1: unexpected end of file: expected the number of dimensions");
  EXPECT_EQ(errorOf("1\n0 1 1\n"), "f.dat:2: dimension 1 has 1 points (at least 2 are needed)");
  EXPECT_EQ(errorOf("2\n0 1 2\n0 x 2\n"), "f.dat:3: expected the end of dimension 2 (a number), found 'x'");
  EXPECT_EQ(errorOf("1\n0 1 3\n1 2\n"), "f.dat:4: unexpected end of file: expected value 3 of 3");
  EXPECT_EQ(errorOf("1\n0 1 30\n1 2 3 4 5 6\n"), "f.dat:2: unexpected end of file: the dimensions announce 30 values");
  EXPECT_EQ(errorOf("1\n0 1 2\n1 .\n"), "f.dat:3: expected value 2 of 2 (a number), found '.'");
  EXPECT_EQ(errorOf("1\n0 1 2\n1 1e\n"), "f.dat:3: expected value 2 of 2 (a number), found '1e'");
  EXPECT_EQ(errorOf("1 0 1 99999999999 1 2"),
            "f.dat:1: the number of points of dimension 1 '99999999999' is out of range");
  EXPECT_EQ(errorOf("1 0 1 2 1 " + std::string(64, '1')), "f.dat:1: word longer than 63 characters");
}

TEST(DataFile, HugeDeclaredSizesAreRefusedBeforeAllocating) {
  // 10^12 points: over the limit before anything is read.
  EXPECT_EQ(errorOf("2\n0 1 1000000\n0 1 1000000\n1 2 3\n"), "f.dat:3: more than 268435456 values");
  // Within the limit but far more than the text can hold.
  EXPECT_EQ(errorOf("1\n0 1 100000000\n1 2 3\n"),
            "f.dat:2: unexpected end of file: the dimensions announce 100000000 values");
  EXPECT_EQ(errorOf("1\n0 0 100000000\n1 2 3\n"),
            "f.dat:2: unexpected end of file: dimension 1 announces 100000000 coordinates");
}

TEST(DataFile, NumbersAsRadianceReadsThem) {
  // Signs, a trailing or leading point, exponents; too large is infinite.
  const DataSet d = readDataFile("1 +0 -1e0 6  5. .5 +2 -3 1E1 1e999", "f.dat");
  EXPECT_EQ(d.axes[0].extent, -1.f);
  EXPECT_EQ(d.values[0], 5.f);
  EXPECT_EQ(d.values[1], 0.5f);
  EXPECT_EQ(d.values[4], 10.f);
  EXPECT_TRUE(std::isinf(d.values[5]));
}

TEST(DataFile, InterpolatesAndExtrapolatesAsRadiance) {
  const DataSet d = readDataFile("1 0 2 3  1 3 2", "f.dat");  // points at 0, 1, 2
  const auto at = [&](double x) { return dataValue(d, std::vector<double>{x}); };
  EXPECT_DOUBLE_EQ(at(0.5), 2.0);
  EXPECT_DOUBLE_EQ(at(1.5), 2.5);
  EXPECT_DOUBLE_EQ(at(2.5), 1.5);   // linear within one division past the end
  EXPECT_DOUBLE_EQ(at(-1.0), -1.0);
  // Beyond that the weights fall off as 1/distance: far away is near zero.
  EXPECT_DOUBLE_EQ(at(5.0), 3.0 / (0 - 5.0) + 2.0 * -2.0 / (0 - 5.0));
  EXPECT_NEAR(at(1e7), 0.0, 1e-6);
}

TEST(DataFile, NegligibleWeightsAreSkipped) {
  // Radiance drops a corner whose weight is within 1e-6 of zero, so a point a
  // hair past a grid line ignores the far side entirely.
  const DataSet d = readDataFile("2 0 1 2 0 1 2  1 2 1000000 4", "f.dat");
  EXPECT_NEAR(dataValue(d, std::vector<double>{1e-7, 0.0}), 1.0, 1e-6);  // not 1.1
  EXPECT_GT(dataValue(d, std::vector<double>{1e-5, 0.0}), 10.0);
}

TEST(DataFile, QueriesNeedACoordinatePerAxis) {
  const DataSet d = readDataFile("2 0 1 2 0 1 2  1 2 3 4", "f.dat");
  EXPECT_THROW(dataValue(d, std::vector<double>{0.5}), std::invalid_argument);
  EXPECT_THROW(dataValue(d, std::vector<double>{0.5, 0.5}, 1), std::invalid_argument);
  EXPECT_THROW(dataVector(readDataFile("1 0 1 2 1 2", "f.dat"), {}), std::invalid_argument);
}

TEST(DataFile, VectorAlongTheLastAxis) {
  const DataSet d = readDataFile("2  0 1 2  0 0 3  10 20 40  1 2 3  5 6 9", "f.dat");
  const DataSet v = dataVector(d, std::vector<double>{0.25});
  ASSERT_EQ(v.dimensions(), 1);
  EXPECT_EQ(v.axes[0].points, d.axes[1].points);
  EXPECT_EQ(v.values, (std::vector<float>{2.f, 3.f, 4.5f}));
}

// The values real rtrace computed through brightdata (see testdata/radiance).
void expectRadianceValues(const std::string& data_file, const std::string& reference, int dims) {
  const DataSet d = readDataFile(readReferenceText(data_file), data_file);
  const auto rows = readReferenceRows(reference);
  ASSERT_GT(rows.size(), 400u);
  int checked = 0;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 5u);
    const double x = row[0], y = row[1];
    const std::vector<double> coords = {x, y, 0.37 * x - 0.21 * y + 0.5};
    const auto ours = static_cast<float>(dataValue(d, std::span<const double>(coords.data(), dims)));
    // rtrace's value is a float; ours rounds to the same float.
    ASSERT_EQ(ours, static_cast<float>(row[2])) << data_file << " at " << x << " " << y;
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(rows.size()));
}

TEST(DataFile, EqualsRadianceEvenIncreasing1D) { expectRadianceValues("even1.dat", "data_even1.out", 1); }
TEST(DataFile, EqualsRadianceExplicitDecreasing1D) { expectRadianceValues("points1.dat", "data_points1.out", 1); }
TEST(DataFile, EqualsRadianceMixedAxes2D) { expectRadianceValues("mixed2.dat", "data_mixed2.out", 2); }
TEST(DataFile, EqualsRadiance3D) { expectRadianceValues("grid3.dat", "data_grid3.out", 3); }

}  // namespace
}  // namespace rad
