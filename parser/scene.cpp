#include "parser/scene.h"

#include <cmath>
#include <cstring>
#include <filesystem>

#include "parser/error.h"
#include "parser/reader.h"
#include "rad/raypath.h"

namespace parser {

// Arguments and names live in large blocks that never move, so that objects
// can hold spans into them and growing the scene never copies what is
// already read (bench/scene_parse_bench measures what a large scene takes).
template <class T>
class Arena {
 public:
  std::span<T> allocate(std::size_t n) {
    if (n > capacity_ - used_) {
      const std::size_t size = n > kBlock ? n : kBlock;
      blocks_.push_back(std::make_unique_for_overwrite<T[]>(size));
      used_ = 0;
      capacity_ = size;
    }
    T* p = blocks_.back().get() + used_;
    used_ += n;
    return {p, n};
  }

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 16;
  std::vector<std::unique_ptr<T[]>> blocks_;
  std::size_t used_ = 0;
  std::size_t capacity_ = 0;
};

struct Scene::Storage {
  Arena<double> reals;
  Arena<char> chars;
  Arena<std::string_view> strings;
  std::vector<std::unique_ptr<Storage>> appended;  // appended scenes' storage, kept for their objects' views
  std::vector<MeshUse> meshes;
  std::unordered_map<std::int32_t, std::size_t> mesh_of;          // object -> meshes index
  std::unordered_map<std::string, std::size_t> mesh_by_path;      // file read -> meshes index

  std::string_view save(std::string_view s) {
    if (s.empty()) return {};
    auto span = chars.allocate(s.size());
    std::memcpy(span.data(), s.data(), s.size());
    return {span.data(), s.size()};
  }
};

Scene::Scene() : storage_(std::make_unique<Storage>()) {}
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;

Place Scene::place(const Object& o) const {
  return sources_[o.source].at(static_cast<int>(o.line));
}

std::string Scene::location(const Object& o) const {
  return place(o).toString();
}

std::int32_t Scene::append(const Scene& other, bool counts_as_scene) {
  const auto first = static_cast<std::int32_t>(objects_.size());
  const auto stream_base = static_cast<std::uint32_t>(sources_.size());
  sources_.insert(sources_.end(), other.sources_.begin(), other.sources_.end());
  const auto moved = [first](std::int32_t i) { return i == kVoid ? kVoid : i + first; };
  objects_.reserve(objects_.size() + other.objects_.size());
  for (Object o : other.objects_) {
    o.modifier = moved(o.modifier);
    o.material = moved(o.material);
    o.source += stream_base;
    objects_.push_back(o);
  }
  // Mesh objects keep their meshes, whose modifiers moved too.
  for (const auto& [object, use] : other.storage_->mesh_of) {
    MeshUse moved_use = other.storage_->meshes[use];
    moved_use.first_material = moved(moved_use.first_material);
    storage_->mesh_of.emplace(object + first, storage_->meshes.size());
    storage_->meshes.push_back(std::move(moved_use));
  }
  if (counts_as_scene && !scene_objects_) {
    for (const auto& [name, index] : other.modifiers_) modifiers_[name] = index + first;
  } else if (!scene_objects_) {
    scene_objects_ = static_cast<std::size_t>(first);
  }
  return first;
}

std::int32_t Scene::append(Scene&& other) {
  const std::int32_t first = append(other, false);
  storage_->appended.push_back(std::move(other.storage_));
  other.objects_.clear();
  other.objects_.shrink_to_fit();
  other.modifiers_.clear();
  other.storage_ = std::make_unique<Storage>();
  return first;
}

std::int32_t Scene::findModifier(std::string_view name) const {
  const auto it = modifiers_.find(name);
  return it == modifiers_.end() ? kVoid : it->second;
}

std::string_view Scene::modifierName(std::int32_t index) const {
  return index == kVoid ? std::string_view("void") : objects_[static_cast<std::size_t>(index)].name;
}

std::optional<std::string> Scene::firstUnsupported(std::span<const Type> supported) const {
  for (const Object& o : objects_) {
    bool ok = false;
    for (Type t : supported) ok |= t == o.type;
    if (!ok) return "type '" + std::string(typeName(o.type)) + "' not supported yet: first used at " + location(o);
  }
  return std::nullopt;
}

// Reads statements into a Scene: runs commands, resolves modifiers.
class SceneBuilder {
 public:
  SceneBuilder(Scene& scene, const ParseOptions& options) : scene_(scene), options_(options) {}

  void read(Input& in, const StreamOrigin& origin, int depth) {
    const auto source = static_cast<std::uint32_t>(scene_.sources_.size());
    scene_.sources_.push_back(origin);
    StatementReader reader(in, origin);
    for (;;) {
      switch (reader.next()) {
        case StatementReader::Kind::end:
          return;
        case StatementReader::Kind::comment:
          break;
        case StatementReader::Kind::command:
          command(reader, depth);
          break;
        case StatementReader::Kind::object:
          add(reader, source);
          break;
      }
    }
  }

 private:
  void command(const StatementReader& reader, int depth) {
    const std::string& cmd = reader.command();
    const Place here = reader.place(reader.commandLine());
    CommandContext ctx = options_.commands;
    ctx.depth = depth;
    Input in(runCommandAt(here, cmd, ctx));
    read(in, StreamOrigin::commandOutput(here, cmd), depth + 1);
  }

  std::int32_t lookup(const StatementReader& reader, const std::string& name, const char* role) {
    if (name == "void") return kVoid;
    const std::int32_t m = scene_.findModifier(name);
    if (m == kVoid) reader.failObject(std::string("undefined ") + role + " '" + name + "'");
    return m;
  }

  const Object& at(std::int32_t i) const { return scene_.objects_[static_cast<std::size_t>(i)]; }

  // Same type, same modifier, arguments within 1e-6 relative: Radiance then
  // keeps the old entry in its name table (no visible difference).
  bool sameDefinition(const Object& a, const Object& b) const {
    if (a.type != b.type || a.modifier != b.modifier || a.strings.size() != b.strings.size() ||
        a.reals.size() != b.reals.size())
      return false;
    for (std::size_t i = 0; i < a.strings.size(); ++i)
      if (a.strings[i] != b.strings[i]) return false;
    for (std::size_t i = 0; i < a.reals.size(); ++i)
      if (std::abs(a.reals[i] - b.reals[i]) > 1e-6 * std::max(1.0, std::abs(b.reals[i]))) return false;
    return true;
  }

  void add(const StatementReader& reader, std::uint32_t source) {
    const RawObject& raw = reader.object();
    Scene::Storage& store = *scene_.storage_;
    Object o;
    o.type = raw.type;
    o.source = source;
    o.line = static_cast<std::uint32_t>(raw.line);
    if (raw.type == Type::alias) {
      const bool inherit = raw.modifier == "inherit";
      o.modifier = inherit ? kVoid : lookup(reader, raw.modifier, "modifier");
      std::int32_t target = lookup(reader, raw.alias_target, "alias target");
      // Skip pass-through aliases to reach what they stand for.
      target = skipPassThrough(target);
      if (inherit || o.modifier == at(target).modifier) {
        o.modifier = target;  // pure pass-through: shading o is shading target
      } else {
        // Shades as a copy of the target with our modifier; the target is
        // found again by name at render time, so keep the name.
        auto s = store.strings.allocate(1);
        s[0] = store.save(raw.alias_target);
        o.strings = s;
      }
      o.material = aliasMaterial(o, target);
    } else {
      if (raw.modifier == "inherit") reader.failObject("'inherit' is only allowed as the modifier of an alias");
      o.modifier = lookup(reader, raw.modifier, "modifier");
      storeArguments(o, std::span<const std::string>(raw.strings.data(), raw.string_count), raw.reals);
      o.material = plainMaterial(o);
    }
    push(o, raw.name);
  }


 public:
  // An object of binary scene data (a frozen octree), modifier by index.
  void addIndexed(const IndexedObject& in, std::uint32_t source, std::uint32_t number) {
    // The place is made only for a message: a frozen octree appends a
    // million objects, and building "file: object N" for each costs more
    // than storing them.
    const auto fail = [&](const std::string& what) {
      throw SceneError(scene_.sources_[source].at(static_cast<int>(number)),
                       std::string(typeName(in.type)) + " '" + std::string(in.name) + "': " + what);
    };
    const auto count = static_cast<std::int32_t>(scene_.objects_.size());
    if (in.modifier != kVoid && (in.modifier < 0 || in.modifier >= count))
      fail("modifier index " + std::to_string(in.modifier) + " is not an earlier object's (" + std::to_string(count) +
           " objects before it)");
    if (in.modifier != kVoid && !isModifier(at(in.modifier).type))
      fail("modifier index " + std::to_string(in.modifier) + " names " + std::string(typeName(at(in.modifier).type)) +
           " '" + std::string(at(in.modifier).name) + "', which is not a modifier");
    if (isModifier(in.type) && (in.name == "void" || in.name == "inherit"))
      fail("a modifier may not be named '" + std::string(in.name) + "'");
    Scene::Storage& store = *scene_.storage_;
    Object o;
    o.type = in.type;
    o.source = source;
    o.line = number;
    o.modifier = in.modifier;
    if (in.type == Type::alias) {
      if (!in.reals.empty() || in.strings.size() > 1) fail("an alias has one string argument at most");
      if (in.strings.empty()) {
        if (in.modifier == kVoid) fail("a pass-through alias needs its target as modifier");
        o.material = at(in.modifier).material;
      } else {
        const std::int32_t target = scene_.findModifier(in.strings[0]);
        if (target == kVoid) fail("undefined alias target '" + std::string(in.strings[0]) + "'");
        auto s = store.strings.allocate(1);
        s[0] = store.save(in.strings[0]);
        o.strings = s;
        o.material = aliasMaterial(o, skipPassThrough(target));
      }
    } else {
      const TypeInfo& info = typeInfo(in.type);
      if (!info.strings.allows(in.strings.size()))
        fail("expected " + info.strings.describe() + " string arguments, got " + std::to_string(in.strings.size()));
      if (!info.reals.allows(in.reals.size()))
        fail("expected " + info.reals.describe() + " real arguments, got " + std::to_string(in.reals.size()));
      storeArguments(o, in.strings, in.reals);
      o.material = plainMaterial(o);
    }
    push(o, in.name);
  }

 private:
  // Copies an object's arguments into the scene's storage.
  template <class Text>
  void storeArguments(Object& o, std::span<const Text> strings, std::span<const double> reals) {
    Scene::Storage& store = *scene_.storage_;
    if (!strings.empty()) {
      auto s = store.strings.allocate(strings.size());
      for (std::size_t i = 0; i < strings.size(); ++i) s[i] = store.save(strings[i]);
      o.strings = s;
    }
    if (!reals.empty()) {
      auto r = store.reals.allocate(reals.size());
      std::memcpy(r.data(), reals.data(), reals.size() * sizeof(double));
      o.reals = r;
    }
  }

  std::int32_t skipPassThrough(std::int32_t target) const {
    while (at(target).type == Type::alias && at(target).strings.empty() && at(target).modifier != kVoid)
      target = at(target).modifier;
    return target;
  }

  // The material of an alias: its target's for a pass-through alias; else
  // the target when that is a material, or what the alias's modifier shades with.
  std::int32_t aliasMaterial(const Object& o, std::int32_t target) const {
    if (o.strings.empty()) return at(target).material;
    if (isMaterial(at(target).type)) return target;
    return o.modifier == kVoid ? kVoid : at(o.modifier).material;
  }

  // Materials and mixtures shade themselves; the rest what their modifier shades with.
  std::int32_t plainMaterial(const Object& o) const {
    if (typeInfo(o.type).flags & (kMaterial | kMixture)) return static_cast<std::int32_t>(scene_.objects_.size());
    return o.modifier == kVoid ? kVoid : at(o.modifier).material;
  }

  void push(Object o, std::string_view name) {
    o.name = scene_.storage_->save(name);
    const auto index = static_cast<std::int32_t>(scene_.objects_.size());
    scene_.objects_.push_back(o);
    if (isModifier(o.type)) {
      auto [it, inserted] = scene_.modifiers_.try_emplace(o.name, index);
      if (!inserted && !sameDefinition(scene_.objects_.back(), at(it->second))) it->second = index;
    }
  }

  Scene& scene_;
  const ParseOptions& options_;
};

const Scene::MeshUse* Scene::mesh(std::int32_t object) const {
  const auto it = storage_->mesh_of.find(object);
  return it == storage_->mesh_of.end() ? nullptr : &storage_->meshes[it->second];
}

void Scene::loadMeshes(const ParseOptions& options) {
  Storage& store = *storage_;
  const std::size_t count = objects_.size();  // the modifiers appended below are not meshes
  for (std::size_t i = 0; i < count; ++i) {
    const Object& o = objects_[i];
    const auto index = static_cast<std::int32_t>(i);
    if (o.type != Type::mesh || store.mesh_of.count(index)) continue;
    const std::string what = "mesh '" + std::string(o.name) + "'";
    if (o.strings.empty()) throw SceneError(place(o), what + ": bad # arguments");
    const std::string name(o.strings[0]);
    if (!options.commands.allow_file_reads) throw SceneError(place(o), what + ": cannot read \"" + name + "\": reading files is refused");
    const auto found = rad::findOnRaypath(name, options.commands.raypath, options.commands.cwd);
    if (!found) throw SceneError(place(o), what + ": cannot find mesh file \"" + name + "\"");
    const std::string path = joinPath(options.commands.cwd, *found);
    auto [it, inserted] = store.mesh_by_path.try_emplace(path, store.meshes.size());
    if (inserted) {
      MeshUse use;
      try {
        use.file = std::make_shared<const MeshFile>(loadMeshFile(path, name));
      } catch (const rad::Error& e) {
        store.mesh_by_path.erase(it);
        throw SceneError(place(o), what + ": " + e.what());
      }
      use.first_material = static_cast<std::int32_t>(objects_.size());
      const std::uint32_t source = addIndexedSource(name);
      std::vector<std::string_view> strings;
      const auto& stored = use.file->materials;
      for (std::size_t k = 0; k < stored.size(); ++k) {
        const BinaryObject& b = stored[k];
        strings.assign(b.strings.begin(), b.strings.end());
        const IndexedObject io{b.type, b.modifier < 0 ? kVoid : use.first_material + b.modifier, b.name, strings, b.reals};
        try {
          appendIndexed(io, source, static_cast<std::uint32_t>(k));
        } catch (const SceneError& e) {
          throw SceneError(place(objects_[i]), what + ": " + e.what());
        }
      }
      store.meshes.push_back(std::move(use));
    }
    store.mesh_of.emplace(index, it->second);
  }
}

void Scene::readText(std::string text, const std::string& where, const ParseOptions& options) {
  Input in(std::move(text));
  SceneBuilder(*this, options).read(in, StreamOrigin::file(where), options.commands.depth);
}

void Scene::readFile(const std::string& path, const ParseOptions& options) {
  if (path.starts_with('!')) {
    std::string output = runArgumentCommand(path, options.commands);
    ParseOptions inner = options;  // what the output runs nests one deeper
    ++inner.commands.depth;
    readText(std::move(output), path, inner);
    return;
  }
  SceneBuilder builder(*this, options);
  if (path == "-") {
    Input in = Input::standardInput();
    builder.read(in, StreamOrigin::file("standard input"), options.commands.depth);
    return;
  }
  const std::string full = joinPath(options.commands.cwd, path);
  Input in = Input::openFile(full, path);
  reserveFor(full);
  builder.read(in, StreamOrigin::file(path), options.commands.depth);
}

void Scene::reserveFor(const std::string& path) {
  // Room for as many objects as the file could plausibly hold, so that a
  // large scene's object list is not copied each time it doubles. Pages
  // reserved but never written cost nothing; a wrong guess only means the
  // vector grows as it would have.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return;
  constexpr std::uintmax_t kBytesPerObject = 48;
  const std::size_t wanted = objects_.size() + static_cast<std::size_t>(size / kBytesPerObject);
  if (wanted > objects_.capacity()) objects_.reserve(std::max(wanted, 2 * objects_.capacity()));
}

std::uint32_t Scene::addIndexedSource(const std::string& where) {
  sources_.push_back(StreamOrigin::numberedObjects(where));
  return static_cast<std::uint32_t>(sources_.size() - 1);
}

void Scene::appendIndexed(const IndexedObject& object, std::uint32_t source, std::uint32_t number) {
  static const ParseOptions none;  // indexed objects run no commands and read no files
  SceneBuilder(*this, none).addIndexed(object, source, number);
}

void Scene::reserve(std::size_t objects) { objects_.reserve(objects); }

Scene parseFiles(const std::vector<std::string>& paths, const ParseOptions& options) {
  Scene scene;
  for (const auto& p : paths) scene.readFile(p, options);
  scene.loadMeshes(options);
  return scene;
}

Scene parseText(std::string text, const std::string& where, const ParseOptions& options) {
  Scene scene;
  scene.readText(std::move(text), where, options);
  scene.loadMeshes(options);
  return scene;
}

}  // namespace parser
