// The ray calculation on analytic cases (test_world.h's brute-force
// intersector, so that these tests do not depend on the Embree geometry).
#include "engine/shading/shade.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/tracer.h"
#include "engine/shading/test_world.h"
#include "parser/error.h"

namespace engine {
namespace {

using namespace test_world;

// The W-G-M-D highlight of §4.1 step 11, written out again for the checks.
double highlight(double alpha2, const Vec3& l, const Vec3& v, const Vec3& n, double omega, bool flat, double dj = 0) {
  double a2 = alpha2 + (flat ? (1 - dj) * omega / (4 * kPi) : 0);
  const Vec3 h = l - v;
  const double d2 = std::pow(h.dot(n), 2), d3 = h.dot(h);
  return std::exp(-(d3 - d2) / d2 / a2) * d3 / (kPi * d2 * d2 * a2);
}

TEST(Shade, DiffusePlasticUnderDistantSun) {
  const World w(kSun + sunAt({0, 0, 1}) + "void plastic p 0 0 5 .5 .4 .3 0 0\n" + square("p", "floor", -10, -10, 10, 10, 0));
  const auto e = w.engine();
  const double omega = solidAngle(0.5);
  const rad::Color c = traceOnce(e, ray({0, 0, 1}, {0, 0, -1}));
  expectColor(c, .5 * 1e4 * omega / kPi, .4 * 1e4 * omega / kPi, .3 * 1e4 * omega / kPi);
}

TEST(Shade, PlasticHighlightObliqueSunAndAmbientValue) {
  const Vec3 sun = Vec3(1, 0, 1).normalized();
  const World w(kSun + sunAt(sun) + "void plastic p 0 0 5 .5 .5 .5 .05 .1\n" + square("p", "floor", -10, -10, 10, 10, 0));
  RenderOptions o;
  o.ambient_value = {.1f, .2f, .3f};
  const auto e = w.engine(o);
  const double omega = solidAngle(0.5);
  const Vec3 v = Vec3(-1, 0, -1.2).normalized();  // near the mirror direction of the sun
  const Vec3 n(0, 0, 1);
  const double cl = n.dot(sun);
  const double rspec = .05, rdiff = .95;  // rough: no Fresnel; .05 < -st so the gloss is not sampled
  const double spec = rspec * highlight(.01, sun, v, n, omega, true) * cl * omega * 1e4;
  const double diff = .5 * rdiff * cl * omega / kPi * 1e4;
  Sampler s(0, 0);
  const Components comps = e.traceComponents(ray({1, 0, 1.2}, v), s);
  const rad::Color d = comps.radiance[static_cast<int>(ComponentId::direct)];
  expectColor(d, diff + spec, diff + spec, diff + spec);
  // -av is added with the diffuse colour plus the unsampled specular colour.
  const rad::Color a = comps.radiance[static_cast<int>(ComponentId::indirect_diffuse)];
  const double k = .5 * rdiff + rspec;
  expectColor(a, .1 * k, .2 * k, .3 * k);
  const rad::Color total = traceOnce(e, ray({1, 0, 1.2}, v));
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(total[i], comps.total()[i]);
}

TEST(Shade, MetalColouredHighlight) {
  const Vec3 sun = Vec3(1, 0, 2).normalized();
  const World w(kSun + sunAt(sun) + "void metal m 0 0 5 .8 .4 .2 .9 .2\n" + square("m", "floor", -10, -10, 10, 10, 0));
  const auto e = w.engine();
  const double omega = solidAngle(0.5);
  const Vec3 v = Vec3(-1, 0, -2.1).normalized();
  const Vec3 n(0, 0, 1);
  const double cl = n.dot(sun);
  const double f = highlight(.04, sun, v, n, omega, true) * cl * omega * 1e4;
  Sampler s(0, 0);
  const Components comps = e.traceComponents(ray({1, 0, 2.1}, v), s);
  const rad::Color d = comps.radiance[static_cast<int>(ComponentId::direct)];
  const double color[3] = {.8, .4, .2};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d[i], color[i] * .1 * cl * omega / kPi * 1e4 + color[i] * .9 * f, 2e-6 * d[i]);
  // The rough specular ray escapes into an empty sky: black, but traced.
  EXPECT_EQ(comps.radiance[static_cast<int>(ComponentId::indirect_glossy)], rad::Color());
}

TEST(Shade, PureMetalFresnelAndMirrorRay) {
  // A pure specular metal reflects the sky glow with F + C spec (1 - F).
  const World w("void glow skyg 0 0 4 2 2 2 0\nskyg source sky 0 0 4 0 0 1 180\n"
                "void metal m 0 0 5 .8 .4 .2 .9 0\n" + square("m", "floor", -10, -10, 10, 10, 0));
  const auto e = w.engine();
  const Vec3 v = Vec3(-1, 0, -1).normalized();
  const double cosine = -v.z();
  const double fresnel = std::exp(-5.85 * cosine) - 0.00287989916;
  Sampler s(0, 0);
  const Components comps = e.traceComponents(ray({1, 0, 1}, v), s);
  const rad::Color c = comps.radiance[static_cast<int>(ComponentId::indirect_specular)];
  const double color[3] = {.8, .4, .2};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], 2 * (fresnel + color[i] * .9 * (1 - fresnel)), 1e-6);
}

TEST(Shade, TransPureTransmissionAndShadow) {
  // Light below a pure trans sheet: the view ray sees it through C tspec.
  const World w(kSun + sunAt({0, 0, 1}) + "void light below 0 0 3 100 100 100\n" +
                "void trans t 0 0 7 .6 .6 .6 0 0 .5 1\n" + square("t", "sheet", -10, -10, 10, 10, 0) +
                square("below", "lamp", -10, -10, 10, 10, -1) + "void plastic p 0 0 5 .5 .5 .5 0 0\n" +
                square("p", "floor", -10, -10, 10, 10, -2));
  const auto e = w.engine();
  const double omega = solidAngle(0.5);
  const double trans = .5, tspec = trans, rdiff = 1 - trans;
  Sampler s(0, 0);
  const Components comps = e.traceComponents(ray({0, 0, 1}, {0, 0, -1}), s);
  const double through = .6 * tspec * 100;
  const double reflected = .6 * rdiff * omega / kPi * 1e4;
  expectColor(comps.radiance[static_cast<int>(ComponentId::indirect_specular)], through, through, through);
  expectColor(comps.radiance[static_cast<int>(ComponentId::direct)], reflected, reflected, reflected);
}

TEST(Shade, ShadowThroughPureTrans) {
  const World w(kSun + sunAt({0, 0, 1}) + "void trans t 0 0 7 .6 .6 .6 0 0 .5 1\n" +
                square("t", "sheet", -10, -10, 10, 10, 1) + "void plastic p 0 0 5 .5 .5 .5 0 0\n" +
                square("p", "floor", -10, -10, 10, 10, 0));
  const auto e = w.engine();
  const double omega = solidAngle(0.5);
  const rad::Color c = traceOnce(e, ray({0, 0, .5}, {0, 0, -1}));
  const double expected = .5 * omega / kPi * 1e4 * .6 * .5;
  expectColor(c, expected, expected, expected);
}

TEST(Shade, OpaqueBlocksShadow) {
  const World w(kSun + sunAt({0, 0, 1}) + "void plastic p 0 0 5 .5 .5 .5 0 0\n" +
                square("p", "roof", -10, -10, 10, 10, 1) + square("p", "floor", -10, -10, 10, 10, 0));
  EXPECT_EQ(traceOnce(w.engine(), ray({0, 0, .5}, {0, 0, -1})), rad::Color());
}

struct GlassRT {
  double t, r;
};
GlassRT glassFormula(double tn, double n, double c1) {
  const double c2 = std::sqrt(1 - 1 / (n * n) + c1 * c1 / (n * n));
  const double t = std::pow(tn, 1 / c2);
  const double rs = std::pow((c1 - n * c2) / (c1 + n * c2), 2);
  const double rp = std::pow((1 / c1 - n / c2) / (1 / c1 + n / c2), 2);
  const double tr = .5 * (1 - rs) * (1 - rs) * t / (1 - rs * rs * t * t) + .5 * (1 - rp) * (1 - rp) * t / (1 - rp * rp * t * t);
  const double re = .5 * rs * (1 + (1 - 2 * rs) * t * t) / (1 - rs * rs * t * t) +
                   .5 * rp * (1 + (1 - 2 * rp) * t * t) / (1 - rp * rp * t * t);
  return {tr, re};
}

TEST(Shade, GlassNormalAndOblique) {
  const World w("void glow skyg 0 0 4 2 2 2 0\nskyg source sky 0 0 4 0 0 1 180\n"
                "void light below 0 0 3 100 100 100\n"
                "void glass g 0 0 3 .96 .9 .8\n" + square("g", "pane", -10, -10, 10, 10, 0) +
                square("below", "lamp", -10, -10, 10, 10, -1));
  const auto e = w.engine();
  const double tn[3] = {.96, .9, .8};
  for (const Vec3& v : {Vec3(0, 0, -1), Vec3(-1, 0, -1).normalized(), Vec3(-3, 0, -1).normalized()}) {
    Sampler s(0, 0);
    const Components comps = e.traceComponents(ray(Vec3(0, 0, 0) - v, v), s);
    for (int i = 0; i < 3; ++i) {
      const GlassRT g = glassFormula(tn[i], 1.52, -v.z());
      EXPECT_NEAR(comps.radiance[static_cast<int>(ComponentId::glass_transmission)][i], g.t * 100, 1e-5 * g.t * 100);
      EXPECT_NEAR(comps.radiance[static_cast<int>(ComponentId::glass_reflection)][i], g.r * 2, 1e-5 * g.r * 2 + 1e-9);
    }
  }
  // From behind (two-sided) the same pane gives the same numbers.
  Sampler s(0, 0);
  const Components back = e.traceComponents(ray({0, 0, -.5}, {0, 0, 1}), s);
  const GlassRT g = glassFormula(.96, 1.52, 1);
  EXPECT_NEAR(back.radiance[static_cast<int>(ComponentId::glass_transmission)][0], g.t * 2, 1e-5);
}

TEST(Shade, MirrorReflectsAndVirtualSourceLightsFloor) {
  // A lamp facing up, invisible to the floor except through the mirror above.
  const std::string text = "void light lamp 0 0 3 1000 1000 1000\n" + square("lamp", "bulb", 4.9, -.1, 5.1, .1, 1) +
                           "void mirror mir 0 0 3 .9 .8 .7\n" + square("mir", "glass", -10, -10, 10, 10, 3, false) +
                           "void plastic p 0 0 5 .5 .5 .5 0 0\n" + square("p", "floor", -1, -1, 1, 1, 0);
  const World w(text);
  RenderOptions o;
  o.source_subdivision = 0;
  const auto with = w.engine(o);
  o.virtual_relays = 0;
  const auto without = w.engine(o);
  const Vec3 l = Vec3(5, 0, 5).normalized();
  const double omega = l.z() * .04 / 50;  // cos at the image, area, distance^2 to the image
  const double cl = l.z();
  const double color[3] = {.9, .8, .7};
  const rad::Color lit = traceOnce(with, ray({0, 0, .5}, {0, 0, -1}));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(lit[i], .5 * cl * omega / kPi * 1000 * color[i], 1e-5 * lit[i]);
  EXPECT_EQ(traceOnce(without, ray({0, 0, .5}, {0, 0, -1})), rad::Color());
  // Seen in the mirror, the lamp has the mirror's colour.
  Sampler s(0, 0);
  const Vec3 d = (Vec3(5, 0, 1) - Vec3(3, 0, 3)).normalized();
  const Vec3 eye = Vec3(3, 0, 3) - 2 * Vec3(d.x(), 0, -d.z());
  const Components comps = with.traceComponents(ray(eye, Vec3(3, 0, 3) - eye), s);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(comps.radiance[static_cast<int>(ComponentId::mirror)][i], 1000 * color[i], 1e-3);
  // The mirror's back is black.
  EXPECT_EQ(traceOnce(with, ray({0, 0, 4}, {0, 0, -1})), rad::Color());
}

TEST(Shade, EmittersAndBackFaces) {
  const std::string text = "void glow skyg 0 0 4 1 1 1 0\nskyg source sky 0 0 4 0 0 1 180\n"
                           "void light l 0 0 3 10 20 30\n" + square("l", "panel", -1, -1, 1, 1, 0);
  const World w(text);
  const auto e = w.engine();
  expectColor(traceOnce(e, ray({0, 0, 1}, {0, 0, -1})), 10, 20, 30);
  EXPECT_EQ(traceOnce(e, ray({0, 0, -1}, {0, 0, 1})), rad::Color());  // back is black
  RenderOptions o;
  o.back_faces_visible = false;
  expectColor(traceOnce(w.engine(o), ray({0, 0, -1}, {0, 0, 1})), 1, 1, 1);  // skipped: sees the sky
  o = {};
  o.sources_visible = false;
  EXPECT_EQ(traceOnce(w.engine(o), ray({0, 0, 1}, {0, 0, -1})), rad::Color());
  // Over-counting rule: rays with diffuse ancestry see sources as black.
  RayState ambient;
  ambient.kind = RayKind::rambient;
  ambient.diffuse_ancestry = true;
  EXPECT_EQ(traceOnce(e, ray({0, 0, 1}, {0, 0, -1}), ambient), rad::Color());
  // ... but a sky glow (not a direct source) stays visible.
  expectColor(traceOnce(e, ray({5, 5, 1}, {0, 0, 1}), ambient), 1, 1, 1);
}

TEST(Shade, SourcesInvisibleStillLight) {
  const World w(kSun + sunAt({0, 0, 1}) + "void plastic p 0 0 5 .5 .5 .5 0 0\n" + square("p", "floor", -10, -10, 10, 10, 0));
  RenderOptions o;
  o.sources_visible = false;
  const auto e = w.engine(o);
  EXPECT_GT(traceOnce(e, ray({0, 0, 1}, {0, 0, -1}))[0], 0);
  EXPECT_EQ(traceOnce(e, ray({0, 0, 1}, {0, 0, 1})), rad::Color());
  EXPECT_GT(traceOnce(w.engine(), ray({0, 0, 1}, {0, 0, 1}))[0], 1e3);  // the sun itself
}

TEST(Shade, BackFacePlasticTwoSidedOrSkipped) {
  const World w(kSun + sunAt({0, 0, -1}) + "void plastic p 0 0 5 .5 .5 .5 0 0\n" + square("p", "floor", -10, -10, 10, 10, 0));
  const double omega = solidAngle(0.5);
  // Seen from below, lit from below: two-sided by default.
  const double expected = .5 * omega / kPi * 1e4;
  expectColor(traceOnce(w.engine(), ray({0, 0, -1}, {0, 0, 1})), expected, expected, expected);
  RenderOptions o;
  o.back_faces_visible = false;
  EXPECT_EQ(traceOnce(w.engine(o), ray({0, 0, -1}, {0, 0, 1})), rad::Color());
}

TEST(Shade, SphereSourceSolidAngle) {
  const World w("void light l 0 0 3 100 100 100\nl sphere ball 0 0 4 0 0 3 .1\n"
                "void plastic p 0 0 5 .5 .5 .5 0 0\n" + square("p", "floor", -10, -10, 10, 10, 0));
  RenderOptions o;
  o.source_subdivision = 0;
  const rad::Color c = traceOnce(w.engine(o), ray({1, 0, 1}, Vec3(-1, 0, -1)));
  const double omega = kPi * .01 / 9;
  const double expected = .5 * omega / kPi * 100;
  expectColor(c, expected, expected, expected);
}

TEST(Shade, SubdivisionApproachesTheIntegral) {
  // A 2x2 lamp 0.5 above the floor point: one sample is far off, -ds .1 is close.
  const World w("void light l 0 0 3 1 1 1\n" + square("l", "lamp", -1, -1, 1, 1, .5, false) +
                "void plastic p 0 0 5 1 1 1 0 0\n" + square("p", "floor", -3, -3, 3, 3, 0));
  double exact = 0;  // irradiance / pi by a midpoint sum
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = -1 + (i + .5) * 2.0 / n, y = -1 + (j + .5) * 2.0 / n;
      const double d2 = x * x + y * y + .25;
      exact += .25 / (d2 * d2) * (4.0 / n / n);
    }
  exact /= kPi;
  RenderOptions o;
  o.source_subdivision = 0;
  const double one = traceOnce(w.engine(o), ray({0, 0, .2}, {0, 0, -1}))[0];
  o.source_subdivision = .1;
  const double many = traceOnce(w.engine(o), ray({0, 0, .2}, {0, 0, -1}))[0];
  EXPECT_GT(std::abs(one - exact) / exact, .3);
  EXPECT_LT(std::abs(many - exact) / exact, .03);
}

TEST(Shade, SpotlightCone) {
  // Spot pointing straight down with a 60 degree cone.
  const World w("void spotlight s 0 0 7 100 100 100 60 0 0 -1\n" + square("s", "spot", -.05, -.05, .05, .05, 2, false) +
                "void plastic p 0 0 5 .5 .5 .5 0 0\n" + square("p", "floor", -10, -10, 10, 10, 0));
  RenderOptions o;
  o.source_subdivision = 0;
  const auto e = w.engine(o);
  EXPECT_GT(traceOnce(e, ray({0, 0, 1}, {0, 0, -1}))[0], 0);
  EXPECT_EQ(traceOnce(e, ray({3, 0, 1}, {0, 0, -1})), rad::Color());  // 56 degrees off axis
  expectColor(traceOnce(e, ray({0, 0, 1.5}, {0, 0, 1})), 100, 100, 100);
  EXPECT_EQ(traceOnce(e, ray({2, 0, 1.5}, Vec3(-2, 0, .5))), rad::Color());  // seen from outside the cone
}

TEST(Shade, IllumLightsButIsSeenThrough) {
  const World w("void glow skyg 0 0 4 1 1 1 0\nskyg source sky 0 0 4 0 0 1 180\n"
                "void illum win 0 0 3 50 50 50\n" + square("win", "window", -1, -1, 1, 1, 2, false) +
                "void plastic p 0 0 5 .5 .5 .5 0 0\n" + square("p", "floor", -10, -10, 10, 10, 0));
  RenderOptions o;
  o.source_subdivision = 0;
  const auto e = w.engine(o);
  expectColor(traceOnce(e, ray({0, 0, 1}, {0, 0, 1})), 1, 1, 1);  // through the window to the sky
  const double omega = 4.0 / 4.0;  // area / d^2, cos 1
  const double expected = .5 * omega / kPi * 50;
  expectColor(traceOnce(e, ray({0, 0, 1}, {0, 0, -1})), expected, expected, expected);
}

TEST(Shade, GlowProximity) {
  const World w("void glow g 0 0 4 10 10 10 1.5\ng sphere ball 0 0 4 0 0 1 .1\n"
                "void plastic p 0 0 5 .5 .5 .5 0 0\n" + square("p", "floor", -10, -10, 10, 10, 0));
  RenderOptions o;
  o.source_subdivision = 0;
  const auto e = w.engine(o);
  EXPECT_GT(traceOnce(e, ray({0, 0, .5}, {0, 0, -1}))[0], 0);   // within 1.5 of the glow
  EXPECT_EQ(traceOnce(e, ray({5, 0, .5}, {0, 0, -1})), rad::Color());
  expectColor(traceOnce(e, ray({0, 0, 3}, {0, 0, -1})), 10, 10, 10);
}

TEST(Shade, ReflectionLimits) {
  // eye -> mirror A (z=0) -> mirror B (z=2, facing down) -> mirror A ... -> lamp at x=4.
  const std::string text = "void light l 0 0 3 100 100 100\n"
                           "l polygon lamp 0 0 12 4 -1 0 4 -1 2 4 1 2 4 1 0\n"
                           "void mirror m 0 0 3 .5 .5 .5\n" + square("m", "A", -1, -1, 3.9, 1, 0) +
                           square("m", "B", -1, -1, 3.9, 1, 2, false);
  const World w(text);
  // Leaves A at x=0 going (1, 0, 1): hits B at x=2, A at x=4 -> lamp first.
  const Ray r = ray({-.5, 0, .5}, {1, 0, -1});
  RenderOptions o;
  o.max_reflections = 1;
  EXPECT_EQ(traceOnce(w.engine(o), r), rad::Color());
  o.max_reflections = 2;
  expectColor(traceOnce(w.engine(o), r), 25, 25, 25);
  o.min_weight = .3;  // the second reflection has weight .25
  EXPECT_EQ(traceOnce(w.engine(o), r), rad::Color());
  // Russian roulette: unbiased on average.
  o.max_reflections = 0;
  o.min_weight = .4;
  double sum = 0;
  const auto e = w.engine(o);
  for (int i = 0; i < 4000; ++i) {
    Sampler s(1, static_cast<std::uint64_t>(i));
    sum += e.trace(r, {}, s).radiance[0];
  }
  EXPECT_NEAR(sum / 4000, 25, 2.0);
}

TEST(Shade, AdaptiveShadowTestingStaysClose) {
  std::string text = "void light l 0 0 3 10 10 10\nvoid plastic p 0 0 5 .5 .5 .5 0 0\n" +
                     square("p", "floor", -10, -10, 10, 10, 0);
  for (int i = 0; i < 30; ++i) {
    const double x = -3 + .2 * i;
    text += square("l", "lamp" + std::to_string(i), x, -.05, x + .1, .05, 2 + .1 * (i % 7), false);
  }
  const World w(text);
  RenderOptions o;
  o.shadow_threshold = 0;
  const auto all = w.engine(o);
  o.shadow_threshold = .05;
  const auto adaptive = w.engine(o);
  const Ray r = ray({0, 0, 1}, {0, 0, -1});
  const double exact = traceOnce(all, r)[0];
  const double fast = traceOnce(adaptive, r)[0];
  EXPECT_NEAR(fast, exact, .05 * exact);
  EXPECT_LT(adaptive.rayCount(), all.rayCount());
}

TEST(Shade, DeterministicAndComponentsSum) {
  const World w(kSun + sunAt(Vec3(1, 1, 2).normalized()) + "void glow skyg 0 0 4 .3 .3 .5 0\nskyg source sky 0 0 4 0 0 1 180\n"
                "void metal m 0 0 5 .8 .4 .2 .5 .15\n" + square("m", "floor", -10, -10, 10, 10, 0) +
                "void glass g 0 0 3 .9 .9 .9\n" + square("g", "pane", -10, -10, 10, 10, 1));
  RenderOptions o;
  o.specular_threshold = 0;
  o.source_jitter = .7;
  o.ambient_value = {.01f, .01f, .01f};
  const auto e = w.engine(o);
  for (int i = 0; i < 20; ++i) {
    const Ray r = ray({0, 0, 2}, Vec3(.1 * i - 1, .05 * i, -1));
    Sampler a(7, static_cast<std::uint64_t>(i)), b(7, static_cast<std::uint64_t>(i)), c(7, static_cast<std::uint64_t>(i));
    const rad::Color t1 = e.trace(r, {}, a).radiance;
    const rad::Color t2 = e.trace(r, {}, b).radiance;
    EXPECT_EQ(t1, t2);
    const rad::Color sum = e.traceComponents(r, c).total();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sum[k], t1[k], 1e-5 * t1[k]);
  }
}

// Every primitive type renders now (WGMDfunc was the last one refused; the
// message for a refused type is parser/scene_test.cpp's): what is refused
// when the engine is made is a scene it cannot render as asked.
TEST(Shade, ScenesItCannotRenderAreRefusedAtLoad) {
  EXPECT_THROW((void)World("void light l 0 0 3 1 1 1\nl cone c 0 0 0 0 0 1 1 .5\n").engine(), parser::SceneError);
  RenderOptions o;  // Russian roulette needs a weight to promote survivors to
  o.max_reflections = -4;
  o.min_weight = 0;
  EXPECT_THROW((void)World("void plastic p 0 0 5 .5 .5 .5 0 0\n").engine(o), parser::SceneError);
}

TEST(Shade, IrradianceMode) {
  const World w(kSun + sunAt(Vec3(0, 1, 1).normalized()) + "void plastic p 0 0 5 .2 .3 .4 0 0\n" +
                "void glass g 0 0 3 .5 .5 .5\n" + square("g", "pane", -10, -10, 10, 10, .5) +
                square("p", "floor", -10, -10, 10, 10, 0));
  RenderOptions o;
  o.irradiance = true;
  const double omega = solidAngle(0.5);
  // The pane is skipped by the view ray but still filters the shadow ray.
  const GlassRT g = glassFormula(.5, 1.52, std::sqrt(.5));
  const double expected = std::sqrt(.5) * omega * 1e4 * g.t;
  const rad::Color c = traceOnce(w.engine(o), ray({0, 0, 1}, {0, 0, -1}));
  expectColor(c, expected, expected, expected, 1e-5);
}

TEST(Shade, IrradianceModeReplacesEveryOpaqueMaterial) {
  // Under -i the first surface a view ray shades is a white Lambertian of
  // reflectance pi whatever its material: plastic, metal and a mirror all
  // give the irradiance E = L omega cos(theta) of an oblique sun, and -av
  // adds pi times the ambient value.
  const Vec3 sun = Vec3(0, 1, 2).normalized();
  const double omega = solidAngle(0.5);
  const double e = 1e4 * omega * sun.z();
  for (const std::string material :
       {"void plastic m 0 0 5 .2 .3 .4 .05 .1\n", "void metal m 0 0 5 .8 .6 .4 .9 0\n", "void mirror m 0 0 3 .9 .9 .9\n"}) {
    const World w(kSun + sunAt(sun) + material + square("m", "floor", -10, -10, 10, 10, 0));
    RenderOptions o;
    o.irradiance = true;
    o.ambient_value = {.01f, .02f, .03f};
    const rad::Color c = traceOnce(w.engine(o), ray({0, 0, 1}, Vec3(.3, -.2, -1)));
    expectColor(c, e + kPi * .01, e + kPi * .02, e + kPi * .03, 1e-5);
  }
}

TEST(Shade, IrradianceModeReachesAlternatesAndKeepsSources) {
  // rpict checks -i wherever a material is shaded (rayshade()): an illum's
  // alternate measures irradiance too; a light source keeps its radiance.
  const World w(kSun + sunAt({0, 0, 1}) + "void plastic grey 0 0 5 .2 .2 .2 0 0\n" +
                "void illum win 1 grey 0 3 50 50 50\n" + square("win", "window", -1, -1, 1, 1, 2) +
                "void light lamp 0 0 3 7 8 9\n" + square("lamp", "panel", 4, -1, 6, 1, 2));
  RenderOptions o;
  o.irradiance = true;
  const auto e = w.engine(o);
  const double sunlight = 1e4 * solidAngle(0.5);
  expectColor(traceOnce(e, ray({0, 0, 3}, {0, 0, -1})), sunlight, sunlight, sunlight, 1e-5);
  expectColor(traceOnce(e, ray({5, 0, 3}, {0, 0, -1})), 7, 8, 9);
  o.irradiance = false;  // without -i the alternate is grey plastic
  const double grey = .2 * sunlight / kPi;
  expectColor(traceOnce(w.engine(o), ray({0, 0, 3}, {0, 0, -1})), grey, grey, grey, 1e-5);
}

TEST(Tracer, PlasticPlaneOnSceneGeometry) {
  const parser::Scene scene = parser::parseText(kSun + sunAt({0, 0, 1}) + "void plastic p 0 0 5 .5 .4 .3 0 0\n" +
                                                     square("p", "floor", -10, -10, 10, 10, 0),
                                                 "t.rad");
  const Tracer tracer(scene, RenderOptions{});
  Sampler s(0, 0);
  const rad::Color c = tracer.trace(ray({0, 0, 1}, {0, 0, -1}), {}, s).radiance;
  const double k = 1e4 * solidAngle(0.5) / kPi;
  expectColor(c, .5 * k, .4 * k, .3 * k);
  EXPECT_GT(tracer.rayCount(), 1u);
  Sampler s2(0, 0);
  EXPECT_EQ(tracer.traceComponents(ray({0, 0, 1}, {0, 0, -1}), s2).total(), c);
}

TEST(Shade, AftClippingIsBlack) {
  const World w("void glow skyg 0 0 4 1 1 1 0\nskyg source sky 0 0 4 0 0 1 180\n"
                "void glass g 0 0 3 .9 .9 .9\n" + square("g", "pane", -10, -10, 10, 10, 2) +
                "void light l 0 0 3 5 5 5\n" + square("l", "panel", -10, -10, 10, 10, 4, false));
  const auto e = w.engine();
  Ray r = ray({0, 0, 0}, {0, 0, 1});
  EXPECT_GT(traceOnce(e, r)[0], 1);  // through the pane to the panel
  r.tmax = 3;                        // the aft plane lies between them
  EXPECT_EQ(traceOnce(e, r), rad::Color());
  r = ray({0, 0, 5}, {0, 0, 1});
  r.tmax = 100;
  EXPECT_EQ(traceOnce(e, r), rad::Color());  // no sky beyond an aft plane
}

TEST(Shade, AlternateMaterials) {
  // An illum with an alternate looks like the alternate; a mirror with a void
  // alternate is invisible to view rays but still relays its virtual source.
  const World w("void glow skyg 0 0 4 1 1 1 0\nskyg source sky 0 0 4 0 0 1 180\n"
                "void plastic grey 0 0 5 .2 .2 .2 0 0\n"
                "void illum win 1 grey 0 3 50 50 50\n" + square("win", "window", -1, -1, 1, 1, 2, false) +
                "void mirror m 1 void 0 3 .9 .9 .9\n" + square("m", "mir", 4, -1, 6, 1, 0));
  RenderOptions o;
  o.ambient_value = {1, 1, 1};
  const auto e = w.engine(o);
  expectColor(traceOnce(e, ray({0, 0, 1}, {0, 0, 1})), .2, .2, .2);       // the alternate, lit by av only
  expectColor(traceOnce(e, ray({5, 0, 1}, {0, 0, -1})), 0, 0, 0);         // through the mirror: empty below
  RayState ambient;
  ambient.kind = RayKind::rambient;
  ambient.diffuse_ancestry = true;
  expectColor(traceOnce(e, ray({4, 0, 1}, Vec3(1, 0, -1)), ambient), .9, .9, .9);  // indirect rays reflect
}

}  // namespace
}  // namespace engine
