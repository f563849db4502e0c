// tpict -pd (depth of field) against real rpict -pd (issue 18), in the
// statistical sense: tests/data/dof holds striped boards at the focus
// distance (left) and three times as far (right), and rpict's pictures of
// them with and without -pd (make_references.sh there). Each pixel is one
// lens sample, so the pictures are compared by what does not depend on the
// random numbers: each board's mean, and its stripe profile (the mean
// brightness by stripe phase over the whole board) and its contrast.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "rad/color.h"
#include "rad/maths.h"
#include "rad/picture.h"

namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 360;  // -x 360 -y 180 fitted to the view: 360 x 174
constexpr int kBins = 8;
const char* const kView = "-vp 0 0 0 -vd 0 4 0 -vh 40 -vv 20";
const char* const kRender = "-x 360 -y 180 -ab 0 -av .05 .05 .05 -ps 1 -pj 0 -dj 0";

fs::path dataDir() { return fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "dof"; }

// A board's figures: its mean brightness and its stripe profile.
struct Board {
  double mean = 0;
  std::array<double, kBins> profile{};
  double contrast() const {
    const auto [lo, hi] = std::minmax_element(profile.begin(), profile.end());
    return (*hi - *lo) / mean;
  }
};

// Columns [x0, x1) of every row, binned by the stripe phase of the column's
// centre: at the focus distance (4) the image spans 8 tan(20 deg) across,
// the near stripes' period is .1 there, and the far ones' (.3 at 12) the same
// in the picture.
Board measure(const rad::Picture& pic, int x0, int x1) {
  Board b;
  std::array<double, kBins> sum{};
  std::array<int, kBins> count{};
  const double width4 = 8 * std::tan(20 * rad::kPi / 180);
  double total = 0;
  int n = 0;
  for (int x = x0; x < x1; ++x) {
    const double xw = ((x + .5) / kWidth - .5) * width4;
    double phase = xw / .1 - std::floor(xw / .1);
    const int bin = std::min(kBins - 1, static_cast<int>(phase * kBins));
    for (int row = 0; row < pic.height; ++row) {
      const double v = rad::brightness(pic.at(x, row));
      sum[bin] += v, ++count[bin];
      total += v, ++n;
    }
  }
  b.mean = total / n;
  for (int i = 0; i < kBins; ++i) b.profile[i] = sum[i] / count[i];
  return b;
}

rad::Picture render(const std::string& options) {
  const fs::path out = fs::temp_directory_path() / ("tpict_dof_" + std::to_string(::getpid()) + ".hdr");
  const std::string command = "cd '" + dataDir().string() + "' && env -u RAYPATH '" TPICT_PATH "' " + kView + " " +
                              kRender + " " + options + " dof.rad > '" + out.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  rad::Picture pic = rad::readPictureFile(out.string());
  fs::remove(out);
  return pic;
}

// The near board's columns, and the far board's (clear of the gap between).
constexpr int kNear0 = 5, kNear1 = 165, kFar0 = 200, kFar1 = 355;

TEST(DofConformance, BoardsMatchRpict) {
  const rad::Picture rpict_pd = rad::readPictureFile((dataDir() / "dof_pd_rpict.hdr").string());
  const rad::Picture rpict_pin = rad::readPictureFile((dataDir() / "dof_rpict.hdr").string());
  const rad::Picture ours_pd = render("-pd .3");
  const rad::Picture ours_pin = render("");
  ASSERT_EQ(ours_pd.width, kWidth);
  ASSERT_EQ(rpict_pd.width, kWidth);
  ASSERT_EQ(ours_pd.height, rpict_pd.height);
  ASSERT_EQ(ours_pin.height, rpict_pin.height);
  const Board near_r = measure(rpict_pd, kNear0, kNear1), far_r = measure(rpict_pd, kFar0, kFar1);
  const Board near_o = measure(ours_pd, kNear0, kNear1), far_o = measure(ours_pd, kFar0, kFar1);
  const Board near_pin = measure(ours_pin, kNear0, kNear1), far_pin = measure(ours_pin, kFar0, kFar1);
  const Board near_rpin = measure(rpict_pin, kNear0, kNear1), far_rpin = measure(rpict_pin, kFar0, kFar1);
  std::printf("near: mean %.4f / rpict %.4f, contrast %.3f / rpict %.3f / pinhole %.3f\n", near_o.mean, near_r.mean,
              near_o.contrast(), near_r.contrast(), near_pin.contrast());
  std::printf("far:  mean %.4f / rpict %.4f, contrast %.3f / rpict %.3f / pinhole %.3f (rpict's %.3f)\n", far_o.mean,
              far_r.mean, far_o.contrast(), far_r.contrast(), far_pin.contrast(), far_rpin.contrast());
  // The pinhole pictures agree (the scene itself renders as rpict's).
  EXPECT_NEAR(near_pin.mean / near_rpin.mean, 1, .01);
  EXPECT_NEAR(far_pin.mean / far_rpin.mean, 1, .01);
  // Each board's mean: the lens moves light around, it does not make or lose it.
  EXPECT_NEAR(near_o.mean / near_r.mean, 1, .02);
  EXPECT_NEAR(far_o.mean / far_r.mean, 1, .02);
  // At the focus distance -pd is as sharp as the pinhole view, as rpict's.
  EXPECT_NEAR(near_o.contrast() / near_pin.contrast(), 1, .03);
  EXPECT_NEAR(near_o.contrast() / near_r.contrast(), 1, .03);
  // Three times as far the stripes blur to rpict's residual contrast (the
  // lens's circle there is two stripe periods across), well below the pinhole's.
  EXPECT_LT(far_o.contrast(), .5 * far_pin.contrast());
  EXPECT_NEAR(far_o.contrast(), far_r.contrast(), .05 + .1 * far_r.contrast());
  for (int i = 0; i < kBins; ++i) EXPECT_NEAR(far_o.profile[i] / far_r.profile[i], 1, .05) << "phase bin " << i;
}

}  // namespace
