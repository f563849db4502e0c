// The anisotropic materials (plastic2, metal2, trans2, ashik2) on analytic
// cases: a floor under a distant sun, seen straight down (or up), where
// aniso.c's and ashikhmin.c's sums have closed forms, and where equal
// roughnesses must give the isotropic material's result exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/shading/anisotropic.h"
#include "engine/shading/test_world.h"
#include "parser/error.h"

namespace engine {
namespace {

using namespace test_world;

const double kOmega = solidAngle(0.5);
const double kSunLight = 1e4 * kOmega;  // the sun's radiance times its solid angle

std::string floorOf(const std::string& material, const Vec3& sun = {0, 0, 1}) {
  return kSun + sunAt(sun) + material + square("m", "floor", -10, -10, 10, 10, 0);
}

rad::Color seen(const RayEngine& e, const Vec3& from, const Vec3& dir) { return traceOnce(e, ray(from, dir)); }
rad::Color fromAbove(const RayEngine& e) { return seen(e, {0, 0, 1}, {0, 0, -1}); }
rad::Color fromBelow(const RayEngine& e) { return seen(e, {0, 0, -1}, {0, 0, 1}); }

// Direct light only: every specular sample below -st (they could hit the
// sun, which stray specular rays do not count).
RenderOptions directOnly(const FunctionFiles& files) {
  RenderOptions o = files.options();
  o.specular_threshold = 1;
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

TEST(AnisoFrame, IsOrthonormalWithUInTheTangentPlane) {
  const Vec3 n = Vec3(.2, -.3, .9).normalized();
  const AnisoFrame f = anisoFrame({3, 1, 2}, n);
  EXPECT_FALSE(f.degenerate);
  EXPECT_NEAR(f.u.norm(), 1, 1e-12);
  EXPECT_NEAR(f.v.norm(), 1, 1e-12);
  EXPECT_NEAR(f.u.dot(n), 0, 1e-12);
  EXPECT_NEAR(f.v.dot(n), 0, 1e-12);
  EXPECT_NEAR(f.u.dot(f.v), 0, 1e-12);
  // u is the orientation vector's projection on the tangent plane.
  const Vec3 projected = (Vec3(3, 1, 2) - n.dot(Vec3(3, 1, 2)) * n).normalized();
  EXPECT_NEAR(f.u.dot(projected), 1, 1e-12);
  // v = n x u: a right-handed frame.
  EXPECT_NEAR(n.cross(f.u).dot(f.v), 1, 1e-12);
}

TEST(AnisoFrame, AVectorAlongTheNormalFallsBackToGetperpendicular) {
  const AnisoFrame up = anisoFrame({0, 0, 2}, {0, 0, 1});
  EXPECT_TRUE(up.degenerate);
  // The last axis the normal is not close to is y: u = y x n = x.
  EXPECT_NEAR(up.u.x(), 1, 1e-12);
  EXPECT_NEAR(up.v.y(), 1, 1e-12);
  EXPECT_TRUE(anisoFrame(Vec3::Zero(), {0, 0, 1}).degenerate);
}

// With equal roughnesses, Ward's anisotropic lobe is plastic's, metal's and
// trans's: the same highlight towards a source off the mirror direction and
// the same diffuse parts, the specular rays escaping to black.
TEST(Aniso, EqualRoughnessesGiveTheIsotropicMaterial) {
  const FunctionFiles files;
  const Vec3 sun = Vec3(.15, .1, 1).normalized();
  const auto value = [&](const std::string& m) { return fromAbove(World(floorOf(m, sun)).engine(directOnly(files))); };
  expectSame(value("void plastic2 m 4 1 0 0 .\n0\n6 .5 .4 .3 .05 .1 .1\n"),
             value("void plastic m 0 0 5 .5 .4 .3 .05 .1\n"));
  expectSame(value("void metal2 m 4 .3 .4 0 .\n0\n6 .8 .6 .3 .9 .07 .07\n"),
             value("void metal m 0 0 5 .8 .6 .3 .9 .07\n"));
  // Lit from behind (the sun below), seen from below... and from above.
  const Vec3 below = Vec3(.1, -.05, -1).normalized();
  const auto from_above = [&](const std::string& m) {
    return fromAbove(World(floorOf(m, below)).engine(directOnly(files)));
  };
  expectSame(from_above("void trans2 m 4 0 1 0 .\n0\n8 .6 .7 .5 .04 .12 .12 .7 .6\n"),
             from_above("void trans m 0 0 7 .6 .7 .5 .04 .12 .7 .6\n"));
  EXPECT_GT(from_above("void trans2 m 4 0 1 0 .\n0\n8 .6 .7 .5 .04 .12 .12 .7 .6\n")[1], 0.0);
}

// A sun off the mirror direction by the same angle along u and along v:
// the closed form of diraniso() (half vector h = l - d, Ward's ellipse with
// the flat floor's source spread, the W-G-M-D normalisation).
double wardValue(double theta, bool along_u, double au, double av, double rspec, double c) {
  const double spread = kOmega * .25 / kPi;  // -dj 0
  const double au2 = au * au + spread, av2 = av * av + spread;
  const double s = std::sin(theta), ldot = std::cos(theta);
  const double hu = along_u ? s : 0, hv = along_u ? 0 : s, hn = 1 + ldot;
  const double hh = s * s + hn * hn;
  const double f = std::exp(-(hu * hu / au2 + hv * hv / av2) / (hn * hn)) * hh / (kPi * hn * hn * hn * hn * std::sqrt(au2 * av2));
  return kSunLight * (c * (1 - rspec) * ldot / kPi + rspec * f * ldot);
}

TEST(Aniso, TheHighlightIsStretchedAlongTheRougherAxis) {
  const FunctionFiles files;
  // u along y through the function file and its transform: ux uy uz = (1, 0, 0) turned 90 degrees.
  files.write("o.cal", "ox = 1; oy = 0; oz = 0;\n");
  const std::string m = "void plastic2 m 6 ox oy oz o.cal -rz 90\n0\n6 .5 .5 .5 .06 .05 .2\n";
  const double theta = .12;
  const auto value = [&](const Vec3& sun) { return fromAbove(World(floorOf(m, sun)).engine(directOnly(files)))[0]; };
  const double along_y = value({0, std::sin(theta), std::cos(theta)});
  const double along_x = value({std::sin(theta), 0, std::cos(theta)});
  EXPECT_NEAR(along_y, wardValue(theta, true, .05, .2, .06, .5), 1e-5 * along_y);
  EXPECT_NEAR(along_x, wardValue(theta, false, .05, .2, .06, .5), 1e-5 * along_x);
  EXPECT_GT(along_x, 2 * along_y);  // the rougher v (x here) spreads the highlight further
}

TEST(Aniso, AnOrientationAlongTheNormalMakesTheRoughnessIsotropic) {
  const FunctionFiles files;
  const Vec3 sun = Vec3(.1, .12, 1).normalized();
  const auto value = [&](const std::string& m) { return fromAbove(World(floorOf(m, sun)).engine(directOnly(files))); };
  // sqrt((.05^2 + .15^2) / 2) = sqrt(.0125)
  expectSame(value("void plastic2 m 4 0 0 1 .\n0\n6 .5 .5 .5 .06 .05 .15\n"),
             value("void plastic m 0 0 5 .5 .5 .5 .06 " + std::to_string(std::sqrt(.0125)) + "\n"));
  // A compute error in the vector is the same fallback.
  files.write("bad.cal", "bx = 1/(Px - Px); by = 0; bz = 0;\n");
  expectSame(value("void plastic2 m 4 bx by bz bad.cal\n0\n6 .5 .5 .5 .06 .05 .15\n"),
             value("void plastic m 0 0 5 .5 .5 .5 .06 " + std::to_string(std::sqrt(.0125)) + "\n"));
}

TEST(Aniso, TheOrientationSeesTheHitInItsFunctionsCoordinates) {
  const FunctionFiles files;
  // Brushed along x left of the origin, along y right of it.
  files.write("o.cal", "ox = if(-Px, 1, 0); oy = if(Px, 1, 0); oz = 0;\n");
  const Vec3 sun = Vec3(0, .12, 1).normalized();
  const World w(floorOf("void plastic2 m 4 ox oy oz o.cal\n0\n6 .5 .5 .5 .06 .05 .2\n", sun));
  const auto e = w.engine(directOnly(files));
  const double left = seen(e, {-1, 0, 1}, {0, 0, -1})[0], right = seen(e, {1, 0, 1}, {0, 0, -1})[0];
  // The sun is off along y: along v on the left (the wide lobe), along u
  // on the right (the narrow one).
  EXPECT_NEAR(left, wardValue(std::asin(sun.y()), false, .05, .2, .06, .5), 1e-5 * left);
  EXPECT_NEAR(right, wardValue(std::asin(sun.y()), true, .05, .2, .06, .5), 1e-5 * right);
}

TEST(Aniso, GlossyRaysOfAUniformGlowAreThePlasticOnes) {
  const FunctionFiles files;
  // No source, a glowing ceiling (a glow of radius 0 is none): every rough specular ray sees radiance 2.
  const std::string sky = "void glow sky 0 0 4 2 2 2 0\n" + square("sky", "ceiling", -1e4, -1e4, 1e4, 1e4, 5, false);
  RenderOptions o = files.options();
  o.specular_threshold = 0;
  const auto value = [&](const std::string& m) {
    return fromAbove(World(sky + m + square("m", "floor", -10, -10, 10, 10, 0)).engine(o));
  };
  const rad::Color aniso = value("void metal2 m 4 1 0 0 .\n0\n6 .8 .6 .4 .5 .05 .2\n");
  expectSame(aniso, value("void metal m 0 0 5 .8 .6 .4 .5 .1\n"));
  expectColor(aniso, 2 * .8 * .5, 2 * .6 * .5, 2 * .4 * .5, 1e-6);
}

TEST(Aniso, ShadowRaysAreStoppedEvenByTrans2) {
  const FunctionFiles files;
  const auto shaded = [&](const std::string& occluder) {
    const World w(kSun + sunAt({0, 0, 1}) + occluder + "void plastic p 0 0 5 .5 .5 .5 0 0\n" +
                  square("p", "floor", -10, -10, 10, 10, 0) + square("o", "cover", -10, -10, 10, 10, .5));
    return seen(w.engine(directOnly(files)), {0, 0, .25}, {0, 0, -1});
  };
  expectColor(shaded("void plastic2 o 4 1 0 0 .\n0\n6 .5 .5 .5 0 .1 .1\n"), 0, 0, 0);
  expectColor(shaded("void trans2 o 4 1 0 0 .\n0\n8 .5 .5 .5 0 .1 .1 1 1\n"), 0, 0, 0);
  expectColor(shaded("void ashik2 o 4 1 0 0 .\n0\n8 .5 .5 .5 0 0 0 10 10\n"), 0, 0, 0);
}

TEST(Aniso, ABackIsTurnedTowardsTheRayAndHiddenWithoutBv) {
  const FunctionFiles files;
  const World w(floorOf("void plastic2 m 4 1 0 0 .\n0\n6 .5 .5 .5 .05 .1 .2\n", {0, 0, -1}));
  const World up(floorOf("void plastic2 m 4 1 0 0 .\n0\n6 .5 .5 .5 .05 .1 .2\n", {0, 0, 1}));
  expectSame(fromBelow(w.engine(directOnly(files))), fromAbove(up.engine(directOnly(files))));
  RenderOptions hidden = directOnly(files);
  hidden.back_faces_visible = false;
  expectColor(fromBelow(w.engine(hidden)), 0, 0, 0);
}

// ashik2 seen straight down under a sun straight above: the half vector is
// the normal, where the lobe's exponent is 0/0 and its value 1 (C's pow),
// and Schlick's Fresnel term vanishes: Cd/pi + Cs (n_u + 1)^.5 (n_v + 1)^.5 / 8pi.
TEST(Ashik, AtTheMirrorDirectionTheLobeIsItsNormalisation) {
  const FunctionFiles files;
  const World w(floorOf("void ashik2 m 4 1 0 0 .\n0\n8 .3 .2 .1 .4 .5 .6 99 24\n"));
  const auto v = [](double cd, double cs) { return kSunLight * (cd / kPi + cs * std::sqrt(100. * 25.) / (8 * kPi)); };
  expectColor(fromAbove(w.engine(directOnly(files))), v(.3, .4), v(.2, .5), v(.1, .6), 1e-5);
}

// Off the mirror direction along u and along v, dirashik()'s closed form.
TEST(Ashik, TheLobeFollowsTheOrientation) {
  const FunctionFiles files;
  files.write("o.cal", "ox = 0; oy = 1; oz = 0;\n");
  const std::string m = "void ashik2 m 4 ox oy oz o.cal\n0\n8 .3 .3 .3 .2 .2 .2 400 40\n";
  const double theta = .15;
  const auto closed = [&](bool along_u) {
    const double s = std::sin(theta), c = std::cos(theta);
    const Vec3 h = Vec3(along_u ? 0 : s, along_u ? s : 0, 1 + c).normalized();
    const double hu = h.y(), hv = h.x(), hn = h.z();
    double f = std::pow(hn, (hu * hu * 400 + hv * hv * 40) / (1 - hn * hn)) * std::sqrt(401. * 41.);
    f /= 8 * kPi * (Vec3(along_u ? 0 : s, along_u ? s : 0, c).dot(h)) * std::max(c, 1.0);
    const double diffuse = .3 * c / kPi * (1 - std::pow(1 - c, 5));
    return kSunLight * (diffuse + .2 * f * c);
  };
  const auto value = [&](const Vec3& sun) { return fromAbove(World(floorOf(m, sun)).engine(directOnly(files)))[0]; };
  const double along_u = value({0, std::sin(theta), std::cos(theta)}), along_v = value({std::sin(theta), 0, std::cos(theta)});
  EXPECT_NEAR(along_u, closed(true), 1e-5 * along_u);
  EXPECT_NEAR(along_v, closed(false), 1e-5 * along_v);
  EXPECT_GT(along_v, 2 * along_u);
}

TEST(Ashik, GlossyRaysOfAUniformGlowCarryTheFresnelRaisedSpecularColour) {
  const FunctionFiles files;
  const std::string sky = "void glow sky 0 0 4 2 2 2 0\n" + square("sky", "ceiling", -1e4, -1e4, 1e4, 1e4, 5, false);
  RenderOptions o = files.options();
  o.specular_threshold = 0;
  const World w(sky + "void ashik2 m 4 1 0 0 .\n0\n8 0 0 0 .5 .4 .3 300 30\n" + square("m", "floor", -10, -10, 10, 10, 0));
  // Seen straight down: (1 - pdot)^5 = 0, every ray sees 2.
  expectColor(fromAbove(w.engine(o)), 2 * .5, 2 * .4, 2 * .3, 1e-6);
}

TEST(Aniso, ProblemsAreReportedWhenTheSceneLoads) {
  const FunctionFiles files;
  files.write("o.cal", "ox = 1; oy = 0;\n");
  const auto error = [&](const std::string& m) { return loadError(floorOf(m), files.options()); };
  const std::string rough = error("void metal2 m 4 1 0 0 .\n0\n6 .5 .5 .5 .9 0 .1\n");
  EXPECT_NE(rough.find("t.rad:3: metal2 'm': roughness too small"), std::string::npos) << rough;
  const std::string undefined = error("void plastic2 m 4 ox oy oz o.cal\n0\n6 .5 .5 .5 .05 .1 .1\n");
  EXPECT_NE(undefined.find("plastic2 'm'"), std::string::npos) << undefined;
  EXPECT_NE(undefined.find("undefined variable 'oz'"), std::string::npos) << undefined;
  const std::string file = error("void ashik2 m 4 ox oy oz missing.cal\n0\n8 .5 .5 .5 .1 .1 .1 10 10\n");
  EXPECT_NE(file.find("ashik2 'm'"), std::string::npos) << file;
  EXPECT_NE(file.find("cannot find function file \"missing.cal\""), std::string::npos) << file;
  const std::string power = error("void ashik2 m 4 1 0 0 .\n0\n8 .5 .5 .5 .1 .1 .1 -2 10\n");
  EXPECT_NE(power.find("ashik2 'm': specular power below -1"), std::string::npos) << power;
  // Wrong counts are the parser's: it names the object too.
  const std::string reals = error("void trans2 m 4 1 0 0 .\n0\n6 .5 .5 .5 .05 .1 .1\n");
  EXPECT_NE(reals.find("'m'"), std::string::npos) << reals;
  const std::string strings = error("void plastic2 m 3 1 0 0\n0\n6 .5 .5 .5 .05 .1 .1\n");
  EXPECT_NE(strings.find("'m'"), std::string::npos) << strings;
}

}  // namespace
}  // namespace engine
