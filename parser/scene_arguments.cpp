#include "parser/scene_arguments.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "parser/command.h"
#include "parser/error.h"
#include "parser/octree_loader.h"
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

SceneInput fromOctree(OctreeFile oct, const std::string& name, const ParseOptions& options) {
  LoadedOctree loaded = loadOctree(std::move(oct), name, options);
  SceneInput in;
  in.scene = std::move(loaded.scene);
  in.cube = loaded.cube;
  in.octree_header = std::move(loaded.header);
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
        return fromOctree(readOctree(output, arg, kLoadReadOptions), arg, options);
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
          return fromOctree(readOctree(*all, arg, kLoadReadOptions), arg, options);
        }
        in.scene.readText(std::move(*all), arg, options);
        continue;
      }
    }
    const std::optional<std::string> head = fileStart(path, kSniffBytes);
    if (head && looksLikeOctree(*head)) {
      if (arguments.size() > 1) refuseMixing(arg, arguments.size());
      return fromOctree(readOctreeFile(path, kLoadReadOptions), arg, options);
    }
    in.scene.readFile(arg, options);
  }
  in.scene.loadMeshes(options);
  return in;
}

SceneInput readOctreeStream(std::string_view bytes, const std::string& name, const ParseOptions& options) {
  if (!looksLikeOctree(bytes))
    throw SceneError(rad::FileLoc{name}, bytes.empty() ? "not an octree (nothing to read)"
                                                       : "not an octree (only an octree is read from standard input)");
  return fromOctree(readOctree(bytes, name, kLoadReadOptions), name, options);
}

}  // namespace parser
