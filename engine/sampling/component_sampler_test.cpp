// The component sampler's passes on an analytic tracer: no geometry, no
// materials, just functions of the image position, so that each of the
// paper's claims can be checked exactly.
#include "engine/sampling/component_sampler.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <functional>

namespace engine {
namespace {

constexpr int kWidth = 64, kHeight = 48;

// A parallel view one world unit per cell, looking down -z, so that a cell
// centre's ray starts at (x + 0.5 - W/2, H/2 - row - 0.5).
ImageSetup image() {
  rad::View v;
  v.type = rad::kViewParallel;
  v.origin_world = Vec3(0, 0, 1);
  v.direction_world = Vec3(0, 0, -1);
  v.up_world = Vec3(0, 1, 0);
  v.horizontal_deg = kWidth;
  v.vertical_deg = kHeight;
  return ImageSetup{rad::setupView(v), kWidth, kHeight, 0.0, 0};
}

// A surface's components at image position (u, v) (cells from the top left):
// each breakable component's coefficient and incoming light, and the direct
// pass's radiance.
struct Surface {
  int object = 0;  // 0: nothing there (the ray escapes)
  rad::Color direct;
  std::array<rad::Color, kComponentCount> coefficient{};
  std::array<rad::Color, kComponentCount> incoming{};
};
using Scene = std::function<Surface(double u, double v)>;

class AnalyticTracer final : public ComponentTracer {
 public:
  explicit AnalyticTracer(Scene scene, rad::Color sky = {0.5f, 0.6f, 0.7f}) : scene_(std::move(scene)), sky_(sky) {}

  std::optional<PrimaryHit> tracePrimary(const Ray& ray, const Sampler& sampler) const override {
    const Vec3 uv = position(ray);
    if (scene_(uv.x(), uv.y()).object == 0) return std::nullopt;
    SurfaceHit hit;
    hit.t = 1.0;
    hit.point_world = Vec3(ray.origin_world.x(), ray.origin_world.y(), 0.0);
    hit.normal_world = Vec3(0, 0, 1);
    hit.object = scene_(uv.x(), uv.y()).object;
    return PrimaryHit{ray, hit, sampler, 0.0, Medium{}, ScatterSources{}, PrimaryMedium{}, 1.0, {}};
  }
  ComponentSample shadeComponents(const PrimaryHit& hit, ComponentMask mask) const override {
    const Vec3 uv = position(hit.ray);
    const Surface s = scene_(uv.x(), uv.y());
    for (const ComponentInfo& c : kComponentTable)
      if (mask & componentBit(c.id)) ++calls_[index(c.id)][static_cast<std::size_t>(s.object)];
    ComponentSample out;
    out.coefficient = s.coefficient;
    out.coefficient[index(ComponentId::direct)] = {1.f, 1.f, 1.f};
    for (const ComponentInfo& c : kComponentTable) {
      if (!(mask & componentBit(c.id))) continue;
      const rad::Color& k = s.coefficient[index(c.id)];
      // A little grain from the cell's own stream for the component, as a
      // tracer's Monte Carlo estimates have: a sampler that gave cells the
      // wrong stream would not reproduce the exact picture.
      const auto grain = static_cast<float>(1e-5 * hit.sampler.fork(static_cast<std::uint32_t>(c.id)).next1D());
      const rad::Color l = s.incoming[index(c.id)] + rad::Color(grain, grain, grain);
      out.radiance.radiance[index(c.id)] = {k[0] * l[0], k[1] * l[1], k[2] * l[2]};
    }
    if (mask & componentBit(ComponentId::direct)) out.radiance.radiance[index(ComponentId::direct)] = s.direct;
    return out;
  }
  Components traceComponents(const Ray& ray, Sampler& sampler) const override {
    if (const auto hit = tracePrimary(ray, sampler)) return shadeComponents(*hit, kAllComponents).radiance;
    Components sky;
    sky.radiance[index(ComponentId::direct)] = sky_;
    return sky;
  }
  // The exact picture: every component at every cell centre.
  rad::Color exact(int x, int row) const {
    const ImageSetup im = image();
    Sampler s = cellSampler(im, x, row);
    const auto ray = cellRay(im, x, row, s);
    return traceComponents(*ray, s).total();
  }
  // How often component `id` was computed on surface `object`.
  std::size_t calls(ComponentId id, int object) const { return calls_[index(id)][static_cast<std::size_t>(object)]; }

 private:
  static Vec3 position(const Ray& r) {
    return Vec3(r.origin_world.x() + kWidth / 2.0, kHeight / 2.0 - r.origin_world.y(), 0.0);
  }
  Scene scene_;
  rad::Color sky_;
  mutable std::array<std::array<std::atomic<std::size_t>, 3>, kComponentCount> calls_{};
};

rad::Color grey(double v) { return {static_cast<float>(v), static_cast<float>(v), static_cast<float>(v)}; }

// A room-like picture: a wall (object 1) left of u = 20, a floor (object 2)
// right of it below the top rows, sky in the top four rows. The floor has a
// checkerboard texture (its coefficients change every cell) under smooth
// indirect light, and a glossy coat; the wall is plain, with smooth light.
Surface room(double u, double v) {
  Surface s;
  if (v < 4) return s;
  const double light = 0.2 + 0.01 * u + 0.005 * v;  // linear: bilinear interpolation is exact
  s.direct = grey(0.1 + 0.002 * u);
  if (u < 20) {
    s.object = 1;
    s.coefficient[index(ComponentId::indirect_diffuse)] = {0.6f, 0.5f, 0.4f};
    s.incoming[index(ComponentId::indirect_diffuse)] = grey(light);
    return s;
  }
  s.object = 2;
  const bool dark = (static_cast<int>(u) + static_cast<int>(v)) % 2 != 0;
  s.coefficient[index(ComponentId::indirect_diffuse)] = dark ? rad::Color(0.1f, 0.1f, 0.3f) : grey(0.8);
  s.incoming[index(ComponentId::indirect_diffuse)] = grey(2.0 * light);
  s.coefficient[index(ComponentId::indirect_glossy)] = grey(0.05);
  s.incoming[index(ComponentId::indirect_glossy)] = grey(1.0 + 0.02 * v);
  return s;
}

ComponentSamplerOptions everySpacing(int spacing) {
  ComponentSamplerOptions o = defaultComponentSampling();
  for (auto& s : o.sampling) s.spacing = spacing;
  return o;
}

// Pass 0 keeps the coefficients as bfloat16 (8 bits of mantissa), and the
// cells carry a grain of 1e-5: an interpolated cell is exact to within that.
constexpr double kCoefficientPrecision = 1.0 / 256;

void expectNear(const rad::Color& got, const rad::Color& want, double rel, const char* what, int x, int row) {
  for (int c = 0; c < 3; ++c)
    ASSERT_NEAR(got[c], want[c], rel * std::abs(want[c]) + 1e-9) << what << " at " << x << "," << row;
}

TEST(ComponentSampler, EverySpacingOneIsTheExactPictureBitForBit) {
  const AnalyticTracer tracer(room);
  const ComponentBuffers b = sampleComponents(tracer, image(), everySpacing(1));
  for (int row = 0; row < kHeight; ++row)
    for (int x = 0; x < kWidth; ++x) EXPECT_EQ(b.composite[row * kWidth + x], tracer.exact(x, row)) << x << "," << row;
  EXPECT_EQ(b.samples[index(BufferId::direct)], static_cast<std::size_t>(kWidth * kHeight));
}

TEST(ComponentSampler, LightIsInterpolatedWithoutTheMaterialAndMultipliedByEachCellsOwn) {
  // The floor's checkerboard changes every cell, its light is linear (which
  // bilinear interpolation reproduces): at spacing 8, with a threshold the
  // light's slope does not reach, the indirect pass traces a small share of
  // the cells, and every cell is still exact, texture included (the paper's
  // Fig. 4b). Interpolating radiance instead would blur the checkerboard.
  const AnalyticTracer tracer(room);
  ComponentSamplerOptions o = defaultComponentSampling();
  o.sampling[index(BufferId::indirect_diffuse)] = {8, 0.5};
  const ComponentBuffers b = sampleComponents(tracer, image(), o);
  for (int row = 0; row < kHeight; ++row)
    for (int x = 0; x < kWidth; ++x)
      expectNear(b.composite[row * kWidth + x], tracer.exact(x, row), kCoefficientPrecision, "composite", x, row);
  const std::size_t cells = kWidth * kHeight;
  EXPECT_LT(b.samples[index(BufferId::indirect_diffuse)], cells / 4);
  EXPECT_GT(b.samples[index(BufferId::indirect_diffuse)], 0u);
}

TEST(ComponentSampler, BuffersSumToTheCompositeAndAbsentComponentsCostNothing) {
  const AnalyticTracer tracer(room);
  const ComponentBuffers b = sampleComponents(tracer, image(), defaultComponentSampling());
  for (std::size_t i = 0; i < b.composite.size(); ++i) {
    rad::Color sum;
    for (int k = 0; k < kBufferCount; ++k) sum += b.radiance[k][i];
    EXPECT_EQ(sum, b.composite[i]) << i;
  }
  // No cell has specular or glass reflection: their passes trace nothing and
  // their buffers stay black.
  for (BufferId id : {BufferId::indirect_specular, BufferId::glass_reflection}) {
    EXPECT_EQ(b.samples[index(id)], 0u) << bufferName(id);
    for (const rad::Color& c : b.radiance[index(id)]) ASSERT_EQ(c, rad::Color{});
  }
  // The glossy coat is on the floor only: the wall is never shaded for it.
  EXPECT_EQ(tracer.calls(ComponentId::indirect_glossy, 1), 0u);
  EXPECT_GT(tracer.calls(ComponentId::indirect_glossy, 2), 0u);
}

TEST(ComponentSampler, SkyCellsKeepTheirRadiance) {
  const AnalyticTracer tracer(room, {3.f, 4.f, 5.f});
  const ComponentBuffers b = sampleComponents(tracer, image(), defaultComponentSampling());
  for (int row = 0; row < 4; ++row)
    for (int x = 0; x < kWidth; ++x) EXPECT_EQ(b.composite[row * kWidth + x], rad::Color(3.f, 4.f, 5.f));
}

TEST(ComponentSampler, LightDoesNotBleedAcrossTheEdgeBetweenSurfaces) {
  // Constant light on each side of an edge that no grid line follows, very
  // different between the two: interpolating across the edge would blur it,
  // but corners on different surfaces count as different.
  const Scene edge = [](double u, double v) {
    Surface s;
    s.object = u + 0.3 * v < 27 ? 1 : 2;
    s.coefficient[index(ComponentId::indirect_diffuse)] = grey(0.5);
    s.incoming[index(ComponentId::indirect_diffuse)] = grey(s.object == 1 ? 0.01 : 1.0);
    return s;
  };
  const AnalyticTracer tracer(edge);
  ComponentSamplerOptions o = defaultComponentSampling();
  o.sampling[index(BufferId::indirect_diffuse)] = {8, 1e3};  // a threshold no difference passes
  const ComponentBuffers b = sampleComponents(tracer, image(), o);
  for (int row = 0; row < kHeight; ++row)
    for (int x = 0; x < kWidth; ++x)
      expectNear(b.composite[row * kWidth + x], tracer.exact(x, row), kCoefficientPrecision, "composite", x, row);
}

TEST(ComponentSampler, SameBuffersWhateverTheThreadCount) {
  const AnalyticTracer tracer(room);
  ComponentSamplerOptions o = defaultComponentSampling();
  ComponentBuffers one, two;
  tbb::task_arena(1).execute([&] { one = sampleComponents(tracer, image(), o); });
  tbb::task_arena(2).execute([&] { two = sampleComponents(tracer, image(), o); });
  for (std::size_t i = 0; i < one.composite.size(); ++i) ASSERT_EQ(one.composite[i], two.composite[i]) << i;
  for (int k = 0; k < kBufferCount; ++k) EXPECT_EQ(one.sampled[k], two.sampled[k]);
}

}  // namespace
}  // namespace engine
