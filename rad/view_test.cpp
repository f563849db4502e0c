// Views: setup errors, rays of every view type against real Radiance
// (vwrays), resolution fitting and VIEW= lines against real rpict, view files.
#include "rad/view.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

#include "rad/error.h"
#include "rad/test_support.h"

namespace rad {
namespace {

View viewFrom(const std::string& options) {
  View v;
  EXPECT_GT(scanViewOptions(v, options), 0) << options;
  return v;
}

std::string setupError(const std::string& options) {
  try {
    setupView(viewFrom(options));
  } catch (const FormatError& e) {
    return e.what();
  }
  return "";
}

// Rays printed by Radiance's own viewray, through
//   vwrays -i -fd -x 1000 -y 1000 -pa 0 -pj 0 <view>
// fed "x*1000-0.5 y*1000-0.5" (vwrays adds the half pixel back). vwrays writes
// the direction times the aft distance when there is an aft plane, and zeros
// for a position outside a fisheye's circle.
struct RayReference {
  const char* view;
  double x, y;
  double origin[3];
  double direction[3];
};

const std::map<std::string, std::string> kReferenceViews = {
    {"v", "-vtv -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 60 -vv 40 -vo 0.5 -va 10 -vs 0.1 -vl -0.05"},
    {"l", "-vtl -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 4 -vv 3 -vo 0.5 -va 10 -vs 0.1 -vl -0.05"},
    {"c", "-vtc -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 270 -vv 60 -vo 0.5 -va 10 -vs 0.1 -vl -0.05"},
    {"h", "-vth -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 180 -vv 150 -vo 0.5 -va 10"},
    {"a", "-vta -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 180 -vv 180 -vo 0.5 -va 10"},
    {"a360", "-vta -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 360 -vv 360"},
    {"s", "-vts -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 200 -vv 180 -vo 0.5 -va 10"},
};

const RayReference kRays[] = {
    // v: vwrays -i -fd -x 1000 -y 1000 -pa 0 -pj 0 -vtv -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 60 -vv 40 -vo 0.5 -va 10 -vs 0.1 -vl -0.05
    {"v", 0.5, 0.5, {1.4631790793417649, 2.1670398172340923, 2.894040766893919}, {8.8004025074935353, 3.1737565274477526, -2.0132254290155358}},
    {"v", 0.10000000000000001, 0.20000000000000001, {1.342701946668323, 2.3650001406445322, 2.7865559120528087}, {6.5113369866981357, 6.9350026722461147, -4.0554376709966373}},
    {"v", 0.90000000000000002, 0.75, {1.5807899492194442, 1.9676463624257707, 2.9836114792615112}, {11.035009035169441, -0.61471911391035661, -0.31138189403128474}},
    {"v", 0, 0, {1.305417006510555, 2.4109073930024385, 2.7148993421587351}, {5.8029231237005465, 7.8072404670463351, -5.416912498984038}},
    {"v", 1, 1, {1.6209411521729753, 1.9231722414657459, 3.0731821916291033}, {11.797881891286529, -1.459727412150829, 1.3904616409529664}},
    {"v", 0.29999999999999999, 0.94999999999999996, {1.4373356665541994, 2.2832175557138901, 3.0552680491555853}, {8.309377664529789, 5.38113355856391, 1.0500929339561158}},
    {"v", 0.02, 0.5, {1.3392436122631277, 2.4149107513913668, 2.894040766893919}, {6.4456286329994263, 7.8833042764359726, -2.0132254290155358}},
    // l: vwrays -i -fd -x 1000 -y 1000 -pa 0 -pj 0 -vtl -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 4 -vv 3 -vo 0.5 -va 10 -vs 0.1 -vl -0.05
    {"l", 0.5, 0.5, {1.5954859144340505, 1.8505293617170673, 2.7642988035627827}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    {"l", 0.10000000000000001, 0.20000000000000001, {0.73819430006164921, 3.2107379365306987, 1.8783621687348553}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    {"l", 0.90000000000000002, 0.75, {2.4291525518777068, 0.47850829843906356, 3.5025793325860559}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    {"l", 0, 0, {0.4648089541466871, 3.5212588590731757, 1.2877377455162367}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    {"l", 1, 1, {2.7261628747214139, 0.17979986436095907, 4.2408598616093292}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    {"l", 0.29999999999999999, 0.94999999999999996, {1.4503398303927868, 2.6723835106963514, 4.0932037558046739}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    {"l", 0.02, 0.5, {0.7368358110741311, 3.5678295684369057, 2.7642988035627827}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    // c: vwrays -i -fd -x 1000 -y 1000 -pa 0 -pj 0 -vtc -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 270 -vv 60 -vo 0.5 -va 10 -vs 0.1 -vl -0.05
    {"c", 0.5, 0.5, {1.4892124838077159, 1.9908178372646761, 2.8931348190123609}, {9.2950371923465998, -0.1744610919711542, -2.0304384387651409}},
    {"c", 0.10000000000000001, 0.20000000000000001, {0.81618620373852624, 2.4602276694079364, 2.7873116976685886}, {-3.4924621289680022, 8.7443257187507921, -4.041077744296822}},
    {"c", 0.90000000000000002, 0.75, {0.86501399554528646, 1.5372222902515957, 3.175923003881548}, {-2.5647340846395572, -8.7927764852196812, 3.3425370737494102}},
    {"c", 0, 0, {0.60128723330043399, 2.3323003718702422, 2.7146266903527771}, {-7.5755425672917545, 6.313707065534599, -5.4220928832972346}},
    {"c", 1, 1, {0.69133867506125446, 1.6729235861243641, 3.3394837344753237}, {-5.8645651738361648, -6.2144518636370831, 6.4501909550311458}},
    {"c", 0.29999999999999999, 0.94999999999999996, {1.3271014204645986, 2.4173391148714813, 3.1488826963137884}, {6.214926988827373, 7.9294431825581428, 2.8287712299619829}},
    {"c", 0.02, 0.5, {0.68119954176434749, 2.3861538259013035, 2.9907900106483698}, {-6.0572087064773985, 7.336922692124765, -0.17498979768097478}},
    // h: vwrays -i -fd -x 1000 -y 1000 -pa 0 -pj 0 -vth -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 180 -vv 150 -vo 0.5 -va 10
    {"h", 0.5, 0.5, {1.440225453162812, 2.220112726581406, 2.9119549093674375}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    {"h", 0.10000000000000001, 0.20000000000000001, {0.84383784992855482, 2.3691325204642353, 2.7010776602179352}, {-2.9670808513574585, 7.0135178888204734, -5.6795244558592337}},
    {"h", 0.90000000000000002, 0.75, {1.3736456843932725, 1.7396092466966784, 3.2063626858916399}, {7.0992680034721785, -4.947424312763113, 3.9208910319411583}},
    {"h", 0, 0, {0, 0, 0}, {0, 0, 0}},
    {"h", 1, 1, {0, 0, 0}, {0, 0, 0}},
    {"h", 0.29999999999999999, 0.94999999999999996, {1.1068037534075807, 2.2770086744537692, 3.4023172287330214}, {2.0292713147440335, 5.2631648146216179, 7.6440273459274088}},
    {"h", 0.02, 0.5, {0.90860060104560758, 2.4909566151227533, 2.9753473746228827}, {-1.7365885801334571, 9.3281756873323136, -0.46839988216523193}},
    // a: vwrays -i -fd -x 1000 -y 1000 -pa 0 -pj 0 -vta -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 180 -vv 180 -vo 0.5 -va 10
    {"a", 0.5, 0.5, {1.440225453162812, 2.220112726581406, 2.9119549093674375}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    {"a", 0.10000000000000001, 0.20000000000000001, {0.77386460794252732, 2.3341458994712219, 2.7046877883906908}, {-4.2965724490919808, 6.3487720899532123, -5.6109320205768753}},
    {"a", 0.90000000000000002, 0.75, {1.2695306447160828, 1.6625922886525148, 3.2520104519304405}, {5.121082249605573, -6.4107465156022192, 4.7881985866783694}},
    {"a", 0, 0, {0.56323749840813764, 2.0961441036621564, 2.7764047662980738}, {-8.2984875302453851, 1.8267379695809707, -4.2483094403365973}},
    {"a", 1, 1, {0.90347350466101128, 1.6372113978724181, 3.3302530330880966}, {-1.8340034114407862, -6.8929834404240573, 6.2748076286738312}},
    {"a", 0.29999999999999999, 0.94999999999999996, {0.99160314986548093, 2.2227758972090714, 3.4475493185454669}, {-0.15954015255586226, 4.2327420469723531, 8.5034370523638714}},
    {"a", 0.02, 0.5, {0.80447642410138676, 2.4601521140825278, 2.9944716030171761}, {-3.714947942073652, 8.7428901675680244, -0.10503954267365766}},
    // a360: vwrays -i -fd -x 1000 -y 1000 -pa 0 -pj 0 -vta -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 360 -vv 360
    {"a360", 0.5, 0.5, {1, 2, 3}, {0.88045090632562384, 0.44022545316281192, -0.17609018126512477}},
    {"a360", 0.10000000000000001, 0.20000000000000001, {1, 2, 3}, {-0.88045090632562384, -0.44022545316281192, 0.17609018126512477}},
    {"a360", 0.90000000000000002, 0.75, {1, 2, 3}, {-0.78472122934652766, -0.56006314824781744, 0.26559718030810814}},
    {"a360", 0, 0, {0, 0, 0}, {0, 0, 0}},
    {"a360", 1, 1, {0, 0, 0}, {0, 0, 0}},
    {"a360", 0.29999999999999999, 0.94999999999999996, {1, 2, 3}, {-0.88124824201778695, -0.41907142857587348, 0.21858790838455944}},
    {"a360", 0.02, 0.5, {1, 2, 3}, {-0.92955901396923635, -0.32465269193979623, 0.17470165759026152}},
    // s: vwrays -i -fd -x 1000 -y 1000 -pa 0 -pj 0 -vts -vp 1 2 3 -vd 1 0.5 -0.2 -vu 0 0 1 -vh 200 -vv 180 -vo 0.5 -va 10
    {"s", 0.5, 0.5, {1.440225453162812, 2.220112726581406, 2.9119549093674375}, {8.3642836100934268, 4.1821418050467134, -1.6728567220186852}},
    {"s", 0.10000000000000001, 0.20000000000000001, {0.71824960628011159, 2.3289122003935026, 2.7501330752760733}, {-5.3532574806778799, 6.2493318074765449, -4.747471569754607}},
    {"s", 0.90000000000000002, 0.75, {1.2015486513488529, 1.6070512344634313, 3.2344555582679697}, {3.8294243756282063, -7.4660265451948034, 4.4546556070914258}},
    {"s", 0, 0, {0.61532053678012888, 2.1972255488168932, 2.7487555105664061}, {-7.3089098011775508, 3.7472854275209682, -4.7736452992382805}},
    {"s", 1, 1, {1.0190704850420327, 1.6199699620941876, 3.3243662850691615}, {0.36233921579861916, -7.2205707202104339, 6.1629594163140684}},
    {"s", 0.29999999999999999, 0.94999999999999996, {0.95688618441331696, 2.2400555161752718, 3.4364797223919816}, {-0.81916249614697845, 4.5610548073301604, 8.2931147254476532}},
    {"s", 0.02, 0.5, {0.71950295899335326, 2.413742236311105, 3.0117801476561752}, {-5.3294437791262874, 7.8611024899109951, 0.22382280546732627}},
};

TEST(View, RaysMatchRadianceForEveryType) {
  for (const RayReference& r : kRays) {
    SCOPED_TRACE(std::string(r.view) + " at " + std::to_string(r.x) + "," + std::to_string(r.y));
    ViewFrame frame = setupView(viewFrom(kReferenceViews.at(r.view)));
    std::optional<ViewRay> ray = viewRay(frame, r.x, r.y);
    bool outside = r.direction[0] == 0 && r.direction[1] == 0 && r.direction[2] == 0;
    ASSERT_EQ(ray.has_value(), !outside);
    if (outside) continue;
    EXPECT_NEAR(ray->direction_unit.norm(), 1.0, 1e-12);
    double scale = ray->max_distance_world > 0 ? ray->max_distance_world : 1.0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ray->origin_world[k], r.origin[k], 1e-12);
      EXPECT_NEAR(ray->direction_unit[k] * scale, r.direction[k], 1e-12);
    }
  }
}

TEST(View, CentreRayIsTheViewDirection) {
  for (const char* type : {"v", "l", "c", "h", "a", "s"}) {
    ViewFrame f = setupView(viewFrom(std::string("-vt") + type + " -vd 0 3 0 -vp 1 1 1"));
    std::optional<ViewRay> ray = viewRay(f, 0.5, 0.5);
    ASSERT_TRUE(ray) << type;
    EXPECT_NEAR((ray->direction_unit - Vec3(0, 1, 0)).norm(), 0.0, 1e-15) << type;
    EXPECT_NEAR(f.focal_distance, 3.0, 1e-15);
    EXPECT_EQ(ray->max_distance_world, 0.0);
  }
}

TEST(View, SetupErrorsAreRadiances) {
  EXPECT_EQ(setupError("-vh 200"), "illegal horizontal view size");
  EXPECT_EQ(setupError("-vh 180"), "illegal horizontal view size");
  EXPECT_EQ(setupError("-vv 0"), "illegal vertical view size");
  EXPECT_EQ(setupError("-vtc -vv 180"), "illegal vertical view size");
  EXPECT_EQ(setupError("-vtc -vh 361"), "illegal horizontal view size");
  EXPECT_EQ(setupError("-vtc -vh 360"), "");
  EXPECT_EQ(setupError("-vth -vh 181"), "illegal horizontal view size");
  EXPECT_EQ(setupError("-vta -vv 360.5"), "illegal vertical view size");
  EXPECT_EQ(setupError("-vts -vh 360"), "illegal horizontal view size");
  EXPECT_EQ(setupError("-vtl -vh 1000 -vv 0.5"), "");
  EXPECT_EQ(setupError("-vtq"), "unknown view type");
  EXPECT_EQ(setupError("-vd 0 0 0"), "zero view direction");
  EXPECT_EQ(setupError("-vu 0 0 0"), "zero view up vector");
  EXPECT_EQ(setupError("-vd 0 0 2"), "view up parallel to view direction");
  EXPECT_EQ(setupError("-vo -1"), "illegal fore/aft clipping plane");
  EXPECT_EQ(setupError("-vo 2 -va 1"), "illegal fore/aft clipping plane");
  EXPECT_EQ(setupError("-vo 2 -va 0"), "");
}

TEST(View, ResolutionFittingAsRpict) {
  // rpict -vf library.vf -x 256 -y 220 gives 256x211 (checked with real rpict,
  // as are the other cases: cornell 220x220; -pa 0.7 gives 187x220; -pa 0
  // keeps 256x220 and writes PIXASPECT=0.959467).
  ViewFrame lib = setupView(viewFrom("-vtv -vp 10.8 1.2 1.65 -vd -.75 .62 -.2 -vu 0 0 1 -vh 70 -vv 60"));
  FittedResolution r = fitResolution(lib.aspect(), 1.0, 256, 220);
  EXPECT_EQ(r.x_pixels, 256);
  EXPECT_EQ(r.y_pixels, 211);
  r = fitResolution(lib.aspect(), 0.7, 256, 220);
  EXPECT_EQ(r.x_pixels, 187);
  EXPECT_EQ(r.y_pixels, 220);
  r = fitResolution(lib.aspect(), 0.0, 256, 220);
  EXPECT_EQ(r.x_pixels, 256);
  EXPECT_EQ(r.y_pixels, 220);
  char buf[32];
  std::snprintf(buf, sizeof buf, "PIXASPECT=%f", r.pixel_aspect);
  EXPECT_STREQ(buf, "PIXASPECT=0.959467");
  // The spec's example: 45x45 degrees at -x 64 -y 48 gives 48x48.
  r = fitResolution(setupView(View{}).aspect(), 1.0, 64, 48);
  EXPECT_EQ(r.x_pixels, 48);
  EXPECT_EQ(r.y_pixels, 48);
}

TEST(View, ViewLineAsRpictWritesIt) {
  // Lines copied from the headers real rpict wrote for these views.
  EXPECT_EQ(formatViewLine(View{}),
            "VIEW= -vtv -vp 0 0 0 -vd 0 1 0 -vu 0 0 1 -vh 45 -vv 45 -vo 0 -va 0 -vs 0 -vl 0");
  EXPECT_EQ(formatViewLine(viewFrom("-vu 0 0 2 -vd 0 2.5 0.1 -vp 1e-9 123456789 -0 -vh 33.333333")),
            "VIEW= -vtv -vp 1e-09 1.234568e+08 -0 -vd 0 2.5 0.1 -vu 0 0 1 -vh 33.333 -vv 45 "
            "-vo 0 -va 0 -vs 0 -vl 0");
  EXPECT_EQ(formatViewLine(viewFrom("-vth -vh 180 -vv 180 -vu 0 0 -3 -vs 0.25 -vl -1e-3 -vo 0.1 "
                                    "-va 12345.678 -vp 1.23456789 -2.5e-7 3")),
            "VIEW= -vth -vp 1.234568 -2.5e-07 3 -vd 0 1 0 -vu 0 0 -1 -vh 180 -vv 180 -vo 0.1 "
            "-va 12346 -vs 0.25 -vl -0.001");
}

TEST(View, OptionWordsAsGetviewopt) {
  View v;
  EXPECT_EQ(applyViewOption(v, {"-vp", "1", "2", "3", "x"}), 4);
  EXPECT_EQ(v.origin_world, Vec3(1, 2, 3));
  EXPECT_EQ(applyViewOption(v, {"-vp", "1", "2"}), 0);
  EXPECT_EQ(applyViewOption(v, {"-vp", "1", "2", "3x"}), 0);
  EXPECT_EQ(applyViewOption(v, {"-vpx", "1", "2", "3"}), 0);
  EXPECT_EQ(applyViewOption(v, {"-vta"}), 1);
  EXPECT_EQ(v.type, 'a');
  EXPECT_EQ(applyViewOption(v, {"-vt"}), 0);
  EXPECT_EQ(applyViewOption(v, {"-vtab"}), 0);
  EXPECT_EQ(applyViewOption(v, {"-vh", ".5"}), 2);
  EXPECT_EQ(v.horizontal_deg, 0.5);
  EXPECT_EQ(applyViewOption(v, {"-vh", "."}), 0);
  EXPECT_EQ(applyViewOption(v, {"-vf", "x"}), 0);
  EXPECT_EQ(applyViewOption(v, {"-x", "1"}), 0);
}

TEST(View, ScanSkipsWhatIsNotAViewOption) {
  View v;
  // Non-view options and malformed view options are skipped word by word; the
  // "-vp 1 2" (too few numbers) does not swallow "-vh 10".
  EXPECT_EQ(scanViewOptions(v, "rpict -x 512 -vp 1 2 -vh 10 -av .1 .1 .1 -vtl -vs 0.5\r\n"), 3);
  EXPECT_EQ(v.origin_world, Vec3(0, 0, 0));
  EXPECT_EQ(v.horizontal_deg, 10);
  EXPECT_EQ(v.type, 'l');
  EXPECT_EQ(v.shift_widths, 0.5);
  // -vd replaces the direction and thereby the focal distance.
  EXPECT_EQ(scanViewOptions(v, "VIEW= -vd 0 0 -4"), 1);
  EXPECT_EQ(v.direction_world, Vec3(0, 0, -4));
  EXPECT_EQ(scanViewOptions(v, "   "), 0);
}

TEST(View, ViewLinesAsIsview) {
  EXPECT_TRUE(isViewLine("VIEW= -vtv"));
  EXPECT_TRUE(isViewLine("rview -vtv -vp 0 0 0"));
  EXPECT_TRUE(isViewLine("/usr/local/bin/rpict -vf x"));
  EXPECT_TRUE(isViewLine("rpiece -x 4"));
  EXPECT_TRUE(isViewLine("rvu -vtv"));
  EXPECT_TRUE(isViewLine("pinterp -vf a"));
  EXPECT_TRUE(isViewLine("rpictxyz -vh 3"));  // a prefix is enough
  EXPECT_FALSE(isViewLine(" rpict -vh 3"));   // the first word starts at column 0
  EXPECT_FALSE(isViewLine("pfilt -x 3"));
  EXPECT_FALSE(isViewLine("capict -vh 3"));
  EXPECT_TRUE(isViewLine("capict -vh 3", "capict"));
  EXPECT_TRUE(isViewLine("/opt/capict -vh 3", "capict"));
}

TEST(View, SharedViewFiles) {
  RAD_REQUIRE_SHARED("scenes/library/library.vf");
  // The VIEW= lines real rpict wrote for each: rpict -vf NAME.vf -x 256 -y 220.
  const std::map<std::string, std::string> expected = {
      {"cornell", "VIEW= -vtv -vp 0.278 -0.8 0.274 -vd 0 1 0 -vu 0 0 1 -vh 39 -vv 39 -vo 0 -va 0 "
                  "-vs 0 -vl 0"},
      {"corridor", "VIEW= -vtv -vp 0.25 0.6 1.6 -vd -0.05 1 -0.08 -vu 0 0 1 -vh 60 -vv 60 -vo 0 "
                   "-va 0 -vs 0 -vl 0"},
      {"library", "VIEW= -vtv -vp 10.8 1.2 1.65 -vd -0.75 0.62 -0.2 -vu 0 0 1 -vh 70 -vv 60 -vo 0 "
                  "-va 0 -vs 0 -vl 0"},
  };
  const std::map<std::string, std::pair<int, int>> sizes = {
      {"cornell", {220, 220}}, {"corridor", {220, 220}}, {"library", {256, 211}}};
  for (const auto& [name, line] : expected) {
    View v;
    applyViewFile(v, (testing::sharedDir() / "scenes" / name / (name + ".vf")).string());
    EXPECT_EQ(formatViewLine(v), line) << name;
    FittedResolution r = fitResolution(setupView(v).aspect(), 1.0, 256, 220);
    EXPECT_EQ(r.x_pixels, sizes.at(name).first) << name;
    EXPECT_EQ(r.y_pixels, sizes.at(name).second) << name;
  }
}

TEST(View, PictureAsViewFile) {
  RAD_REQUIRE_SHARED("reference/corridor_rpict512.hdr");
  // A picture real rpict wrote works as a -vf file and gives back its VIEW= line.
  for (const char* name : {"cornell_rpict512.hdr", "corridor_rpict512.hdr"}) {
    View v;
    std::filesystem::path path = testing::sharedDir() / "reference" / name;
    applyViewFile(v, path.string());
    std::ifstream in(path, std::ios::binary);
    std::string line, view_line;
    while (std::getline(in, line) && !line.empty())
      if (line.starts_with("VIEW=")) view_line = line;
    EXPECT_EQ(formatViewLine(v), view_line) << name;
  }
}

class ViewFileTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& bytes) {
    std::filesystem::path p = std::filesystem::temp_directory_path() /
                              ("rad_view_test_" + std::to_string(::getpid()) + "_" + name);
    std::ofstream(p, std::ios::binary) << bytes;
    files_.push_back(p);
    return p;
  }
  void TearDown() override {
    for (const auto& p : files_) std::filesystem::remove(p);
  }
  std::vector<std::filesystem::path> files_;
};

TEST_F(ViewFileTest, PictureHeaderLinesApplyInOrder) {
  // A picture: the rpict line then the later VIEW= line; binary data after the
  // empty line is never read as a view.
  auto p = write("pic.hdr",
                 "#?RADIANCE\noconv x.rad\nrpict -vh 20 -vv 30 -vp 1 1 1 -x 64\n"
                 "VIEW= -vtv -vp 2 2 2 -vd 0 1 0\nFORMAT=32-bit_rle_rgbe\n\n"
                 "-Y 4 +X 4\nVIEW= -vh 99\n");
  View v;
  v.lift_heights = 0.25;  // options before -vf stay unless the file sets them
  applyViewFile(v, p.string());
  EXPECT_EQ(v.origin_world, Vec3(2, 2, 2));
  EXPECT_EQ(v.horizontal_deg, 20);
  EXPECT_EQ(v.vertical_deg, 30);
  EXPECT_EQ(v.lift_heights, 0.25);
}

TEST_F(ViewFileTest, CarriageReturnsAndNoFinalNewline) {
  View v;
  applyViewFile(v, write("crlf.vf", "rview -vta -vh 180\r\nrvu -vv 90").string());
  EXPECT_EQ(v.type, 'a');
  EXPECT_EQ(v.horizontal_deg, 180);
  EXPECT_EQ(v.vertical_deg, 90);
}

TEST_F(ViewFileTest, OwnProgramLinesCount) {
  auto p = write("own.vf", "capict -vh 12\n");
  View v;
  EXPECT_THROW(applyViewFile(v, p.string()), FormatError);
  applyViewFile(v, p.string(), "capict");
  EXPECT_EQ(v.horizontal_deg, 12);
}

TEST_F(ViewFileTest, Errors) {
  View v;
  try {
    applyViewFile(v, write("none.vf", "pfilt -x 3\n").string());
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()).find("bad view file \""), 0u);
  }
  EXPECT_THROW(applyViewFile(v, write("empty.vf", "").string()), FormatError);
  EXPECT_THROW(applyViewFile(v, write("short.vf", "rview -vp 1 2\n").string()), FormatError);
  EXPECT_THROW(applyViewFile(v, write("binary.vf", "\x01rview -vh 3\n").string()), FormatError);
  try {
    applyViewFile(v, "/nonexistent/x.vf");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "cannot open view file \"/nonexistent/x.vf\"");
  }
  EXPECT_EQ(v, View{});
}

}  // namespace
}  // namespace rad
