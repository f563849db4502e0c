#include "engine/geometry/instance_geometry.h"

#include <cmath>
#include <span>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "parser/error.h"

namespace engine {
namespace {

// An xform transform is a similarity (rotations, mirrors, a uniform scale s,
// a translation): its linear part L has L^-1 = L^T / s^2.
parser::Transform inverseOf(const parser::Transform& f) {
  parser::Transform r;
  const double s2 = f.scale * f.scale;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r.m[i][j] = f.m[j][i] / s2;
  for (std::size_t j = 0; j < 3; ++j)
    r.m[3][j] = -(f.m[3][0] * r.m[0][j] + f.m[3][1] * r.m[1][j] + f.m[3][2] * r.m[2][j]);
  r.scale = 1.0 / std::abs(f.scale);
  return r;
}

[[noreturn]] void fail(const parser::Scene& scene, const parser::Object& o, const std::string& what) {
  throw parser::SceneError(scene.place(o), "instance '" + std::string(o.name) + "': " + what);
}

}  // namespace

InstanceTransform instanceTransform(const parser::Scene& scene, const parser::Object& o) {
  if (o.strings.empty()) fail(scene, o, "bad # arguments");
  const std::vector<std::string> words(o.strings.begin() + 1, o.strings.end());
  InstanceTransform xf;
  if (parser::parseTransform(words, 0, xf.forward) != words.size()) fail(scene, o, "bad transform");
  xf.inverse = inverseOf(xf.forward);
  xf.forward.scale = std::abs(xf.forward.scale);  // o_instance() drops a mirror's sign
  return xf;
}

parser::Transform chain(const parser::Transform& first, const parser::Transform& second) {
  parser::Transform r;
  const auto& a = first.m;
  const auto& b = second.m;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j)
      r.m[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j];
  r.scale = first.scale * second.scale;
  return r;
}

InstanceTransform compose(const InstanceTransform& inner, const InstanceTransform& outer) {
  return {chain(inner.forward, outer.forward), chain(outer.inverse, inner.inverse)};
}

std::unique_ptr<InstancedScene> InstancedScene::assemble(const parser::Scene& world, const OctreeLoader& load) {
  std::unique_ptr<InstancedScene> out(new InstancedScene);
  InstancedScene& s = *out;
  s.objects_.append(world, true);
  std::unordered_map<std::string, std::int32_t> by_file;
  std::vector<std::string> chain;  // the octrees being read, outermost first

  const auto grow = [&s] {
    s.octree_of_.resize(s.objects_.objects().size(), -1);
    s.instance_of_.resize(s.objects_.objects().size(), -1);
  };
  grow();
  // Depth-first, so that an octree reached again on its own path is a cycle.
  // `octree`: the index of the octree the objects are, -1 for the scene's.
  const auto visit = [&](const auto& self, std::int32_t first, std::int32_t end, std::int32_t octree) -> void {
    for (std::int32_t i = first; i < end; ++i) {
      const parser::Object o = s.objects_.objects()[static_cast<std::size_t>(i)];  // a copy: appends move the table
      if (o.type != parser::Type::instance) continue;
      if (octree >= 0) s.octrees_[static_cast<std::size_t>(octree)].instances.push_back(i);
      s.instance_of_[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(s.transforms_.size());
      s.transforms_.push_back(instanceTransform(s.objects_, o));
      const std::string file(o.strings[0]);
      for (const std::string& open : chain)
        if (open == file) {
          std::string path;
          for (const std::string& c : chain) path += c + " -> ";
          fail(s.objects_, o, "instance cycle: " + path + file);
        }
      if (const auto it = by_file.find(file); it != by_file.end()) {
        s.octree_of_[static_cast<std::size_t>(i)] = it->second;
        continue;
      }
      parser::Place where = s.objects_.place(o);
      where.within = where.explain("instance '" + std::string(o.name) + "'");
      parser::Scene octree = load(file, where);
      const auto index = static_cast<std::int32_t>(s.octrees_.size());
      const std::int32_t begin = s.objects_.append(std::move(octree));
      const auto stop = static_cast<std::int32_t>(s.objects_.objects().size());
      s.octrees_.push_back({file, begin, stop, {}});
      by_file.emplace(file, index);
      grow();
      s.octree_of_[static_cast<std::size_t>(i)] = index;
      chain.push_back(file);
      self(self, begin, stop, index);
      chain.pop_back();
    }
  };
  visit(visit, 0, static_cast<std::int32_t>(world.objects().size()), -1);
  return out;
}

std::vector<Placement> flattenInstances(const InstancedScene& scene, std::size_t limit) {
  std::vector<Placement> out;
  const auto& objects = scene.objects().objects();
  struct Level {
    const InstanceTransform* to_world = nullptr;  // the level's coordinates to the scene's; null: the scene's own
    std::int32_t shading_object = -1;
    const InstanceTransform* frame = nullptr;
  };
  // Each octree's own instances are listed: a placement does not look
  // through the octree's (maybe many) other objects.
  const auto visit = [&](const auto& self, std::span<const std::int32_t> instances, const Level& level) -> void {
    for (const std::int32_t i : instances) {
      const parser::Object& o = objects[static_cast<std::size_t>(i)];
      if (out.size() >= limit)
        fail(scene.objects(), o, "more than " + std::to_string(limit) + " instances after nesting");
      Placement p;
      p.octree = scene.octreeOf(i);
      const InstanceTransform& own = scene.transformOf(i);
      p.transform = level.to_world ? compose(own, *level.to_world) : own;
      p.shading_object = level.shading_object;
      const InstanceTransform* frame = nullptr;
      if (p.shading_object < 0 && o.modifier != parser::kVoid) {
        p.shading_object = i;  // shaded in its own level's coordinates
        frame = level.to_world;
      } else if (p.shading_object >= 0) {
        frame = level.frame;
      } else {
        frame = &p.transform;
      }
      // Pointers into `out` would move as it grows: the nested level keeps copies.
      const InstanceTransform to_world = p.transform;
      const InstanceTransform frame_copy = frame ? *frame : InstanceTransform{};
      if (frame) {
        p.frame = FunctionTransform{frame->inverse, frame->forward, false};
        p.framed = true;
      }
      out.push_back(p);
      const InstancedOctree& oct = scene.octrees()[static_cast<std::size_t>(p.octree)];
      Level inner{&to_world, p.shading_object, frame ? &frame_copy : nullptr};
      self(self, oct.instances, inner);
    }
  };
  std::vector<std::int32_t> own;
  for (std::size_t i = 0; i < scene.objects().sceneObjectCount(); ++i)
    if (objects[i].type == parser::Type::instance) own.push_back(static_cast<std::int32_t>(i));
  visit(visit, own, Level{});
  return out;
}

LocalRay toLocal(const InstanceTransform& xf, const Vec3& origin_world, const Vec3& dir_world) {
  LocalRay r;
  const auto o = xf.inverse.point(origin_world.data());
  const auto d = xf.inverse.vector(dir_world.data());
  r.origin = Vec3(o[0], o[1], o[2]);
  const Vec3 dl(d[0], d[1], d[2]);
  r.scale = dl.norm();
  r.dir = dl / r.scale;
  return r;
}

Vec3 normalToWorld(const InstanceTransform& xf, const Vec3& n_local) {
  const auto n = xf.forward.vector(n_local.data());
  return Vec3(n[0], n[1], n[2]).normalized();
}

Vec3 pointToWorld(const InstanceTransform& xf, const Vec3& p_local) {
  const auto p = xf.forward.point(p_local.data());
  return Vec3(p[0], p[1], p[2]);
}

Vec3 pointToLocal(const InstanceTransform& xf, const Vec3& p_world) {
  const auto p = xf.inverse.point(p_world.data());
  return Vec3(p[0], p[1], p[2]);
}

Vec3 perturbationToWorld(const InstanceTransform& xf, const Vec3& pert_local) {
  if (pert_local == Vec3::Zero()) return pert_local;
  const auto v = xf.forward.vector(pert_local.data());
  return Vec3(v[0], v[1], v[2]) / xf.forward.scale;
}

FunctionTransform placedFrame(const FunctionTransform& inner, const InstanceTransform& xf) {
  return FunctionTransform{chain(xf.inverse, inner.inverse), chain(inner.forward, xf.forward), false};
}

}  // namespace engine
