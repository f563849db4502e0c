// The ambient calculation against analytic environments: a stub trace
// function stands in for the tracer.
#include "engine/ambient/ambient.h"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/ambient/ambient_hemisphere.h"

namespace engine {
namespace {

RenderOptions options(double aa, int ad = 512, int as = 0) {
  RenderOptions o;
  o.ambient_bounces = 1;
  o.ambient_accuracy = aa;
  o.ambient_divisions = ad;
  o.ambient_supersamples = as;
  o.ambient_resolution = 1000;
  return o;
}

AmbientQuery floorQuery(const Vec3& p = Vec3::Zero(), double weight = 1.0) {
  AmbientQuery q;
  q.point_world = p;
  q.surface_normal_world = Vec3(0, 0, 1);
  q.shading_normal_world = Vec3(0, 0, 1);
  q.ray_weight = weight;
  return q;
}

// Radiance `f(direction)` from everywhere at distance `distance`.
template <class F>
auto environment(F f, std::atomic<int>* calls = nullptr, double distance = 1.0) {
  return [f, calls, distance](const AmbientSampleRay& r) {
    if (calls) calls->fetch_add(1, std::memory_order_relaxed);
    return AmbientSampleResult{f(r.ray.dir_world), distance, true};
  };
}

// A ceiling at height `h` whose radiance is a + b·x where rays hit it.
auto ceiling(double h, double a, double b, std::atomic<int>* calls = nullptr) {
  return [=](const AmbientSampleRay& r) {
    if (calls) calls->fetch_add(1, std::memory_order_relaxed);
    const double t = (h - r.ray.origin_world.z()) / r.ray.dir_world.z();
    const double x = r.ray.origin_world.x() + t * r.ray.dir_world.x();
    const float l = static_cast<float>(a + b * x);
    return AmbientSampleResult{rad::Color(l, l, l), t, true};
  };
}

constexpr double kSceneSize = 10.0;
const Vec3 kSceneMin(-5, -5, -5);

void expectColorNear(const rad::Color& got, const rad::Color& want, double rel) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], rel * std::abs(want[c]) + 1e-7) << "channel " << c;
}

TEST(AmbientHemisphere, ConcentricMapStaysInDiskAndCoversIt) {
  double x, y, area_in_half = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      squareToDisk((i + 0.5) / n, (j + 0.5) / n, x, y);
      ASSERT_LE(x * x + y * y, 1.0 + 1e-12);
      if (x * x + y * y < 0.25) area_in_half += 1.0 / (n * n);
    }
  EXPECT_NEAR(area_in_half, 0.25, 0.01);  // area preserving: r < 1/2 is a quarter
}

TEST(Ambient, UniformRadianceMonteCarloIsExact) {
  const AmbientCalculator calc(options(0.0), kSceneSize, kSceneMin);
  const rad::Color l(0.3f, 0.5f, 0.7f);
  std::atomic<int> calls{0};
  Sampler s(1, 2);
  expectColorNear(calc.ambient(floorQuery(), s, environment([&](const Vec3&) { return l; }, &calls)), l, 1e-5);
  EXPECT_EQ(calls.load(), 23 * 23);  // (int)(sqrt(512) + .5)
  EXPECT_EQ(calc.cacheSize(), 0u);
}

TEST(Ambient, UniformRadianceCachedIsExactAndReused) {
  const AmbientCalculator calc(options(0.2), kSceneSize, kSceneMin);
  const rad::Color l(0.3f, 0.5f, 0.7f);
  std::atomic<int> calls{0};
  Sampler s(1, 2);
  auto env = environment([&](const Vec3&) { return l; }, &calls);
  expectColorNear(calc.ambient(floorQuery(), s, env), l, 1e-5);
  EXPECT_EQ(calc.cacheSize(), 1u);
  const int first = calls.load();
  expectColorNear(calc.ambient(floorQuery(Vec3(1e-3, 0, 0)), s, env), l, 1e-5);
  EXPECT_EQ(calls.load(), first);  // interpolated, nothing traced
}

TEST(Ambient, CosineLobeMatchesItsIntegral) {
  // L = max(0, d·axis): axis = normal gives ∫cos²/π = 2/3; a tangent axis
  // gives 2/(3π).
  const AmbientCalculator calc(options(0.0, 8192), kSceneSize, kSceneMin);
  Sampler s(7, 3);
  auto lobe = [](Vec3 axis) {
    return [axis](const Vec3& d) {
      const float v = static_cast<float>(std::max(0.0, d.dot(axis)));
      return rad::Color(v, v, v);
    };
  };
  EXPECT_NEAR(calc.ambient(floorQuery(), s, environment(lobe(Vec3(0, 0, 1))))[0], 2.0 / 3.0, 2e-3);
  EXPECT_NEAR(calc.ambient(floorQuery(), s, environment(lobe(Vec3(1, 0, 0))))[0], 2.0 / (3.0 * std::numbers::pi),
              2e-3);
}

TEST(Ambient, BackSideSamplesTheOtherHemisphere) {
  const AmbientCalculator calc(options(0.0), kSceneSize, kSceneMin);
  Sampler s(1, 1);
  AmbientQuery q = floorQuery();
  q.shading_normal_world = Vec3(0, 0, -1);  // diffuse transmission: ambient(-n)
  const auto below = [](const AmbientSampleRay& r) {
    EXPECT_TRUE(r.transmitted);
    EXPECT_LT(r.ray.dir_world.z(), 0.0);
    return AmbientSampleResult{rad::Color(1, 1, 1), 1.0, true};
  };
  EXPECT_NEAR(calc.ambient(q, s, below)[0], 1.0, 1e-6);
}

TEST(Ambient, InterpolationReusesWithinTheRadiusAndComputesBeyond) {
  const AmbientCalculator calc(options(0.2), kSceneSize, kSceneMin);
  std::atomic<int> calls{0};
  auto env = ceiling(0.3, 1.0, 0.0, &calls);
  Sampler s(3, 4);
  calc.ambient(floorQuery(), s, env);
  ASSERT_EQ(calc.cacheSize(), 1u);
  const AmbientRecord rec = calc.records()[0];
  EXPECT_GT(rec.radius_world[0], calc.minRadius() * 0.999);
  EXPECT_LE(rec.radius_world[1], calc.maxRadius() * 1.001);
  // Under a uniform infinite ceiling the irradiance is flat: no curvature,
  // so the record gets the largest radius.
  EXPECT_NEAR(rec.radius_world[0], calc.maxRadius(), 1e-6 * calc.maxRadius());
  const int after_first = calls.load();
  const Vec3 u = rec.u_axis.cast<double>(), v = rec.v_axis.cast<double>();
  calc.ambient(floorQuery(0.5 * 0.2 * rec.radius_world[0] * u), s, env);
  calc.ambient(floorQuery(0.5 * 0.2 * rec.radius_world[1] * v), s, env);
  EXPECT_EQ(calls.load(), after_first);
  EXPECT_EQ(calc.cacheSize(), 1u);
  calc.ambient(floorQuery(1.5 * 0.2 * rec.radius_world[1] * u), s, env);
  EXPECT_GT(calls.load(), after_first);
  EXPECT_EQ(calc.cacheSize(), 2u);
  // A surface facing elsewhere never uses the floor's record.
  AmbientQuery wall = floorQuery();
  wall.surface_normal_world = wall.shading_normal_world = Vec3(1, 0, 0);
  const int before_wall = calls.load();
  calc.ambient(wall, s, [&](const AmbientSampleRay& r) { return env(r); });
  EXPECT_GT(calls.load(), before_wall);
}

// The edge term's analytic gradient and tangent-plane Hessian against
// central differences, at random edges and viewpoints.
TEST(AmbientHemisphere, EdgeTermDerivativesMatchFiniteDifferences) {
  Sampler s(11, 0);
  auto rnd = [&]() -> Vec3 { return Vec3(s.next1D(), s.next1D(), s.next1D()) * 2.0 - Vec3::Ones(); };
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 a = rnd() + Vec3(0, 0, 2), b = rnd() + Vec3(0, 0, 2), x = 0.3 * rnd();
    const Vec3 n = rnd().normalized();
    Vec3 u, v;
    orthonormalBasis(n, u, v);
    const EdgeDerivatives d = edgeTermDerivatives(a, b, x, n, u, v);
    const double h = 1e-5;
    for (int k = 0; k < 3; ++k) {
      Vec3 dx = Vec3::Zero();
      dx[k] = h;
      const double num = (edgeTermDerivatives(a, b, x + dx, n, u, v).term -
                          edgeTermDerivatives(a, b, x - dx, n, u, v).term) / (2 * h);
      EXPECT_NEAR(d.grad[k], num, 1e-6 * (1.0 + std::abs(num))) << "trial " << trial << " axis " << k;
    }
    // H(w1, w2) = w1 · ∇(∇T · w2), differentiated along w1.
    auto second = [&](const Vec3& w1, const Vec3& w2) {
      return (edgeTermDerivatives(a, b, x + h * w1, n, u, v).grad.dot(w2) -
              edgeTermDerivatives(a, b, x - h * w1, n, u, v).grad.dot(w2)) / (2 * h);
    };
    const double xx = second(u, u), xy = second(u, v), yx = second(v, u), yy = second(v, v);
    const double scale = 1.0 + std::abs(xx) + std::abs(yy);
    EXPECT_NEAR(d.hess.xx, xx, 1e-5 * scale) << "trial " << trial;
    EXPECT_NEAR(d.hess.yy, yy, 1e-5 * scale) << "trial " << trial;
    EXPECT_NEAR(d.hess.xy, 0.5 * (xy + yx), 1e-5 * scale) << "trial " << trial;
  }
}

// Radiance 5's radii: midway between two dark walls the irradiance has no
// gradient across the corridor (symmetry) but is curved there, so the
// record's short axis points at the walls and its radius comes from the
// curvature alone; without the walls the neighbourhood is flat.
TEST(Ambient, RadiiFollowTheCurvatureOfTheIrradiance) {
  auto corridor = [](double half_width) {
    return [half_width](const AmbientSampleRay& r) {
      const Vec3& o = r.ray.origin_world;
      const Vec3& d = r.ray.dir_world;
      const double t_ceiling = (1.0 - o.z()) / d.z();
      const double t_wall = d.x() != 0 ? ((d.x() > 0 ? half_width : -half_width) - o.x()) / d.x() : 1e30;
      const bool wall = t_wall < t_ceiling;
      const float l = wall ? 0.0f : 1.0f;
      return AmbientSampleResult{rad::Color(l, l, l), wall ? t_wall : t_ceiling, true};
    };
  };
  RenderOptions o = options(0.2);
  o.ambient_resolution = 100;  // maxarad 2, well above the corridor's scale
  const AmbientCalculator open(o, kSceneSize, kSceneMin), walled(o, kSceneSize, kSceneMin);
  Sampler s1(5, 6), s2(5, 6);
  open.ambient(floorQuery(), s1, corridor(1e9));
  walled.ambient(floorQuery(), s2, corridor(0.3));
  ASSERT_EQ(open.cacheSize(), 1u);
  ASSERT_EQ(walled.cacheSize(), 1u);
  const AmbientRecord flat = open.records()[0], mid = walled.records()[0];
  EXPECT_NEAR(flat.radius_world[0], open.maxRadius(), 1e-6);
  EXPECT_LT(std::abs(mid.position_gradient[0]) * mid.radius_world[0], 0.5);  // not the gradient's limit
  EXPECT_LT(mid.radius_world[0], 0.6 * flat.radius_world[0]);
  EXPECT_GT(mid.radius_world[0], open.minRadius());
  EXPECT_LE(mid.radius_world[0], mid.radius_world[1]);
  EXPECT_GT(std::abs(mid.u_axis.x()), 0.9);  // short axis across the corridor
}

// A floor under a far ceiling with a curb (a wall of height `curb_height`)
// along x = `curb_x`: radiance 1 everywhere, so the irradiance is flat and
// the records get the largest radius, but rim samples towards +x meet the
// curb inside the record's reach.
auto curbedFloor(double curb_x, double curb_height) {
  return [=](const AmbientSampleRay& r) {
    const Vec3& o = r.ray.origin_world;
    const Vec3& d = r.ray.dir_world;
    double t = (100.0 - o.z()) / d.z();
    if (d.x() != 0.0) {
      const double tc = (curb_x - o.x()) / d.x();
      if (tc > 0 && tc < t && o.z() + tc * d.z() < curb_height) t = tc;
    }
    return AmbientSampleResult{rad::Color(1, 1, 1), t, true};
  };
}

RenderOptions curbOptions() {
  RenderOptions o = options(0.2);
  o.ambient_resolution = 100;  // minarad 0.1, maxarad 2: a reach of 0.4 at -aa 0.2
  return o;
}

TEST(AmbientLeak, CorralFlagsTheAzimuthsOfANearOccluderOnly) {
  const AmbientCalculator open(curbOptions(), kSceneSize, kSceneMin), curbed(curbOptions(), kSceneSize, kSceneMin);
  Sampler s1(7, 8), s2(7, 8);
  open.ambient(floorQuery(), s1, curbedFloor(1e6, 0.1));
  curbed.ambient(floorQuery(), s2, curbedFloor(0.2, 0.1));
  ASSERT_EQ(open.cacheSize(), 1u);
  ASSERT_EQ(curbed.cacheSize(), 1u);
  EXPECT_EQ(open.records()[0].corral, 0u);
  const AmbientRecord rec = curbed.records()[0];
  ASSERT_NE(rec.corral, 0u);
  // Every flagged sector lies within the curb's half-plane seen from the
  // record (azimuths of +x ± 90°, plus the sectors' half-width of slack).
  const double curb_azimuth = std::atan2(rec.v_axis.x(), rec.u_axis.x());
  for (int k = 0; k < 32; ++k) {
    if (!((rec.corral >> k) & 1u)) continue;
    const double mid = (k + 0.5) * std::numbers::pi / 16;
    const double off = std::abs(std::remainder(mid - curb_azimuth, 2 * std::numbers::pi));
    EXPECT_LT(off, std::numbers::pi / 2 + std::numbers::pi / 16) << "sector " << k;
  }
  // The sector straight towards the curb is flagged.
  double toward = curb_azimuth < 0 ? curb_azimuth + 2 * std::numbers::pi : curb_azimuth;
  EXPECT_TRUE((rec.corral >> static_cast<int>(toward * 16 / std::numbers::pi)) & 1u);
}

TEST(AmbientLeak, TheTestRayRisesTwentyDegreesOverTheRecord) {
  AmbientRecord rec;
  rec.setAxes(Vec3(0, 0, 1), Vec3(1, 0, 0));
  rec.corral = 1u;  // sector 0 only: azimuths [0, π/16) from +x
  int calls = 0;
  Vec3 seen_dir = Vec3::Zero();
  double seen_length = 0;
  auto wall = [&](const Vec3& origin, const Vec3& dir, double length) {
    ++calls;
    seen_dir = dir;
    seen_length = length;
    EXPECT_NEAR((origin - Vec3(0.3, 0.01, 0)).norm(), 0.0, 1e-12);
    return true;
  };
  EXPECT_TRUE(ambientLeaks(rec, Vec3(0.3, 0.01, 0), Vec3(0, 0, 1), wall));
  ASSERT_EQ(calls, 1);
  EXPECT_NEAR(seen_dir.norm(), 1.0, 1e-12);
  EXPECT_NEAR(seen_dir.z(), std::sin(20.0 * std::numbers::pi / 180), 1e-6);  // 20° above P's plane
  const Vec3 end = Vec3(0.3, 0.01, 0) + seen_length * seen_dir;
  EXPECT_NEAR(end.x(), 0.0, 1e-9);  // ends straight above the record
  EXPECT_NEAR(end.y(), 0.0, 1e-9);
  // The normal's orientation does not matter (Radiance passes the raw one).
  EXPECT_TRUE(ambientLeaks(rec, Vec3(0.3, 0.01, 0), Vec3(0, 0, -1), wall));
  EXPECT_EQ(calls, 2);
  // No wall: usable. Another azimuth (not flagged): not even tested.
  EXPECT_FALSE(ambientLeaks(rec, Vec3(0.3, 0.01, 0), Vec3(0, 0, 1), [](const Vec3&, const Vec3&, double) {
    return false;
  }));
  EXPECT_FALSE(ambientLeaks(rec, Vec3(-0.3, 0.01, 0), Vec3(0, 0, 1), wall));
  EXPECT_EQ(calls, 2);
}

TEST(AmbientLeak, ARecordIsNotUsedAcrossTheWallItFlagged) {
  const auto env = curbedFloor(0.12, 0.1);
  // The wall test of the same curb: does origin + t dir, 0 < t < length, cross it below its top?
  const auto curb = [](const Vec3& o, const Vec3& d, double length) {
    if (d.x() == 0.0) return false;
    const double t = (0.12 - o.x()) / d.x();
    return t > 0 && t < length && o.z() + t * d.z() < 0.1;
  };
  const LeakTestFn leak_test(curb);
  const Vec3 across(0.18, 0, 0), near_side(-0.05, 0, 0);
  for (const bool guarded : {false, true}) {
    const AmbientCalculator calc(curbOptions(), kSceneSize, kSceneMin);
    Sampler s(9, 10);
    const LeakTestFn* test = guarded ? &leak_test : nullptr;
    calc.ambient(floorQuery(), s, env, nullptr, test);
    ASSERT_EQ(calc.cacheSize(), 1u);
    ASSERT_NE(calc.records()[0].corral, 0u);
    const AmbientRecord rec = calc.records()[0];  // records() returns a copy
    const double du = across.dot(rec.u_axis.cast<double>()) / rec.radius_world[0];
    const double dv = across.dot(rec.v_axis.cast<double>()) / rec.radius_world[1];
    ASSERT_LT(du * du + dv * dv, 0.2 * 0.2) << rec.radius_world[0] << " " << rec.radius_world[1];  // within reach
    calc.ambient(floorQuery(near_side), s, env, nullptr, test);
    EXPECT_EQ(calc.cacheSize(), 1u) << "same side of the curb: reused";
    calc.ambient(floorQuery(across), s, env, nullptr, test);
    EXPECT_EQ(calc.cacheSize(), guarded ? 2u : 1u) << (guarded ? "guarded" : "unguarded");
  }
}

TEST(Ambient, PositionGradientFollowsALinearField) {
  // Ceiling radiance a + b·x at height h: the floor's E/π is exactly a + b·x.
  const double h = 0.5, a = 1.0, b = 0.4;
  RenderOptions o = options(0.3, 2048);
  o.ambient_resolution = 20;  // large radii so that the test points are reused
  const AmbientCalculator calc(o, kSceneSize, kSceneMin);
  Sampler s(11, 5);
  calc.ambient(floorQuery(), s, ceiling(h, a, b));
  ASSERT_EQ(calc.cacheSize(), 1u);
  const AmbientRecord rec = calc.records()[0];
  const Vec3 grad = rec.position_gradient[0] * rec.u_axis.cast<double>() + rec.position_gradient[1] * rec.v_axis.cast<double>();
  // Each triangle of the mesh carries its farthest vertex's value, as in
  // Radiance: under a flat ceiling that is the outer vertex, so a smooth
  // trend comes out steeper than it is (1.26x here), never flatter.
  EXPECT_GT(grad.x(), 0.99 * b / a);
  EXPECT_LT(grad.x(), 1.35 * 0.99 * b / a);
  EXPECT_NEAR(grad.y(), 0.0, 0.1 * b / a);
  // Interpolating near the record: much closer to the truth than the record's value.
  const double dx = 0.5 * 0.3 * rec.radius_world[0];
  std::atomic<int> calls{0};
  const double got = calc.ambient(floorQuery(Vec3(dx, 0, 0)), s, ceiling(h, a, b, &calls))[0];
  EXPECT_EQ(calls.load(), 0);
  const double truth = a + b * dx, plain = rec.value[0];
  EXPECT_LT(std::abs(got - truth), 0.3 * std::abs(plain - truth)) << got << " " << truth << " " << plain;
}

TEST(Ambient, RotationalGradientImprovesTiltedNormals) {
  // L = max(0, d·axis) with the axis leaning towards +x; a bump-mapped
  // normal tilted towards +x sees more of it.
  const Vec3 axis = Vec3(1, 0, 1).normalized();
  auto lobe = [axis](const Vec3& d) {
    const float v = static_cast<float>(std::max(0.0, d.dot(axis)));
    return rad::Color(v, v, v);
  };
  const double tilt = 0.15;
  const Vec3 n_tilted(std::sin(tilt), 0, std::cos(tilt));
  // Truth by quadrature over the tilted hemisphere.
  double truth = 0;
  {
    Vec3 tu, tv;
    orthonormalBasis(n_tilted, tu, tv);
    const int m = 400;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        double x, y;
        squareToDisk((i + 0.5) / m, (j + 0.5) / m, x, y);
        const Vec3 d = x * tu + y * tv + std::sqrt(std::max(0.0, 1 - x * x - y * y)) * n_tilted;
        truth += lobe(d)[0];
      }
    truth /= m * m;
  }
  const AmbientCalculator calc(options(0.0, 8192), kSceneSize, kSceneMin);
  AmbientQuery q = floorQuery();
  Sampler s(5, 5);
  const double flat = calc.ambient(q, s, environment(lobe))[0];
  q.shading_normal_world = n_tilted;
  const double rotated = calc.ambient(q, s, environment(lobe))[0];
  EXPECT_LT(std::abs(rotated - truth), 0.3 * std::abs(flat - truth)) << flat << " " << rotated << " " << truth;
}

TEST(Ambient, FallbackRules) {
  RenderOptions o = options(0.2);
  o.ambient_value = {0.1f, 0.2f, 0.3f};
  Sampler s(1, 1);
  int calls = 0;
  auto env = [&](const AmbientSampleRay&) {
    ++calls;
    return AmbientSampleResult{rad::Color(1, 1, 1), 1.0, true};
  };
  {
    RenderOptions ab0 = o;
    ab0.ambient_bounces = 0;
    const AmbientCalculator calc(ab0, kSceneSize, kSceneMin);
    EXPECT_EQ(calc.ambient(floorQuery(), s, env), o.ambient_value);
  }
  {
    const AmbientCalculator calc(o, kSceneSize, kSceneMin);
    AmbientQuery deep = floorQuery();
    deep.ambient_depth = 1;  // depth >= -ab
    EXPECT_EQ(calc.ambient(deep, s, env), o.ambient_value);
    AmbientQuery excluded = floorQuery();
    excluded.excluded = true;
    EXPECT_EQ(calc.ambient(excluded, s, env), o.ambient_value);
    EXPECT_EQ(calls, 0);
  }
  {
    RenderOptions ad0 = o;
    ad0.ambient_divisions = 0;
    const AmbientCalculator calc(ad0, kSceneSize, kSceneMin);
    EXPECT_EQ(calc.ambient(floorQuery(), s, env), o.ambient_value);
  }
  // -aw: geometric blend of av with the cached values × 0.5.
  auto record_with = [](float value, float x) {
    AmbientRecord r;
    r.position_world = {x, 0, 0};
    r.setAxes(Vec3(0, 0, 1), Vec3(1, 0, 0));
    r.radius_world = {0.1f, 0.1f};
    r.value = {value, value, value};
    return r;
  };
  {
    RenderOptions aw = o;
    aw.ambient_value_weight = 3;
    const AmbientCalculator calc(aw, kSceneSize, kSceneMin);
    AmbientQuery deep = floorQuery();
    deep.ambient_depth = 5;
    EXPECT_EQ(calc.ambient(deep, s, env), o.ambient_value);  // nothing cached yet
    calc.addRecord(record_with(0.4f, 0.f));
    calc.addRecord(record_with(0.9f, 1.f));
    const double l = rad::brightness(o.ambient_value);
    const double expected =
        std::exp((std::log(l) * 3 + std::log(0.4) + std::log(0.9) + 2 * std::log(0.5)) / 5) / l;
    expectColorNear(calc.ambient(deep, s, env), o.ambient_value * static_cast<float>(expected), 1e-5);
  }
  {
    RenderOptions black = o;
    black.ambient_value = {0, 0, 0};
    black.ambient_value_weight = 1;
    const AmbientCalculator calc(black, kSceneSize, kSceneMin);
    calc.addRecord(record_with(0.4f, 0.f));
    calc.addRecord(record_with(0.9f, 1.f));
    AmbientQuery deep = floorQuery();
    deep.ambient_depth = 5;
    const float grey = static_cast<float>(std::exp((std::log(0.4) + std::log(0.9)) / 2 + std::log(0.5)));
    expectColorNear(calc.ambient(deep, s, env), rad::Color(grey, grey, grey), 1e-5);
  }
}

TEST(Ambient, LevelRulesDecideWhichRecordsAreUsable) {
  RenderOptions o = options(0.2);
  o.ambient_bounces = 3;
  const AmbientCalculator calc(o, kSceneSize, kSceneMin);
  AmbientRecord deep;
  deep.position_world = {0, 0, 0};
  deep.setAxes(Vec3(0, 0, 1), Vec3(1, 0, 0));
  deep.radius_world = {1, 1};
  deep.level = 1;
  deep.weight = 0.5f;
  deep.value = {2, 2, 2};
  calc.addRecord(deep);
  std::atomic<int> calls{0};
  auto env = environment([](const Vec3&) { return rad::Color(1, 1, 1); }, &calls);
  Sampler s(1, 1);
  AmbientQuery q = floorQuery();
  q.ambient_depth = 1;
  q.ray_weight = 0.5;
  EXPECT_NEAR(calc.ambient(q, s, env)[0], 2.0, 1e-6);  // same level, weight OK
  EXPECT_EQ(calls.load(), 0);
  q.ambient_depth = 2;
  q.ray_weight = 0.25;
  EXPECT_NEAR(calc.ambient(q, s, env)[0], 2.0, 1e-6);  // deeper rays use shallower records
  EXPECT_EQ(calls.load(), 0);
  q.ambient_depth = 1;
  q.ray_weight = 0.6;  // more important than the record was computed for
  EXPECT_NEAR(calc.ambient(q, s, env)[0], 1.0, 1e-6);
  EXPECT_GT(calls.load(), 0);
  calls = 0;
  q.ambient_depth = 0;
  q.ray_weight = 1;
  EXPECT_NEAR(calc.ambient(q, s, env)[0], 1.0, 1e-6);  // eye rays never use level-1 records
  EXPECT_GT(calls.load(), 0);
}

TEST(Ambient, LightRaysGetFewerDivisionsAboveMinWeight) {
  RenderOptions o = options(0.0, 512);
  o.min_weight = 0.01;
  const AmbientCalculator calc(o, kSceneSize, kSceneMin);
  Sampler s(1, 1);
  AmbientQuery q = floorQuery(Vec3::Zero(), 0.5);
  q.coefficient = {0.5f, 0.5f, 0.5f};
  int calls = 0;
  double min_child_weight = 1;
  auto env = [&](const AmbientSampleRay& r) {
    ++calls;
    min_child_weight = std::min(min_child_weight, r.parent_weight * std::max({r.coefficient[0], r.coefficient[1], r.coefficient[2]}));
    return AmbientSampleResult{rad::Color(1, 1, 1), 1.0, true};
  };
  calc.ambient(q, s, env);
  // cap: w = 0.5·0.8·0.5/(512·0.01) ⇒ n = (int)(sqrt(512 w) + .5) = 4
  EXPECT_EQ(calls, 16);
  EXPECT_GE(min_child_weight, o.min_weight);
}

TEST(Ambient, RefusedSamplesGiveAValueThatIsNotCached) {
  const AmbientCalculator calc(options(0.2), kSceneSize, kSceneMin);
  Sampler s(1, 1);
  int calls = 0;
  auto half = [&](const AmbientSampleRay& r) {
    ++calls;
    return AmbientSampleResult{rad::Color(1, 1, 1), 1.0, r.ray.dir_world.x() > 0};
  };
  const double a = calc.ambient(floorQuery(), s, half)[0];
  EXPECT_GT(a, 0.3);
  EXPECT_LT(a, 0.7);
  EXPECT_EQ(calc.cacheSize(), 0u);
  auto none = [](const AmbientSampleRay&) { return AmbientSampleResult{}; };
  RenderOptions o = options(0.2);
  o.ambient_value = {0.25f, 0.25f, 0.25f};
  const AmbientCalculator calc2(o, kSceneSize, kSceneMin);
  EXPECT_EQ(calc2.ambient(floorQuery(), s, none), o.ambient_value);
}

// A room-like stub: floor and ceiling planes with radiance varying in x and y.
AmbientSampleResult roomSample(const AmbientSampleRay& r) {
  const double h = r.ray.dir_world.z() > 0 ? 1.0 : -1.0;
  const double t = std::abs((h - r.ray.origin_world.z()) / r.ray.dir_world.z());
  const Vec3 p = r.ray.origin_world + t * r.ray.dir_world;
  const float l = static_cast<float>(1.0 + 0.5 * std::sin(3 * p.x()) * std::cos(2 * p.y()));
  return {rad::Color(l, 0.5f * l, 0.25f * l), t, true};
}

std::vector<rad::Color> renderFloor(const AmbientCalculator& calc, bool parallel) {
  const int n = 48;
  std::vector<rad::Color> out(n * n);
  auto one = [&](int k) {
    Sampler s(0, static_cast<std::uint64_t>(k));
    const Vec3 p(-2.0 + 4.0 * (k % n) / n, -2.0 + 4.0 * (k / n) / n, 0.0);
    out[k] = calc.ambient(floorQuery(p), s, roomSample);
  };
  if (parallel)
    tbb::parallel_for(0, n * n, one);
  else
    for (int k = 0; k < n * n; ++k) one(k);
  return out;
}

TEST(Ambient, OneThreadIsRepeatable) {
  const AmbientCalculator a(options(0.15), kSceneSize, kSceneMin), b(options(0.15), kSceneSize, kSceneMin);
  EXPECT_EQ(renderFloor(a, false), renderFloor(b, false));
  EXPECT_EQ(a.cacheSize(), b.cacheSize());
  EXPECT_GT(a.cacheSize(), 10u);
}

TEST(Ambient, ParallelQueriesShareTheCacheSafely) {
  const AmbientCalculator serial(options(0.15), kSceneSize, kSceneMin);
  const AmbientCalculator parallel(options(0.15), kSceneSize, kSceneMin);
  const auto want = renderFloor(serial, false);
  const auto got = renderFloor(parallel, true);
  double max_rel = 0;
  for (std::size_t k = 0; k < got.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(std::isfinite(got[k][c]));
      max_rel = std::max(max_rel, double(std::abs(got[k][c] - want[k][c]) / want[k][c]));
    }
  // Different records, same field: values agree to the interpolation error.
  EXPECT_LT(max_rel, 0.25);
  EXPECT_GT(parallel.cacheSize(), serial.cacheSize() / 2);
  EXPECT_LT(parallel.cacheSize(), serial.cacheSize() * 2);
  EXPECT_GT(parallel.memoryBytes(), parallel.cacheSize() * sizeof(AmbientRecord));
}

// The floor in rows of 48 points, one task a row, through runTasks on
// `threads` threads: the values and the records' order.
struct TaskFill {
  std::vector<rad::Color> values;
  std::vector<AmbientRecord> records;
};
TaskFill renderFloorInTasks(const RenderOptions& o, int threads) {
  const AmbientCalculator calc(o, kSceneSize, kSceneMin);
  const int n = 48;
  TaskFill out;
  out.values.resize(n * n);
  tbb::task_arena arena(threads);
  arena.execute([&] {
    calc.runTasks(n, [&](std::size_t row) {
      for (int x = 0; x < n; ++x) {
        const int k = static_cast<int>(row) * n + x;
        Sampler s(0, static_cast<std::uint64_t>(k));
        const Vec3 p(-2.0 + 4.0 * x / n, -2.0 + 4.0 * static_cast<double>(row) / n, 0.0);
        out.values[k] = calc.ambient(floorQuery(p), s, roomSample);
      }
    });
  });
  out.records = calc.records();
  return out;
}

TEST(Ambient, TasksFillTheCacheInTheSameOrderWhateverTheThreads) {
  const TaskFill one = renderFloorInTasks(options(0.15), 1);
  ASSERT_GT(one.records.size(), 10u);
  for (int threads : {2, 4}) {
    const TaskFill many = renderFloorInTasks(options(0.15), threads);
    EXPECT_EQ(many.values, one.values) << threads << " threads";
    ASSERT_EQ(many.records.size(), one.records.size()) << threads << " threads";
    for (std::size_t i = 0; i < one.records.size(); ++i) {
      EXPECT_EQ(many.records[i].position_world, one.records[i].position_world) << "record " << i;
      EXPECT_EQ(many.records[i].value, one.records[i].value) << "record " << i;
    }
  }
  // Records are published in task order: a wave's first task (row 0, alone
  // in the first wave) made the first records, from the row's first point on.
  EXPECT_FLOAT_EQ(one.records.front().position_world[0], -2.f);
  EXPECT_FLOAT_EQ(one.records.front().position_world[1], -2.f);
  // The old fill (-ao-) on one thread is the same plain loop over the rows,
  // each record published at once: its own picture, close to this one.
  RenderOptions fast = options(0.15);
  fast.ambient_ordered_fill = false;
  const TaskFill plain = renderFloorInTasks(fast, 1);
  EXPECT_NE(plain.records.size(), 0u);
  for (std::size_t k = 0; k < one.values.size(); ++k)
    EXPECT_NEAR(plain.values[k][0], one.values[k][0], 0.25 * one.values[k][0]) << k;
}

TEST(Ambient, ATaskSeesItsOwnRecordsButNotThoseOfItsWave) {
  const AmbientCalculator calc(options(0.2), kSceneSize, kSceneMin);
  const rad::Color l(0.3f, 0.5f, 0.7f);
  std::atomic<int> calls{0};
  auto env = environment([&](const Vec3&) { return l; }, &calls);
  // Waves of 1, then 2 tasks: task 0 alone; tasks 1 and 2 together, each
  // computing the same point (neither sees the other's record), each
  // reusing its own record for a second, nearby point.
  std::vector<int> traced(3);
  calc.runTasks(3, [&](std::size_t k) {
    Sampler s(1, k);
    const Vec3 p = k == 0 ? Vec3(-3, 0, 0) : Vec3(3, 0, 0);
    const int before = calls.load();
    calc.ambient(floorQuery(p), s, env);
    calc.ambient(floorQuery(p + Vec3(1e-3, 0, 0)), s, env);
    traced[k] = calls.load() - before;  // exact only if the tasks ran one at a time; > 0 either way
  });
  EXPECT_EQ(calc.cacheSize(), 3u);  // one record a task: task 2 could not use task 1's
  const std::vector<AmbientRecord> records = calc.records();
  EXPECT_FLOAT_EQ(records[0].position_world[0], -3.f);
  EXPECT_FLOAT_EQ(records[1].position_world[0], 3.f);
  EXPECT_FLOAT_EQ(records[2].position_world[0], 3.f);
  for (int k = 0; k < 3; ++k) EXPECT_GT(traced[k], 0) << "task " << k;
  // After the wave the shared cache serves everyone.
  Sampler s(9, 9);
  const int before = calls.load();
  calc.ambient(floorQuery(Vec3(3, 0, 0)), s, env);
  EXPECT_EQ(calls.load(), before);
}

TEST(Ambient, FrozenCacheComputesWithoutStoring) {
  AmbientCalculator calc(options(0.2), kSceneSize, kSceneMin);
  calc.setFrozen(true);
  Sampler s(1, 1);
  EXPECT_NEAR(calc.ambient(floorQuery(), s, roomSample)[0], 1.0, 0.2);
  EXPECT_EQ(calc.cacheSize(), 0u);
}

}  // namespace
}  // namespace engine

namespace engine {
namespace {

// The spread of `trials` independent -aa 0 estimates against the variance
// the calculator predicts for them (their mean): {observed, predicted}.
template <class Env>
std::pair<double, double> observedAndPredictedVariance(const AmbientCalculator& calc, Env env, int trials) {
  double sum = 0, sum2 = 0, predicted = 0;
  for (int t = 0; t < trials; ++t) {
    Sampler s(11, static_cast<std::uint64_t>(t));
    double v = -1;
    const double b = rad::brightness(calc.ambient(floorQuery(), s, env, &v));
    EXPECT_GE(v, 0.0);
    sum += b, sum2 += b * b, predicted += v;
  }
  const double mean = sum / trials;
  return {(sum2 / trials - mean * mean) * trials / (trials - 1), predicted / trials};
}

TEST(Ambient, MonteCarloVarianceMatchesTheSpreadOfEstimates) {
  // A lamp: radiance 200 in a 12° cone 40° off the normal, 1 elsewhere; the
  // hemisphere estimate's noise comes from the few strata that see it.
  const Vec3 axis = Vec3(std::sin(0.7), 0, std::cos(0.7));
  const double cos_cone = std::cos(12.0 * std::numbers::pi / 180.0);
  auto lamp = environment([&](const Vec3& d) {
    const float v = d.dot(axis) > cos_cone ? 200.f : 1.f;
    return rad::Color(v, v, v);
  });
  for (int as : {0, 128}) {
    const AmbientCalculator calc(options(0.0, 256, as), kSceneSize, kSceneMin);
    const auto [observed, predicted] = observedAndPredictedVariance(calc, lamp, 600);
    SCOPED_TRACE(as);
    EXPECT_GT(observed, 0.0);
    // Neighbouring strata also differ by the lamp's edge itself, so the
    // estimate errs high, but it must stay the right size.
    EXPECT_GT(predicted, 0.8 * observed);
    EXPECT_LT(predicted, 3.0 * observed);
  }
  // Independent noise in every direction: no structure for the strata to
  // remove, so the prediction should be close.
  auto grain = environment([](const Vec3& d) {
    std::uint64_t h = static_cast<std::uint64_t>(std::llround(d.x() * 1e7)) * 0x9E3779B97F4A7C15ull ^
                      static_cast<std::uint64_t>(std::llround(d.y() * 1e7));
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 29;
    const float v = static_cast<float>(h % 1000) / 250.f;  // uniform over [0, 4)
    return rad::Color(v, v, v);
  });
  for (int as : {0, 128}) {  // super-sampled strata use their own spread
    const AmbientCalculator calc(options(0.0, 256, as), kSceneSize, kSceneMin);
    const auto [observed, predicted] = observedAndPredictedVariance(calc, grain, 600);
    if (as == 0) {
      EXPECT_NEAR(predicted / observed, 1.0, 0.25);
    } else {
      // Super-sampling picks the strata whose first samples stood out, a
      // choice that adds to the estimate's spread beyond the strata's own
      // (measured: predicted/observed 0.71); still the right size.
      EXPECT_GT(predicted / observed, 0.6);
      EXPECT_LT(predicted / observed, 1.5);
    }
  }
  const AmbientCalculator calc(options(0.0, 256), kSceneSize, kSceneMin);
  // No noise where the light is uniform, and none for cached values.
  Sampler s(1, 2);
  double v = -1;
  calc.ambient(floorQuery(), s, environment([](const Vec3&) { return rad::Color(1, 1, 1); }), &v);
  EXPECT_NEAR(v, 0.0, 1e-12);
  const AmbientCalculator cached(options(0.2, 256), kSceneSize, kSceneMin);
  v = -1;
  cached.ambient(floorQuery(), s, lamp, &v);
  EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace engine
