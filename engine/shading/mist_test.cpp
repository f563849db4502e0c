// The participating medium on analytic cases (test_world.h's brute-force
// intersector): extinction alone is exp(-k d) exactly, a scattering medium
// of albedo 1 in a uniform environment leaves its radiance unchanged (the
// furnace), mist volumes add and take away their extinction at their
// boundaries, and bad arguments are refused naming the object.
#include "engine/medium.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/shading/shade.h"
#include "engine/shading/test_world.h"
#include "parser/error.h"

namespace engine {
namespace {

using namespace test_world;

// A glowing wall (not a light source: radius 0) at z = -d, facing the eye at the origin.
std::string glowWall(double d, double radiance) {
  const std::string r = std::to_string(radiance);
  return "void glow wallglow 0 0 4 " + r + ' ' + r + ' ' + r + " 0\n" + square("wallglow", "wall", -50, -50, 50, 50, -d);
}

TEST(Mist, ExtinctionWithoutScatteringIsExponential) {
  const World w(glowWall(3, 10));
  RenderOptions o;
  o.medium_extinction = {.1f, .2f, .4f};
  const auto e = w.engine(o);
  const rad::Color c = traceOnce(e, ray({0, 0, 0}, {0, 0, -1}));
  // The extinction coefficients are floats, as Radiance keeps them.
  expectColor(c, 10 * std::exp(-3.0 * .1f), 10 * std::exp(-3.0 * .2f), 10 * std::exp(-3.0 * .4f));
  // Off axis the path is longer.
  const Vec3 dir = Vec3(1, 0, -1).normalized();
  const double d = 3 * std::sqrt(2.0);
  expectColor(traceOnce(e, ray({0, 0, 0}, dir)), 10 * std::exp(-d * .1f), 10 * std::exp(-d * .2f),
              10 * std::exp(-d * .4f));
  // A ray that leaves the scene is extinguished entirely.
  expectColor(traceOnce(e, ray({0, 0, 0}, {0, 0, 1})), 0, 0, 0);
}

TEST(Mist, AlbedoOneInUniformGlowLeavesRadianceUnchanged) {
  // Between two glowing planes of radiance L with -av L, the medium scatters
  // in exactly what it takes out: L e^-kd + L (1 - e^-kd) = L, whatever the
  // distance d to the plane a ray meets.
  const World w("void glow env 0 0 4 2 3 4 0\n" + square("env", "above", -1e3, -1e3, 1e3, 1e3, 5, false) +
                square("env", "below", -1e3, -1e3, 1e3, 1e3, -5, true));
  RenderOptions o;
  o.medium_extinction = {.3f, .3f, .3f};
  o.medium_albedo = {1.f, 1.f, 1.f};
  o.ambient_value = {2.f, 3.f, 4.f};
  const auto e = w.engine(o);
  for (const Vec3& from : {Vec3(0, 0, 0), Vec3(3, 1, 2), Vec3(-4, 0, -4)})
    for (const Vec3& dir : {Vec3(0, 0, -1), Vec3(1, 1, .2), Vec3(-1, .3, -.5)})
      expectColor(traceOnce(e, ray(from, dir)), 2, 3, 4, 1e-6);
  // Half the albedo: L e^-kd + L a (1 - e^-kd), as rayparticipate() has it.
  o.medium_albedo = {.5f, .5f, .5f};
  const auto half = w.engine(o);
  const double t = std::exp(-5 * .3f);
  const rad::Color c = traceOnce(half, ray({0, 0, 0}, {0, 0, 1}));
  expectColor(c, 2 * t + 2 * .5 * (1 - t), 3 * t + 3 * .5 * (1 - t), 4 * t + 4 * .5 * (1 - t), 1e-6);
}

TEST(Mist, VolumeAddsItsExtinctionBetweenItsBoundaries) {
  // A slab of mist from z = -1 to z = -2 (outward normals), then the wall at
  // z = -3, with a global medium: k_global over 3, plus k_mist over 1.
  const World w(glowWall(3, 10) + "void mist m 0 0 3 .5 .25 1\n" + square("m", "near", -20, -20, 20, 20, -1, true) +
                square("m", "far", -20, -20, 20, 20, -2, false));
  RenderOptions o;
  o.medium_extinction = {.1f, .1f, .1f};
  const auto e = w.engine(o);
  const rad::Color c = traceOnce(e, ray({0, 0, 0}, {0, 0, -1}));
  const auto expect = [](double kg, double km) { return 10 * std::exp(-1 * kg) * std::exp(-1 * (kg + km)) * std::exp(-1 * kg); };
  expectColor(c, expect(.1f, .5f), expect(.1f, .25f), expect(.1f, 1.f), 1e-5);
  // An eye inside the slab: the view ray learns it was in the mist when it leaves.
  const rad::Color inside = traceOnce(e, ray({0, 0, -1.5}, {0, 0, -1}));
  const auto expect_in = [](double kg, double km) { return 10 * std::exp(-.5 * (kg + km)) * std::exp(-1 * kg); };
  // Without sources, Radiance's leaving ray is not fixed: only a mist that
  // names sources tells a ray that started inside it.
  expectColor(inside, expect_in(.1f, 0), expect_in(.1f, 0), expect_in(.1f, 0), 1e-5);
}

TEST(Mist, EyeInsideAMistWithSourcesIsFixedAndSeesTheBeam) {
  // A spotlight inside a mist slab that names it, the eye inside too. The
  // view ray leaves the slab, learns it was inside, and gets the slab's
  // extinction and the beam's light: srcscatter()'s sum, which with -ms
  // fine enough is the integral of k a L omega(t) e^-k(1-a)d(t) e^-kt / 4 pi.
  const std::string lamp = "void spotlight sp 0 0 7 100 100 100 30 0 0 -1\nsp ring lamp 0 0 8 0 2 1.9 0 0 -1 0 .05\n";
  const std::string slab = "void mist fog 1 lamp 0 6 .4 .4 .4 .5 .5 .5\n" + square("fog", "top", -5, -5, 5, 5, 2, true) +
                           square("fog", "bottom", -5, -5, 5, 5, -2.5, false);
  const World w(lamp + glowWall(3, 1) + slab);
  const auto e = w.engine();
  // Looking down beside the beam: the wall at z = -3 through 2.5 of mist
  // (the slab's bottom is 2.5 below), then 0.5 without.
  const rad::Color away = traceOnce(e, ray({0, -1, 0}, {0, 0, -1}));
  expectColor(away, std::exp(-2.5 * .4f), std::exp(-2.5 * .4f), std::exp(-2.5 * .4f), 1e-5);
  // Looking down the beam from below the lamp, with the wall black.
  const World dark(lamp + glowWall(3, 0) + slab);
  RenderOptions o;
  o.medium_sampling = 2.5 / kMaxScatterSamples;
  const auto d = dark.engine(o);
  const double k = .4f, a = .5f, area = kPi * .05 * .05;
  double integral = 0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const double t = 2.5 * (i + .5) / n, dist = 1.9 + t;
    const double omega = area / ((dist + 1) * (dist + 1));  // seen from the cone's focus 1 behind the lamp
    integral += k * a * 100 * omega * std::exp(-k * (1 - a) * dist) * std::exp(-k * t) / (4 * kPi) * 2.5 / n;
  }
  // One ray's 16 stratified samples are off by about 1%: the mean of many
  // rays' converges.
  double mean = 0;
  const int rays = 400;
  for (int i = 0; i < rays; ++i) {
    Sampler sampler(1, static_cast<std::uint64_t>(i));
    mean += d.trace(ray({0, 2, 0}, {0, 0, -1}), {}, sampler).radiance[0] / rays;
  }
  EXPECT_NEAR(mean, integral, 2e-3 * integral);
  // Beside the cone (30 degrees wide), nothing scatters towards the eye.
  expectColor(traceOnce(d, ray({0, -1, 0}, {0, 0, -1})), 0, 0, 0);
}

TEST(Mist, PrimarySplitAndCapictsResumedHitAgreeBitForBit) {
  const World w("void spotlight sp 0 0 7 100 100 100 30 0 0 -1\nsp ring lamp 0 0 8 0 2 1.9 0 0 -1 0 .05\n"
                "void plastic p 0 0 5 .5 .5 .5 0 0\n" + square("p", "floor", -50, -50, 50, 50, -3) +
                "void mist fog 1 lamp 0 6 .4 .4 .4 .5 .5 .5\n" + square("fog", "top", -5, -5, 5, 5, 2, true) +
                square("fog", "bottom", -5, -5, 5, 5, -2.5, false));
  RenderOptions o;
  o.medium_extinction = {.02f, .02f, .02f};
  o.medium_albedo = {.3f, .3f, .3f};
  o.ambient_value = {.1f, .1f, .1f};
  o.medium_sampling = .1;
  const auto e = w.engine(o);
  for (int i = 0; i < 20; ++i) {
    const Ray r = ray({0, -1, 0}, {.1 * (i % 5) - .2, .1 * (i / 5), -1});
    Sampler a(7, static_cast<std::uint64_t>(i)), b = a;
    const Components whole = e.traceComponents(r, a);
    const auto first = e.tracePrimary(r, b);
    ASSERT_TRUE(first.has_value());
    const ComponentSample resumed = e.shadeComponents(*first, kAllComponents);
    for (std::size_t k = 0; k < kComponentCount; ++k) EXPECT_EQ(whole.radiance[k], resumed.radiance.radiance[k]) << k;
    Sampler c(7, static_cast<std::uint64_t>(i));
    EXPECT_EQ(e.trace(r, {}, c).radiance, whole.total());
  }
}

void expectRefused(const std::string& mist, const std::string& message) {
  try {
    const World w("void light l 0 0 3 1 1 1\nl sphere bulb 0 0 4 0 0 0 .1\n" + mist + "\nm sphere s 0 0 4 0 0 0 1\n");
    (void)w.engine();
    FAIL() << "no error for " << mist;
  } catch (const parser::SceneError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(Mist, BadArgumentsAreRefusedNamingTheObject) {
  expectRefused("void mist m 0 0 3 .1 -.1 .1", "t.rad:3: mist 'm': negative extinction coefficient");
  expectRefused("void mist m 0 0 6 .1 .1 .1 .5 1.2 .5", "t.rad:3: mist 'm': scattering albedo outside 0..1");
  expectRefused("void mist m 0 0 6 .1 .1 .1 .5 -.1 .5", "t.rad:3: mist 'm': scattering albedo outside 0..1");
  expectRefused("void mist m 0 0 7 .1 .1 .1 .5 .5 .5 -1", "t.rad:3: mist 'm': scattering eccentricity outside (-1, 1]");
  std::string many = "void mist m 33";
  for (int i = 0; i < 33; ++i) many += " bulb";
  expectRefused(many + " 0 0", "t.rad:3: mist 'm': too many light sources (at most 32)");
  // The parser refuses the other counts.
  EXPECT_THROW((void)World("void mist m 0 0 4 .1 .1 .1 .5\n"), parser::SceneError);
}

TEST(Mist, ClosedForms) {
  Medium m;
  m.extinction = {1.f, 2.f, 0.f};
  m.albedo = {.5f, 1.f, 0.f};
  const rad::Color t = transmittance(m, .5, false);
  EXPECT_FLOAT_EQ(t[0], static_cast<float>(std::exp(-.5)));
  EXPECT_FLOAT_EQ(t[1], static_cast<float>(std::exp(-1.0)));
  EXPECT_EQ(t[2], 1.f);
  const rad::Color s = transmittance(m, .5, true);  // shadow rays lose the absorbed part only
  EXPECT_FLOAT_EQ(s[0], static_cast<float>(std::exp(-.25)));
  EXPECT_EQ(s[1], 1.f);
  EXPECT_EQ(transmittance(m, 100, false)[0], 0.f);  // beyond exp(-92)
  EXPECT_EQ(henyeyGreenstein4Pi(0, .3), 1.0);
  EXPECT_EQ(henyeyGreenstein4Pi(-.5, .3), 1.0);  // Radiance: a negative g scatters isotropically
  EXPECT_NEAR(henyeyGreenstein4Pi(.5, 1), (1 - .25) / std::pow(.25, 1.5), 1e-12);
  // The phase function integrates to 4 pi over the sphere.
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) sum += henyeyGreenstein4Pi(.7, -1 + 2 * (i + .5) / n) * 2 / n;
  EXPECT_NEAR(sum / 2, 1.0, 1e-3);
  EXPECT_EQ(scatterSampleCount(1, 0), 1);
  EXPECT_EQ(scatterSampleCount(1, .3), 3);
  EXPECT_EQ(scatterSampleCount(100, .1), kMaxScatterSamples);
  EXPECT_DOUBLE_EQ(weightAfter(m, .05), 1.0);  // the least channel (0) decides
  m.extinction = {1.f, 2.f, 3.f};
  EXPECT_DOUBLE_EQ(weightAfter(m, .05), 1.0);
  EXPECT_DOUBLE_EQ(weightAfter(m, .5), std::exp(-.5));
}

}  // namespace
}  // namespace engine
