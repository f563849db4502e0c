#pragma once
// Radiance's `instance`: an octree's objects placed in the scene by a
// transform, many times over. Each distinct octree file is loaded once and
// its objects appended to one object table after the scene's own, as
// Radiance's getscene() does, so that a hit inside an instance names an
// object (hence a material) as any other hit does. SceneGeometry builds the
// surfaces of each octree once, in an Embree scene that every instance of it
// shares (RTC_GEOMETRY_TYPE_INSTANCE): a thousand instances of an octree cost
// the memory of one copy plus a transform each.
//
// The Debian build of Embree 3 allows one instance level
// (RTC_MAX_INSTANCE_LEVEL_COUNT == 1), so instances of instances are
// flattened here: every path from the scene down through nested instances to
// an octree's own surfaces becomes one placement of that octree with the
// composed transform. The geometry is still shared; only placements multiply.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/ray.h"
#include "engine/shading/pattern.h"
#include "parser/scene.h"
#include "parser/xform.h"

namespace engine {

// Reads the octree an instance names, as a scene: `file` is the instance's
// first string argument, `where` names the instance for messages
// (where.explain(reason) is "instance 'name': reason" at the instance's
// place). Throws (parser::SceneError, rad::IoError, rad::FormatError) naming
// the file when it is missing or bad.
using OctreeLoader = std::function<parser::Scene(const std::string& file, const parser::Place& where)>;

// An xform transform with its inverse, as Radiance's FULLXF: `forward` takes
// the octree's coordinates to the scene's, `inverse` back; both scales > 0
// (Radiance drops a mirror's negative scale for instances).
struct InstanceTransform {
  parser::Transform forward;
  parser::Transform inverse;
};

// `first` then `second` (row vectors, as xform's: p first second), scales
// multiplied.
parser::Transform chain(const parser::Transform& first, const parser::Transform& second);

// Parses an instance's transform (string arguments 1...). Throws
// parser::SceneError "bad transform" naming the object.
InstanceTransform instanceTransform(const parser::Scene& scene, const parser::Object& o);
// `inner` then `outer`: an octree's coordinates through an instance in it,
// then through the instance of that octree.
InstanceTransform compose(const InstanceTransform& inner, const InstanceTransform& outer);

// One octree in the object table: objects [first, end).
struct InstancedOctree {
  std::string file;  // as the (first) instance names it
  std::int32_t first = 0, end = 0;
  std::vector<std::int32_t> instances;  // its own instance objects (nested instances), in order
};

// The scene's objects and every distinct octree its instances name
// (recursively), in one table.
class InstancedScene {
 public:
  // Loads every octree the scene's instances name, once per file name (as
  // Radiance, octrees are told apart by the name the instance gives). Throws
  // parser::SceneError for an instance cycle, naming the instance, its file
  // and the chain ("a.rad:3: instance 'i': instance cycle: a.oct -> b.oct ->
  // a.oct"), and for a bad transform; the loader's errors pass through.
  // `world` must outlive the result.
  static std::unique_ptr<InstancedScene> assemble(const parser::Scene& world, const OctreeLoader& load);

  // The scene's objects, then each octree's (sceneObjectCount() is the scene's).
  const parser::Scene& objects() const { return objects_; }
  const std::vector<InstancedOctree>& octrees() const { return octrees_; }
  // The octree an instance object names (index into octrees()).
  std::int32_t octreeOf(std::int32_t instance_object) const {
    return octree_of_[static_cast<std::size_t>(instance_object)];
  }
  // An instance object's transform.
  const InstanceTransform& transformOf(std::int32_t instance_object) const {
    return transforms_[static_cast<std::size_t>(instance_of_[static_cast<std::size_t>(instance_object)])];
  }

 private:
  parser::Scene objects_;
  std::vector<InstancedOctree> octrees_;
  std::vector<std::int32_t> octree_of_;   // per object: octree index, -1 if not an instance
  std::vector<std::int32_t> instance_of_;  // per object: index into transforms_
  std::vector<InstanceTransform> transforms_;
};

// One path from the scene down to an octree's own surfaces.
struct Placement {
  std::int32_t octree = 0;
  InstanceTransform transform;  // the octree's coordinates to the scene's
  // Radiance's o_instance(): an instance with a modifier shades everything in
  // it with that modifier, in scene coordinates; the outermost such instance
  // on the path wins. -1 when none: the hit objects keep their own materials.
  std::int32_t shading_object = -1;
  // The coordinates the shaded object's patterns see (Radiance's rox): the
  // object's own level's, to scene coordinates (SurfaceHit::placement).
  // `framed` is false when they are the scene's.
  FunctionTransform frame;
  bool framed = false;
};

// Every placement of the scene's instances, nested ones flattened. Refuses
// more than `limit` placements (parser::SceneError naming the instance), so
// that deep nesting cannot exhaust memory.
std::vector<Placement> flattenInstances(const InstancedScene& scene, std::size_t limit = 1u << 24);

// A ray in an octree's coordinates: direction unit, `scale` the octree's
// units per scene unit (a scene distance t is t * scale there).
struct LocalRay {
  Vec3 origin, dir;
  double scale = 1.0;
};
LocalRay toLocal(const InstanceTransform& xf, const Vec3& origin_world, const Vec3& dir_world);
// A unit normal from an octree's coordinates to the scene's (o_instance()'s rule).
Vec3 normalToWorld(const InstanceTransform& xf, const Vec3& n_local);
Vec3 pointToWorld(const InstanceTransform& xf, const Vec3& p_local);
Vec3 pointToLocal(const InstanceTransform& xf, const Vec3& p_world);
// A normal's perturbation (Radiance's pert, in the octree's units per unit
// normal) in the scene's: o_instance()'s linear part over the scale.
Vec3 perturbationToWorld(const InstanceTransform& xf, const Vec3& pert_local);
// Coordinates defined inside an octree (`inner`: forward to the octree's,
// inverse back; a mesh's) seen from the scene through the octree's
// placement: o_instance()'s rox for a hit that brings its own.
FunctionTransform placedFrame(const FunctionTransform& inner, const InstanceTransform& xf);

}  // namespace engine
