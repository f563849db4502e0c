#include "rad/raypath.h"

#include <unistd.h>

#include <array>

#include "rad/library_dir.h"

namespace rad {
namespace {

bool readable(std::string_view base_dir, const std::string& path) {
  std::string full;
  if (!base_dir.empty() && path[0] != '/') {
    full.assign(base_dir);
    if (full.back() != '/') full += '/';
  }
  full += path;
  return ::access(full.c_str(), R_OK) == 0;
}

}  // namespace

std::string toolchainLibrary(std::string_view executable) {
  if (executable.empty()) return std::string(kInstalledLibraryDir) + ':' + std::string(kSourceLibraryDir);
  const std::string build_dir = std::string(kBuildDir) + '/';
  if (executable.starts_with(build_dir)) return std::string(kSourceLibraryDir);
  // PREFIX/bin/name: drop the name, then bin.
  std::string_view dir = executable.substr(0, executable.rfind('/') == std::string_view::npos ? 0 : executable.rfind('/'));
  const std::size_t slash = dir.rfind('/');
  const std::string_view prefix = slash == std::string_view::npos ? std::string_view(".") : dir.substr(0, slash);
  return std::string(prefix) + '/' + std::string(kInstallLibrarySubdir);
}

std::string withToolchainLibrary(std::string_view search_path, std::string_view library) {
  std::string path(search_path);
  // An empty path means the current directory: keep that entry explicit.
  if (path.empty() || path.back() != ':') path += ':';
  path += library;
  return path;
}

std::string executablePath() {
  std::array<char, 4096> buffer{};
  const ssize_t length = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (length <= 0) return {};
  return std::string(buffer.data(), static_cast<std::size_t>(length));
}

std::optional<std::string> findOnRaypath(std::string_view name, std::string_view search_path,
                                         std::string_view base_dir) {
  if (name.empty()) return std::nullopt;
  if (name[0] == '/' || name[0] == '.') {
    std::string path(name);
    if (readable(base_dir, path)) return path;
    return std::nullopt;
  }
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = search_path.find(':', begin);
    std::string candidate(search_path.substr(begin, end == std::string_view::npos ? end : end - begin));
    if (!candidate.empty() && candidate.back() != '/') candidate += '/';
    candidate += name;
    if (readable(base_dir, candidate)) return candidate;
    // The entry ends the path, or only its ':' did (getpath stops there too).
    if (end == std::string_view::npos || end + 1 == search_path.size()) return std::nullopt;
    begin = end + 1;
  }
}

}  // namespace rad
