#pragma once
// The objects of a Radiance scene as oconv sees them: each surface prepared
// for its overlap test (face.h, cone.h, overlap.h), everything else meeting
// nothing. This is the ObjectSet oconv builds its octree over.
//
// Preparing changes some objects as real oconv changes them in memory (a
// sphere with a negative radius becomes a bubble, cone fix-ups: cone.h), so
// a frozen octree must store objects() rather than the objects read.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "octree/builder.h"
#include "octree/cone.h"
#include "octree/face.h"
#include "octree/octree_writer.h"
#include "octree/overlap.h"

namespace octree {

// What preparing needs from outside the objects.
struct ShapeContext {
  // The cube of the octree an instance names (its first string); throws for
  // a file that cannot be found or read. Empty: instances are refused.
  std::function<Cube(const std::string& octree)> instance_cube;
  // The same for the .rtm file a mesh names. Empty: meshes are refused.
  std::function<Cube(const std::string& mesh)> mesh_cube;
  // Where object i was read ("scene.rad:12"), for messages.
  std::function<std::string(std::uint32_t)> where;
  // Collects "where: type 'name': warning" lines.
  std::vector<std::string>* warnings = nullptr;
};

class SceneShapes final : public ObjectSet {
 public:
  // Prepares objects[first, end); the ones before `first` are taken as they
  // are (oconv -i: earlier objects, whose bounds no longer count) but are
  // prepared too, as they may be re-added when a leaf splits. Throws
  // parser::SceneError for an instance or mesh with a bad transform.
  SceneShapes(std::span<const StoredObject> objects, const ShapeContext& context)
      : SceneShapes(std::vector<StoredObject>(objects.begin(), objects.end()), context) {}
  // The same, taking the objects' vector rather than copying it (a large
  // scene's is tens of megabytes).
  SceneShapes(std::vector<StoredObject> objects, const ShapeContext& context);
  ~SceneShapes() override;

  Overlap overlap(std::uint32_t object, const Cube& cube) const override;
  bool isVolume(std::uint32_t object) const override;
  // Polygons and spheres have one (their box); cones and volumes do not.
  bool reach(std::uint32_t object, Box& box) const override;
  // oconv's minimum cube size, known once the bounds are: cones are tested
  // down to it.
  void setMinCube(double size) { min_cube_ = size; }

  // The objects as prepared (types and arguments as oconv leaves them).
  std::span<const StoredObject> objects() const { return objects_; }
  // Grows `box` by object i as oconv's add2bbox does (nothing for an object
  // that meets nothing, or a non-surface).
  void addBounds(std::uint32_t object, Box& box) const;

 private:
  enum class Kind : std::uint8_t { kNone, kFace, kSphere, kCone, kVolume };
  struct Ref {
    Kind kind = Kind::kNone;
    std::uint32_t index = 0;
  };
  struct SphereShape {
    Sphere sphere;
    double radius_as_read = 0.0;  // the bounding box uses the radius before the flip
  };

  std::vector<StoredObject> objects_;
  std::vector<Ref> refs_;
  std::vector<Face> faces_;
  std::vector<SphereShape> spheres_;
  std::vector<Cone> cones_;
  std::vector<Volume> volumes_;
  // Changed arguments of cones (the spans in objects_ point into these).
  std::vector<std::unique_ptr<std::vector<double>>> changed_reals_;
  double min_cube_ = 0.0;
};

}  // namespace octree
