#include "parser/scene_arguments.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "parser/command.h"
#include "parser/error.h"
#include "rad/byte_io.h"

namespace parser {

namespace {

// Enough of a file to see an octree's header (oconv -i lets it grow).
constexpr std::size_t kSniffBytes = std::size_t{1} << 16;

// The first `bytes` of a file (all of it when `bytes` is 0), or nothing when
// it cannot be read: then reading it as scene text says why, as for any file.
std::optional<std::string> fileStart(const std::string& path, std::size_t bytes) {
  try {
    rad::ByteInput in = rad::ByteInput::open(path);
    if (bytes == 0) {
      const std::vector<std::uint8_t> all = in.readRest();
      return std::string(all.begin(), all.end());
    }
    std::string head(bytes, '\0');
    head.resize(in.read(head.data(), head.size()));
    return head;
  } catch (const rad::IoError&) {
    return std::nullopt;
  }
}

// A renderer builds its own acceleration structure: of the tree it needs only
// which objects it names (for checkStale).
constexpr OctreeReadOptions kRendererRead{.tree = false, .objects = true, .objects_in_tree = true};

// Re-reads the files an octree records, with every error naming the octree.
// (Meshes' modifiers are not yet loaded: the octree does not count them.)
Scene readRecordedFiles(const OctreeFile& oct, const std::string& name, const ParseOptions& options) {
  try {
    Scene scene;
    for (const std::string& f : oct.scene_files) scene.readFile(f, options);
    return scene;
  } catch (const SceneError& e) {
    throw SceneError(rad::FileLoc{name}, std::string("in its recorded scene files: ") + e.what());
  } catch (const rad::IoError& e) {
    throw rad::IoError(rad::FileLoc{name}, std::string("recorded scene file ") + e.what());
  }
}

// rpict's checks that the recorded files still are what the octree was made
// of: the same number of objects, and no modifier where the tree has a surface.
void checkStale(const OctreeFile& oct, const Scene& scene, const std::string& name) {
  if (static_cast<std::int64_t>(scene.objects().size()) != oct.object_count)
    throw SceneError(rad::FileLoc{name}, "bad object count (" + std::to_string(oct.object_count) +
                                             " in the octree, " + std::to_string(scene.objects().size()) +
                                             " in its scene files); octree stale?");
  const auto check = [&](std::size_t i) {
    const Object& o = scene.objects()[i];
    if (isModifier(o.type))
      throw SceneError(rad::FileLoc{name}, "modifier in tree (" + std::string(typeName(o.type)) + " '" +
                                               std::string(o.name) + "' at " + scene.location(o) +
                                               "); octree stale?");
  };
  for (std::size_t i = 0; i < oct.in_tree.size(); ++i)
    if (oct.in_tree[i]) check(i);
  for (const std::int32_t i : oct.in_tree_beyond) check(static_cast<std::size_t>(i));
}

SceneInput fromOctree(OctreeFile oct, const std::string& name, const ParseOptions& options) {
  SceneInput in;
  in.cube = oct.cube;
  in.octree_header = oct.header.withoutFormat().lines;
  in.scene = oct.frozen() ? std::move(*oct.scene) : readRecordedFiles(oct, name, options);
  checkStale(oct, in.scene, name);
  in.scene.loadMeshes(options);
  return in;
}

[[noreturn]] void refuseMixing(const std::string& octree, std::size_t count) {
  throw rad::FormatError(rad::FileLoc{octree}, "an octree must be the only scene argument (as rpict takes one), got " +
                                                   std::to_string(count) + " arguments");
}

}  // namespace

SceneInput readSceneArguments(const std::vector<std::string>& arguments, const ParseOptions& options) {
  SceneInput in;
  ParseOptions inner = options;  // what a command's output runs nests one deeper
  ++inner.commands.depth;
  for (const std::string& arg : arguments) {
    if (arg.starts_with('!')) {
      // Its output is scene text or, as rpict's "!oconv ..." argument, an octree.
      std::string output = runArgumentCommand(arg, options.commands);
      if (looksLikeOctree(output)) {
        if (arguments.size() > 1) refuseMixing(arg, arguments.size());
        return fromOctree(readOctree(output, arg, kRendererRead), arg, options);
      }
      in.scene.readText(std::move(output), arg, inner);
      continue;
    }
    if (arg == "-") {
      in.scene.readFile(arg, options);
      continue;
    }
    const std::string path = joinPath(options.commands.cwd, arg);
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
      // A pipe or device can be read once only: look at all of it in memory.
      if (std::optional<std::string> all = fileStart(path, 0)) {
        if (looksLikeOctree(*all)) {
          if (arguments.size() > 1) refuseMixing(arg, arguments.size());
          return fromOctree(readOctree(*all, arg, kRendererRead), arg, options);
        }
        in.scene.readText(std::move(*all), arg, options);
        continue;
      }
    }
    const std::optional<std::string> head = fileStart(path, kSniffBytes);
    if (head && looksLikeOctree(*head)) {
      if (arguments.size() > 1) refuseMixing(arg, arguments.size());
      return fromOctree(readOctreeFile(path, kRendererRead), arg, options);
    }
    in.scene.readFile(arg, options);
  }
  in.scene.loadMeshes(options);
  return in;
}

}  // namespace parser
