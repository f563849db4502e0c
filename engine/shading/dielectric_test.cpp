// dielectric and interface on analytic cases: Fresnel's equations written
// out independently (Hecht's form), furnaces where the closed form is known,
// absorption through a slab, and the errors bad arguments give at load.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/shading/shade.h"
#include "engine/shading/test_world.h"
#include "parser/error.h"

namespace engine {
namespace {

using namespace test_world;

constexpr auto kReflection = static_cast<std::size_t>(ComponentId::glass_reflection);
constexpr auto kTransmission = static_cast<std::size_t>(ComponentId::glass_transmission);

// Unpolarised Fresnel reflectance from index n1 into n2 at incidence cosine
// c1 (1 beyond the critical angle).
double fresnel(double n1, double n2, double c1) {
  const double s2 = (n1 / n2) * (n1 / n2) * (1 - c1 * c1);
  if (s2 >= 1) return 1;
  const double c2 = std::sqrt(1 - s2);
  const double rs = (n1 * c1 - n2 * c2) / (n1 * c1 + n2 * c2);
  const double rp = (n2 * c1 - n1 * c2) / (n2 * c1 + n1 * c2);
  return (rs * rs + rp * rp) / 2;
}

// A flat boundary at z = 0 (normal up, the medium below it) between two
// distant glows: `above` over the upper half of the sky, `below` over the
// lower one.
std::string halfSpace(const std::string& material, double above, double below) {
  const auto glow = [](const std::string& name, double v) {
    const std::string s = std::to_string(v);
    return "void glow " + name + " 0 0 4 " + s + ' ' + s + ' ' + s + " 0\n";
  };
  return glow("upglow", above) + "upglow source up 0 0 4 0 0 1 180\n" + glow("downglow", below) +
         "downglow source down 0 0 4 0 0 -1 180\n" + material + "\n" + square("m", "boundary", -1e3, -1e3, 1e3, 1e3, 0);
}

Components traceAt(const RayEngine& e, const Vec3& dir) {
  Sampler s(0, 0);
  return e.traceComponents(ray(Vec3(0, 0, 0) - dir, dir), s);
}

// Light in equilibrium on both sides of a clear boundary, radiance L outside
// and n^2 L inside (what the boundary's refraction makes of a uniform
// outside), makes the boundary invisible: what it reflects and what it lets
// through add up to what arrives, from either side, at every angle,
// including total internal reflection. This is energy conservation
// (reflectance + transmittance = 1) as the engine computes it.
TEST(Dielectric, ClearBoundaryConservesEnergyInAFurnace) {
  for (const std::string& material : {std::string("void dielectric m 0 0 5 1 1 1 1.5 0"),
                                      std::string("void interface m 0 0 8 1 1 1 1.8 1 1 1 1.2")}) {
    const double n = 1.5;  // the interface's 1.8 / 1.2 too
    const World w(halfSpace(material, 1.0, n * n));
    const auto e = w.engine();
    for (const double degrees : {0.0, 20.0, 40.0, 41.0, 60.0, 85.0}) {
      const double a = degrees * kPi / 180;
      // From outside, down into the medium: R L + (1 - R) / n^2 * n^2 L.
      const Components from_above = traceAt(e, {std::sin(a), 0, -std::cos(a)});
      const double r = fresnel(1, n, std::cos(a));
      EXPECT_NEAR(from_above.radiance[kReflection][1], r, 1e-6) << material << ' ' << degrees;
      EXPECT_NEAR(from_above.radiance[kTransmission][1], 1 - r, 1e-6) << material << ' ' << degrees;
      EXPECT_NEAR(from_above.total()[1], 1.0, 1e-6) << material << ' ' << degrees;
      // From inside, up out of it: beyond 41.8 degrees all is reflected.
      const Components from_below = traceAt(e, {std::sin(a), 0, std::cos(a)});
      const double r_in = fresnel(n, 1, std::cos(a));
      EXPECT_NEAR(from_below.radiance[kReflection][0], r_in * n * n, 1e-5) << material << ' ' << degrees;
      EXPECT_NEAR(from_below.radiance[kTransmission][0], (1 - r_in) * n * n, 1e-5) << material << ' ' << degrees;
      EXPECT_NEAR(from_below.total()[0], n * n, 1e-5) << material << ' ' << degrees;
      if (degrees > 42) {
        EXPECT_EQ(from_below.radiance[kTransmission][2], 0.f) << degrees;
      }
    }
  }
}

// Through a slab of thickness d with transmission t per unit distance: the
// light from below arrives as (1-R)^2 t^l (1 + R^2 t^2l + ...), l = d/cos2
// the path inside, after every pair of internal reflections.
TEST(Dielectric, SlabAbsorbsPerUnitDistance) {
  const double n = 1.5, d = .5;
  const double t[3] = {.5, .7, .9};
  const World w("void glow downglow 0 0 4 1 1 1 0\n"
                "downglow source down 0 0 4 0 0 -1 180\n"
                "void dielectric m 0 0 5 .5 .7 .9 1.5 0\n" +
                square("m", "top", -1e3, -1e3, 1e3, 1e3, 0) + square("m", "bottom", -1e3, -1e3, 1e3, 1e3, -d, false));
  RenderOptions o;
  o.max_reflections = 40;
  o.min_weight = 1e-14;
  const auto e = w.engine(o);
  for (const double degrees : {0.0, 45.0}) {
    const double a = degrees * kPi / 180;
    const double c2 = std::sqrt(1 - std::pow(std::sin(a) / n, 2));
    const double r = fresnel(1, n, std::cos(a));
    const Components c = traceAt(e, {std::sin(a), 0, -std::cos(a)});
    for (int i = 0; i < 3; ++i) {
      const double pass = std::pow(t[i], d / c2);
      const double expected = (1 - r) * (1 - r) * pass / (1 - r * r * pass * pass);
      EXPECT_NEAR(c.radiance[kTransmission][i], expected, 1e-6 * expected) << degrees << ' ' << i;
    }
  }
}

// Beyond the critical angle nothing is refracted: what the ray sees is the
// reflection alone, whole.
TEST(Dielectric, TotalInternalReflection) {
  const World w(halfSpace("void dielectric m 0 0 5 1 1 1 1.5 0", 0.0, 3.0));
  const auto e = w.engine();
  const Components c = traceAt(e, Vec3(std::sin(1.0), 0, std::cos(1.0)));  // 57 degrees from inside
  EXPECT_EQ(c.radiance[kTransmission][0], 0.f);
  EXPECT_NEAR(c.radiance[kReflection][0], 3.0, 1e-6);
  // Just inside the critical angle some light gets out.
  const double critical = std::asin(1 / 1.5);
  const Components below = traceAt(e, Vec3(std::sin(critical - .01), 0, std::cos(critical - .01)));
  EXPECT_GT(below.radiance[kReflection][0], 0.f);
  EXPECT_LT(below.radiance[kReflection][0], 3.0f);
}

// Hartmann's constant h shifts the index to n + h/500 (dispersion is not
// modelled): 1.5 with h = 20 is 1.54.
TEST(Dielectric, HartmannConstantShiftsTheIndex) {
  const World w1(halfSpace("void dielectric m 0 0 5 1 1 1 1.5 20", 1, 0));
  const World w2(halfSpace("void dielectric m 0 0 5 1 1 1 1.54 0", 1, 0));
  const auto e1 = w1.engine(), e2 = w2.engine();
  for (const double a : {0.0, .7}) {
    const Vec3 dir(std::sin(a), 0, -std::cos(a));
    EXPECT_EQ(traceAt(e1, dir).total()[0], traceAt(e2, dir).total()[0]);
    EXPECT_NEAR(traceAt(e1, dir).total()[0], fresnel(1, 1.54, std::cos(a)), 1e-6);
  }
}

// An interface between two media of the same index and clarity is no
// boundary at all: a floor seen and lit through a ball of it looks as it
// does without the ball.
TEST(Dielectric, InterfaceOfEqualIndicesPassesLightUnchanged) {
  const std::string common = "void light bulb 0 0 3 100 100 100\nbulb sphere lamp 0 0 4 0 0 3 .3\n"
                             "void plastic p 0 0 5 .5 .4 .3 0 0\n" + square("p", "floor", -10, -10, 10, 10, 0);
  const World bare(common);
  const World with(common + "void interface same 0 0 8 1 1 1 1.4 1 1 1 1.4\nsame sphere ball 0 0 4 .2 0 1.4 .6\n");
  const auto e0 = bare.engine(), e1 = with.engine();
  int lit = 0;
  for (const Vec3& target : {Vec3(0, 0, 0), Vec3(.3, .2, 0), Vec3(-.4, .3, 0), Vec3(1, -1, 0)}) {
    for (const Vec3& eye : {Vec3(.2, 0, 2.5), Vec3(2, -2, 2.5)}) {
      const Ray r = ray(eye, target - eye);
      const rad::Color a = traceOnce(e0, r), b = traceOnce(e1, r);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], a[i], 1e-5 * a[i]) << target.transpose() << ' ' << i;
      lit += a[0] > 0;
    }
  }
  EXPECT_EQ(lit, 8);
}

// A ray arriving at an interface from outside travelled in its outside
// medium; one from inside in its inside medium. Equal indices, so that
// nothing is reflected or bent: only absorption differs. Lamps 2 units from
// the boundary on either side, the eye 1 unit from it.
TEST(Dielectric, InterfaceSidesChooseTheMedium) {
  const World w("void light l 0 0 3 1 1 1\nvoid interface m 0 0 8 .5 .5 .5 1.3 .8 .8 .8 1.3\n" +
                square("m", "boundary", -1e3, -1e3, 1e3, 1e3, 0) + square("l", "over", -1e3, -1e3, 1e3, 1e3, 2, false) +
                square("l", "under", -1e3, -1e3, 1e3, 1e3, -2));
  const auto e = w.engine();
  // From above, outside: 1 unit of medium 2, then 2 of medium 1.
  EXPECT_NEAR(traceAt(e, {0, 0, -1}).total()[0], .8 * .5 * .5, 1e-6);
  // From below, inside: 1 unit of medium 1, then 2 of medium 2.
  EXPECT_NEAR(traceAt(e, {0, 0, 1}).total()[0], .5 * .8 * .8, 1e-6);
}

std::string loadError(const std::string& text) {
  try {
    (void)World(text).engine();
  } catch (const parser::SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Dielectric, BadArgumentsNameTheObject) {
  EXPECT_EQ(loadError("void plastic p 0 0 5 1 1 1 0 0\nvoid dielectric d 0 0 5 1 1 1 -1.5 0\n"),
            "t.rad:2: dielectric 'd': the refractive index must be positive, not -1.500000");
  EXPECT_EQ(loadError("void dielectric d 0 0 5 1 1 1 0 0\n"),
            "t.rad:1: dielectric 'd': the refractive index must be positive, not 0.000000");
  EXPECT_EQ(loadError("void dielectric d 0 0 5 1 1 1 1.5 -1000\n"),
            "t.rad:1: dielectric 'd': the refractive index with the Hartmann constant (n + h/500) must be positive, "
            "not -0.500000");
  EXPECT_EQ(loadError("void interface i 0 0 8 1 1 1 1.5 1 1 1 0\n"),
            "t.rad:1: interface 'i': the outside refractive index must be positive, not 0.000000");
  EXPECT_EQ(loadError("void interface i 0 0 8 1 1 1 -2 1 1 1 1\n"),
            "t.rad:1: interface 'i': the inside refractive index must be positive, not -2.000000");
  // Wrong argument counts are the parser's, at the statement.
  for (const std::string& text : {std::string("void dielectric d 0 0 4 1 1 1 1.5\n"),
                                  std::string("void interface i 0 0 5 1 1 1 1.5 0\n"),
                                  std::string("void dielectric d 1 x 0 5 1 1 1 1.5 0\n")}) {
    const std::string message = loadError(text);
    EXPECT_NE(message.find("t.rad:1"), std::string::npos) << message;
    EXPECT_NE(message.find("argument"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace engine
