// WGMDfunc on analytic cases: a floor under a distant sun, seen straight
// down (or up): plastic2's lobe when its arguments say plastic2, the mirror
// case with m_wgmdf.c's Fresnel estimate, the back's colours, shadows through
// its pure transmission coloured by an independent modifier, and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/shading/test_world.h"
#include "parser/error.h"

namespace engine {
namespace {

using namespace test_world;

const double kOmega = solidAngle(0.5);
const double kSunLight = 1e4 * kOmega;

std::string floorOf(const std::string& material, const Vec3& sun = {0, 0, 1}) {
  return kSun + sunAt(sun) + material + square("m", "floor", -10, -10, 10, 10, 0);
}

rad::Color seen(const RayEngine& e, const Vec3& from, const Vec3& dir) { return traceOnce(e, ray(from, dir)); }
rad::Color fromAbove(const RayEngine& e) { return seen(e, {0, 0, 1}, {0, 0, -1}); }
rad::Color fromBelow(const RayEngine& e) { return seen(e, {0, 0, -1}, {0, 0, 1}); }

RenderOptions directOnly(const FunctionFiles& files) {
  RenderOptions o = files.options();
  o.specular_threshold = 1;  // no rough specular rays (they could meet the sun)
  return o;
}

std::string loadError(const std::string& text, const RenderOptions& o) {
  try {
    const World w(text);
    (void)w.engine(o);
  } catch (const parser::SceneError& e) {
    return e.what();
  }
  return "no error";
}

void expectSame(const rad::Color& a, const rad::Color& b, double rel = 1e-5) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], rel * std::abs(b[i]) + 1e-9) << "channel " << i;
}

// WGMDfunc's diffuse colour is given as is: plastic2's (1 - spec) C.
TEST(Wgmd, ArgumentsThatSayPlastic2GivePlastic2) {
  const FunctionFiles files;
  files.write("w.cal", "ux = 0; uy = 1; uz = 0;\nrough = .05;\n");
  const Vec3 sun = Vec3(.1, .12, 1).normalized();
  const auto value = [&](const std::string& m) { return fromAbove(World(floorOf(m, sun)).engine(directOnly(files))); };
  expectSame(value("void WGMDfunc m 13 void .06 rough A10 void 0 0 0 void ux uy uz w.cal\n0\n10 .47 .376 .282 0 0 0 0 0 0 .2\n"),
             value("void plastic2 m 4 0 1 0 .\n0\n6 .5 .4 .3 .06 .05 .2\n"));
}

// Equal roughnesses make the W-G-M-D lobe isotropic: its closed form for a
// sun in direction l seen straight down (h = l - v, the flat floor widening
// the roughness by the sun's size), whatever the orientation vector.
TEST(Wgmd, EqualRoughnessIsTheIsotropicWardLobe) {
  const FunctionFiles files;
  const Vec3 l = Vec3(.1, .12, 1).normalized();
  const auto value = [&](const std::string& u) {
    return fromAbove(World(floorOf("void WGMDfunc m 13 void .06 .1 .1 void 0 0 0 void " + u +
                                       " .\n0\n9 .3 .3 .3 0 0 0 0 0 0\n",
                                   l))
                         .engine(directOnly(files)));
  };
  const Vec3 h = l + Vec3(0, 0, 1);
  const double a2 = .1 * .1 + kOmega / (4 * kPi);
  const double hn2 = h.z() * h.z();
  const double lobe = std::exp(-(h.dot(h) - hn2) / hn2 / a2) * h.dot(h) / (kPi * hn2 * hn2 * a2);
  const double v = 1e4 * kOmega * l.z() * (.3 / kPi + .06 * lobe);
  const rad::Color along_x = value("1 0 0");
  expectColor(along_x, v, v, v, 1e-5);
  expectSame(value("1 1 0"), along_x);
  expectSame(value("0 .3 .1"), along_x);
}

// No specular part (the number 0, or an expression that is 0 where it is
// seen) leaves the diffuse reflection exactly: C cos / pi towards the sun.
TEST(Wgmd, ZeroSpecularGivesTheDiffusePartExactly) {
  const FunctionFiles files;
  files.write("w.cal", "none = 0;\n");
  const Vec3 l = Vec3(-.2, .3, 1).normalized();
  const double d = 1e4 * kOmega * l.z() / kPi;
  for (const char* spec : {"0 .1 .1", "none .1 .1"}) {
    const std::string m = std::string("void WGMDfunc m 13 void ") + spec +
                          " void 0 0 0 void 1 0 0 w.cal\n0\n9 .3 .2 .1 0 0 0 0 0 0\n";
    expectColor(fromAbove(World(floorOf(m, l)).engine(directOnly(files))), .3 * d, .2 * d, .1 * d, 1e-6);
  }
}

// A zero roughness is a mirror: its colour raised by m_wgmdf.c's Fresnel
// estimate, the diffuse parts lowered by it, and lowered again towards the
// sources; the mirror ray straight up meets the sun itself.
TEST(Wgmd, AZeroRoughnessIsAMirrorWithItsFresnelEstimate) {
  const FunctionFiles files;
  const World w(floorOf("void WGMDfunc m 13 void .1 0 0 void 0 0 0 void 1 0 0 .\n0\n9 .4 .4 .4 0 0 0 0 0 0\n"));
  const double f = std::exp(-5.85) - 0.00202943064;
  const double mirror = .1 + f * .9;
  const double v = kSunLight * .4 * (1 - f) * (1 - f) / kPi + 1e4 * mirror;
  expectColor(fromAbove(w.engine(directOnly(files))), v, v, v, 1e-5);
}

// From below, the back's diffuse colour, and the expressions see the side
// hit through RdotP (turned towards the ray: positive).
TEST(Wgmd, TheBackHasItsOwnColour) {
  const FunctionFiles files;
  files.write("w.cal", "s = if(RdotP, .2, 0);\n");
  const World w(floorOf("void WGMDfunc m 13 void s .1 .1 void 0 0 0 void 1 0 0 w.cal\n0\n9 .3 .3 .3 .1 .2 .4 0 0 0\n",
                        {0, 0, -1}));
  const World up(floorOf("void plastic2 m 4 1 0 0 .\n0\n6 .5 .5 .5 .2 .1 .1\n", {0, 0, 1}));
  const rad::Color below = fromBelow(w.engine(directOnly(files)));
  const rad::Color plastic = fromAbove(up.engine(directOnly(files)));
  // plastic2's highlight is the same lobe; its diffuse .5 (1 - .2) = .4.
  const double highlight = plastic[0] - kSunLight * .4 / kPi;
  expectColor(below, kSunLight * .1 / kPi + highlight, kSunLight * .2 / kPi + highlight,
              kSunLight * .4 / kPi + highlight, 1e-5);
}

TEST(Wgmd, ShadowRaysPassItsPureTransmissionColouredByItsModifier) {
  const FunctionFiles files;
  const auto shaded = [&](const std::string& cover) {
    const World w(kSun + sunAt({0, 0, 1}) + "void colorfunc tint 4 .5 .25 1 .\n0\n0\n" + cover +
                  "void plastic p 0 0 5 .5 .5 .5 0 0\n" + square("p", "floor", -10, -10, 10, 10, 0) +
                  square("o", "cover", -10, -10, 10, 10, .5));
    return seen(w.engine(directOnly(files)), {0, 0, .25}, {0, 0, -1});
  };
  const double lit = kSunLight * .5 / kPi;
  expectColor(shaded("void WGMDfunc o 13 void 0 0 0 tint .5 0 0 void 1 0 0 .\n0\n9 0 0 0 0 0 0 0 0 0\n"), lit * .25,
              lit * .125, lit * .5, 1e-5);
  // A rough transmission, or none ("0"), stops them.
  expectColor(shaded("void WGMDfunc o 13 void 0 0 0 tint .5 .1 .1 void 1 0 0 .\n0\n9 0 0 0 0 0 0 0 0 0\n"), 0, 0, 0);
  expectColor(shaded("void WGMDfunc o 13 void 0 0 0 tint 0 0 0 void 1 0 0 .\n0\n9 0 0 0 0 0 0 0 0 0\n"), 0, 0, 0);
}

// Diffuse transmission from a sun below, coloured by its own modifier and
// not by the material's.
TEST(Wgmd, DiffuseTransmissionTakesItsOwnModifier) {
  const FunctionFiles files;
  const World w(kSun + sunAt({0, 0, -1}) + "void colorfunc tint 4 .5 .25 1 .\n0\n0\n" +
                "void colorfunc red 4 1 0 0 .\n0\n0\n" +
                "red WGMDfunc m 13 void 0 0 0 void 0 0 0 tint 1 0 0 .\n0\n9 0 0 0 0 0 0 .4 .4 .4\n" +
                square("m", "floor", -10, -10, 10, 10, 0));
  const double v = kSunLight * .4 / kPi;
  expectColor(fromAbove(w.engine(directOnly(files))), v * .5, v * .25, v, 1e-5);
}

TEST(Wgmd, ProblemsAreReportedWhenTheSceneLoads) {
  const FunctionFiles files;
  const auto error = [&](const std::string& m) { return loadError(floorOf(m), files.options()); };
  const std::string unknown = error("void WGMDfunc m 13 nosuch .1 0 0 void 0 0 0 void 1 0 0 .\n0\n9 .4 .4 .4 0 0 0 0 0 0\n");
  EXPECT_NE(unknown.find("t.rad:3: WGMDfunc 'm': unknown specular reflection modifier 'nosuch'"), std::string::npos)
      << unknown;
  // An unused component's modifier is not looked up (rpict neither).
  EXPECT_EQ(error("void WGMDfunc m 13 void .1 0 0 void 0 0 0 nosuch 1 0 0 .\n0\n9 .4 .4 .4 0 0 0 0 0 0\n"), "no error");
  const std::string material =
      error("void plastic p 0 0 5 .5 .5 .5 0 0\nvoid WGMDfunc m 13 p .1 0 0 void 0 0 0 void 1 0 0 .\n0\n9 .4 .4 .4 0 0 0 0 0 0\n");
  EXPECT_NE(material.find("'p' is not a pattern or texture"), std::string::npos) << material;
  const std::string undefined = error("void WGMDfunc m 13 void .1 0 0 void 0 0 0 void ux 0 0 .\n0\n9 .4 .4 .4 0 0 0 0 0 0\n");
  EXPECT_NE(undefined.find("WGMDfunc 'm'"), std::string::npos) << undefined;
  EXPECT_NE(undefined.find("undefined variable 'ux'"), std::string::npos) << undefined;
  const std::string count = error("void WGMDfunc m 12 void .1 0 0 void 0 0 0 void 1 0 0\n0\n9 .4 .4 .4 0 0 0 0 0 0\n");
  EXPECT_NE(count.find("'m'"), std::string::npos) << count;
}

}  // namespace
}  // namespace engine
