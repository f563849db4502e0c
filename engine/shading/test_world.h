#pragma once
// What the shading tests share: a scene with a brute-force intersector over
// its polygons, rings, spheres and cylinders (so that they do not depend on
// the Embree geometry), and small helpers to trace and compare.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/shading/shade.h"

namespace engine::test_world {

struct World {
  parser::Scene scene;
  std::vector<std::pair<std::int32_t, ObjectShape>> shapes;

  explicit World(const std::string& text) : scene(parser::parseText(text, "t.rad")) {
    const auto& objects = scene.objects();
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (!parser::isSurface(objects[i].type)) continue;
      if (auto s = makeShape(objects[i])) shapes.emplace_back(static_cast<std::int32_t>(i), std::move(*s));
    }
  }
  static std::optional<SurfaceHit> hit(const void* context, const Ray& ray) {
    const auto& self = *static_cast<const World*>(context);
    std::optional<SurfaceHit> best;
    for (const auto& [object, shape] : self.shapes) {
      Ray r = ray;
      if (best) r.tmax = best->t;
      Vec3 n;
      if (const auto t = shape.intersect(r, &n)) {
        SurfaceHit h;
        h.t = *t;
        h.point_world = ray.origin_world + *t * ray.dir_world;
        h.normal_world = n;
        h.object = object;
        h.flat = shape.kind == ObjectShape::Kind::polygon || shape.kind == ObjectShape::Kind::ring;
        best = h;
      }
    }
    return best;
  }
  RayEngine engine(const RenderOptions& options = {}) const {
    return RayEngine(scene, options, Intersector{this, &World::hit}, 10.0);
  }
};

// A folder of function files for one test, searched before the toolchain's
// library (where rayinit.cal is).
class FunctionFiles {
 public:
  FunctionFiles() {
    dir_ = std::filesystem::temp_directory_path() /
           ("capict_pattern_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  ~FunctionFiles() { std::filesystem::remove_all(dir_); }
  FunctionFiles(const FunctionFiles&) = delete;
  FunctionFiles& operator=(const FunctionFiles&) = delete;
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  RenderOptions options() const {
    RenderOptions o;
    o.function_path = dir_.string() + ":" + CAPICT_SOURCE_DIR "/lib";
    return o;
  }

 private:
  std::filesystem::path dir_;
};

inline Ray ray(Vec3 origin, Vec3 dir) {
  Ray r;
  r.origin_world = origin;
  r.dir_world = dir.normalized();
  return r;
}

inline rad::Color traceOnce(const RayEngine& e, const Ray& r, const RayState& state = {}) {
  Sampler s(0, 0);
  return e.trace(r, state, s).radiance;
}

inline std::string square(const std::string& mod, const std::string& name, double x0, double y0, double x1, double y1,
                   double z, bool up = true) {
  std::string s = mod + " polygon " + name + " 0 0 12 ";
  auto v = [&](double x, double y) {
    s += std::to_string(x) + ' ' + std::to_string(y) + ' ' + std::to_string(z) + ' ';
  };
  if (up) v(x0, y0), v(x1, y0), v(x1, y1), v(x0, y1);
  else v(x0, y0), v(x0, y1), v(x1, y1), v(x1, y0);
  return s + "\n";
}

inline double solidAngle(double full_angle_deg) { return 2 * kPi * (1 - std::cos(full_angle_deg * kPi / 360)); }

inline void expectColor(const rad::Color& got, double r, double g, double b, double rel = 2e-6) {
  EXPECT_NEAR(got[0], r, rel * std::abs(r) + 1e-12);
  EXPECT_NEAR(got[1], g, rel * std::abs(g) + 1e-12);
  EXPECT_NEAR(got[2], b, rel * std::abs(b) + 1e-12);
}

inline const std::string kSun = "void light sunl 0 0 3 1e4 1e4 1e4\n";

inline std::string sunAt(Vec3 d, double angle = 0.5) {
  return "sunl source sun 0 0 4 " + std::to_string(d.x()) + ' ' + std::to_string(d.y()) + ' ' +
         std::to_string(d.z()) + ' ' + std::to_string(angle) + "\n";
}

}  // namespace engine::test_world
