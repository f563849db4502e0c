#include "octree/scene_shapes.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "octree/instance_transform.h"
#include "octree/vector_ops.h"
#include "parser/error.h"

namespace octree {

namespace {

using parser::Type;

std::string describe(const StoredObject& o) {
  return std::string(parser::typeName(o.type)) + " '" + std::string(o.name) + "'";
}

// Radiance's circle2bbox: a disc of radius `rad` about `center` normal to
// the unit vector `normal`.
void addCircle(const Vec3& center, const Vec3& normal, double rad, Box& box) {
  for (int i = 0; i < 3; ++i) {
    const double r = std::sqrt(std::fma(-normal[i], normal[i], 1.0)) * rad;
    const double up = center[i] + r;
    if (up > box.max[i]) box.max[i] = up;
    const double down = center[i] - r;
    if (down < box.min[i]) box.min[i] = down;
  }
}

}  // namespace

SceneShapes::~SceneShapes() = default;

SceneShapes::SceneShapes(std::vector<StoredObject> objects_in, const ShapeContext& ctx)
    : objects_(std::move(objects_in)), refs_(objects_.size()) {
  const std::span<const StoredObject> objects = objects_;
  std::vector<std::string> notes;
  std::vector<std::uint32_t> face_objects;
  std::vector<std::pair<std::uint32_t, std::vector<std::string>>> other_notes;
  const auto warn = [&](std::uint32_t i) {
    if (ctx.warnings)
      for (const std::string& n : notes)
        ctx.warnings->push_back((ctx.where ? ctx.where(i) + ": " : std::string()) + describe(objects[i]) + ": " + n);
    notes.clear();
  };
  const auto changeable = [&](StoredObject& o) -> std::vector<double>& {
    changed_reals_.push_back(std::make_unique<std::vector<double>>(o.reals.begin(), o.reals.end()));
    return *changed_reals_.back();
  };
  for (std::uint32_t i = 0; i < objects_.size(); ++i) {
    StoredObject& o = objects_[i];
    Ref& ref = refs_[i];
    switch (o.type) {
      case Type::polygon:
        // Prepared below, in parallel (most objects of a large scene are).
        ref = {Kind::kFace, static_cast<std::uint32_t>(face_objects.size())};
        face_objects.push_back(i);
        break;
      case Type::sphere:
      case Type::bubble: {
        SphereShape s;
        s.sphere.center = {o.reals[0], o.reals[1], o.reals[2]};
        s.radius_as_read = o.reals[3];
        double r = o.reals[3];
        if (r < -kTiny) {
          // oconv turns it inside out in memory: a frozen octree stores that.
          notes.emplace_back("negative radius");
          std::vector<double>& changed = changeable(o);
          changed[3] = r = -r;
          o.reals = changed;
          o.type = o.type == Type::sphere ? Type::bubble : Type::sphere;
        } else if (r <= kTiny) {
          notes.emplace_back("zero radius");
        }
        s.sphere.radius = r;
        ref = {Kind::kSphere, static_cast<std::uint32_t>(spheres_.size())};
        spheres_.push_back(s);
        break;
      }
      case Type::cone:
      case Type::cup:
      case Type::cylinder:
      case Type::tube:
      case Type::ring: {
        std::vector<double> reals(o.reals.begin(), o.reals.end());
        Type type = o.type;
        const std::optional<Cone> c = makeCone(type, reals, notes);
        if (type != o.type || reals != std::vector<double>(o.reals.begin(), o.reals.end())) {
          changed_reals_.push_back(std::make_unique<std::vector<double>>(std::move(reals)));
          o.reals = *changed_reals_.back();
          o.type = type;
        }
        if (c) {
          ref = {Kind::kCone, static_cast<std::uint32_t>(cones_.size())};
          cones_.push_back(*c);
        }
        break;
      }
      case Type::instance:
      case Type::mesh: {
        const bool is_instance = o.type == Type::instance;
        const auto& lookup = is_instance ? ctx.instance_cube : ctx.mesh_cube;
        const std::string where = ctx.where ? ctx.where(i) + ": " : std::string();
        if (!lookup)
          throw parser::SceneError(where + describe(o) + ": " + (is_instance ? "instances" : "meshes") +
                                   " are not supported yet");
        if (o.strings.empty()) throw parser::SceneError(where + describe(o) + ": bad # of arguments");
        const std::optional<InstanceTransform> t = instanceTransform(o.strings.subspan(1));
        if (!t) throw parser::SceneError(where + describe(o) + ": bad transform");
        Volume v;
        v.cube = lookup(std::string(o.strings[0]));
        v.forward = t->forward;
        v.inverse = t->inverse;
        ref = {Kind::kVolume, static_cast<std::uint32_t>(volumes_.size())};
        volumes_.push_back(v);
        break;
      }
      default:
        break;
    }
    if (!notes.empty()) other_notes.emplace_back(i, std::move(notes));
    notes.clear();
  }
  faces_.resize(face_objects.size());
  // Faces with warnings are few: each block of faces keeps its own (face,
  // notes) list, so that no list per face is made.
  constexpr std::size_t kFaceBlock = 4096;
  std::vector<std::vector<std::pair<std::uint32_t, std::vector<std::string>>>> face_notes(
      (face_objects.size() + kFaceBlock - 1) / kFaceBlock);
  tbb::parallel_for(std::size_t{0}, face_notes.size(), [&](std::size_t block) {
    std::vector<std::string> face_note;
    const std::size_t end = std::min(face_objects.size(), (block + 1) * kFaceBlock);
    for (std::size_t f = block * kFaceBlock; f < end; ++f) {
      faces_[f] = makeFace(objects_[face_objects[f]].reals, face_note);
      if (!face_note.empty()) face_notes[block].emplace_back(face_objects[f], std::move(face_note));
      face_note.clear();
    }
  });
  // The warnings in object order, as oconv gives them.
  if (!ctx.warnings) return;
  for (auto& block : face_notes)
    for (auto& n : block) other_notes.push_back(std::move(n));
  std::stable_sort(other_notes.begin(), other_notes.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [i, n] : other_notes) {
    notes = std::move(n);
    warn(i);
  }
}

Overlap SceneShapes::overlap(std::uint32_t object, const Cube& cube) const {
  const Ref r = refs_[object];
  switch (r.kind) {
    case Kind::kFace:
      return faceOverlap(faces_[r.index], cube);
    case Kind::kSphere:
      return sphereOverlap(spheres_[r.index].sphere, cube);
    case Kind::kCone:
      return coneOverlap(cones_[r.index], cube, min_cube_);
    case Kind::kVolume:
      return volumeOverlap(volumes_[r.index], cube);
    case Kind::kNone:
      break;
  }
  return Overlap::kMiss;
}

bool SceneShapes::isVolume(std::uint32_t object) const {
  return objects_[object].type == Type::instance || objects_[object].type == Type::mesh;
}

bool SceneShapes::reach(std::uint32_t object, Box& box) const {
  const Ref r = refs_[object];
  if (r.kind == Kind::kFace) {
    box.min = faces_[r.index].lo;
    box.max = faces_[r.index].hi;
    return true;
  }
  if (r.kind == Kind::kSphere) {
    const Sphere& s = spheres_[r.index].sphere;
    for (int i = 0; i < 3; ++i) {
      box.min[i] = s.center[i] - s.radius;
      box.max[i] = s.center[i] + s.radius;
    }
    return true;
  }
  return false;
}

void SceneShapes::addBounds(std::uint32_t object, Box& box) const {
  const Ref r = refs_[object];
  switch (r.kind) {
    case Kind::kFace: {
      const Face& f = faces_[r.index];
      for (int j = f.count; j-- > 0;) box.add({f.vertex(j)[0], f.vertex(j)[1], f.vertex(j)[2]});
      break;
    }
    case Kind::kSphere: {
      const SphereShape& s = spheres_[r.index];
      for (int i = 0; i < 3; ++i) {
        Vec3 v = s.sphere.center;
        v[i] -= s.radius_as_read;
        box.add(v);
        v[i] += 2.0 * s.radius_as_read;
        box.add(v);
      }
      break;
    }
    case Kind::kCone: {
      const Cone& c = cones_[r.index];
      if (objects_[object].type != Type::ring) addCircle(c.p0, c.axis, c.r0, box);
      addCircle(c.p1, c.axis, c.r1, box);
      break;
    }
    case Kind::kVolume: {
      const Volume& v = volumes_[r.index];
      for (int j = 0; j < 8; ++j) {
        Vec3 p = v.cube.origin;
        for (int i = 0; i < 3; ++i)
          if (j & (1 << i)) p[i] += v.cube.size;
        box.add(transformPoint(p, v.forward));
      }
      break;
    }
    case Kind::kNone:
      break;
  }
}

}  // namespace octree
