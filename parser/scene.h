#pragma once
// The scene model the engine reads: every object in reading order (the index
// Radiance's octree would use), modifiers resolved when read, and each
// surface linked to the material that shades it.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "parser/command.h"
#include "parser/error.h"
#include "parser/mesh_file.h"
#include "parser/types.h"

namespace parser {

inline constexpr std::int32_t kVoid = -1;

struct Object {
  std::string_view name;
  std::span<const std::string_view> strings;  // alias: {target} unless pass-through
  std::span<const double> reals;
  std::int32_t modifier = kVoid;  // index of the modifier object, or kVoid
  // Surfaces and modifiers: the material that shades them (resolved through
  // patterns, textures and aliases), or kVoid.
  std::int32_t material = kVoid;
  std::uint32_t source = 0;  // index into Scene::sources()
  std::uint32_t line = 0;
  Type type = Type::polygon;
};

// An object whose modifier is an index already (Scene::appendIndexed).
struct IndexedObject {
  Type type = Type::polygon;
  std::int32_t modifier = kVoid;
  std::string_view name;
  std::span<const std::string_view> strings;
  std::span<const double> reals;
};

struct ParseOptions {
  CommandContext commands;  // policy, nesting limit, directory (files too)
};

class Scene {
 public:
  Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  ~Scene();

  const std::vector<Object>& objects() const { return objects_; }
  // Where an object was read: its file and line, or the command that produced
  // it; location() is its text ("file:12").
  Place place(const Object& o) const;
  std::string location(const Object& o) const;
  // The most recent definition of a modifier name, or kVoid.
  std::int32_t findModifier(std::string_view name) const;
  // The name of a modifier reference ("void" for kVoid).
  std::string_view modifierName(std::int32_t index) const;

  // Reads scene text (named `where` in messages, e.g. "scene.rad").
  void readText(std::string text, const std::string& where, const ParseOptions& options);
  // Reads a file; "-" is standard input; an argument starting with '!' is a
  // command whose output is read (as oconv takes its arguments), placed as
  // "!command:line".
  void readFile(const std::string& path, const ParseOptions& options);

  // Appends another scene's objects (an instanced octree's, as Radiance loads
  // them after the scene's own), their modifier and material links and
  // stream origins moved by this scene's object and stream counts. Their
  // names are not found by findModifier(). The first overload makes views
  // into `other`, which must outlive this scene; the second takes `other`'s
  // storage. `counts_as_scene`: the objects are the scene's own (see
  // sceneObjectCount(); only while nothing instanced was appended), and
  // their names are found as `other`'s are. Returns the first new index.
  std::int32_t append(const Scene& other, bool counts_as_scene);
  std::int32_t append(Scene&& other);
  // How many objects are the scene's own (Radiance's nsceneobjs): the first
  // ones, before any appended from instanced octrees. Light sources are
  // looked for among these only.
  std::size_t sceneObjectCount() const { return scene_objects_ ? *scene_objects_ : objects_.size(); }

  // For binary scene data whose objects name their modifier by index (a
  // frozen octree): a stream whose objects are placed as "where: object N".
  std::uint32_t addIndexedSource(const std::string& where);
  // Appends an object as Radiance stores it: `modifier` an earlier modifier's
  // index or kVoid; an alias either pass-through (no strings, its target as
  // modifier) or with its target's name as its one string. Checks what the
  // text reader checks (argument counts, modifier names) and throws
  // SceneError at "where: object `number`" otherwise.
  void appendIndexed(const IndexedObject& object, std::uint32_t source, std::uint32_t number);
  // Room for this many objects in all, so that a reader that knows its
  // count (a frozen octree) appends without moving the objects read so far.
  void reserve(std::size_t objects);

  // A mesh object's compiled mesh, and where the modifiers stored in it are
  // among objects() (Radiance's mat0: they follow every object read from
  // scene text, in the mesh's order). Null for other objects.
  struct MeshUse {
    std::shared_ptr<const MeshFile> file;
    std::int32_t first_material = kVoid;
  };
  const MeshUse* mesh(std::int32_t object) const;
  // Reads the files of the mesh objects not yet loaded (found along
  // options.commands.raypath from its cwd; one read per file however many
  // objects use it) and appends their modifiers. parseFiles() and
  // parseText() call it. Throws SceneError naming the object and the file
  // ("scene.rad:3: mesh 'm': m.rtm: truncated mesh file"), also when
  // options.commands.allow_file_reads is off.
  void loadMeshes(const ParseOptions& options);

  // The first object whose type is not in `supported`, for the engine's
  // "type 'brightfunc' not supported yet: first used at scene.rad:12".
  std::optional<std::string> firstUnsupported(std::span<const Type> supported) const;

  // The old snake_case names, kept only while engine/shading/ still calls
  // them; they go when those calls are renamed.
  // NOLINTBEGIN(readability-identifier-naming)
  // NOLINTEND(readability-identifier-naming)

 private:
  friend class SceneBuilder;
  struct Storage;
  // Reserves room for the objects of the file at `path` (by its size).
  void reserveFor(const std::string& path);
  std::vector<Object> objects_;
  std::vector<StreamOrigin> sources_;  // where each stream's lines are
  std::unordered_map<std::string_view, std::int32_t> modifiers_;
  std::unique_ptr<Storage> storage_;
  std::optional<std::size_t> scene_objects_;  // set once instanced objects are appended
};

// Parses the files in order ("-" = standard input, "!command" its output).
Scene parseFiles(const std::vector<std::string>& paths, const ParseOptions& options = {});
Scene parseText(std::string text, const std::string& where = "input", const ParseOptions& options = {});

// The old snake_case name, kept only while engine/shading/shade_test.cpp still
// calls it; it goes when that call is renamed.

}  // namespace parser
