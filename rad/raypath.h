#pragma once
// Finding a file along a Radiance search path, as Radiance's getpath() does
// for RAYPATH. The search path is a parameter: library code never reads the
// environment; a program's main() reads RAYPATH and passes it down.
#include <optional>
#include <string>
#include <string_view>

namespace rad {

// Radiance's search path when RAYPATH is unset: the current directory (the
// empty first entry), then the system library.
inline constexpr std::string_view kDefaultRaypath = ":/usr/local/lib/ray";

// The path under which `name` is readable, or nullopt:
//   - a name that starts with '/' or '.' (absolute, "./x", "../x") is used as
//     it is;
//   - any other name is tried in each ':'-separated directory of `search_path`
//     in order, as "dir/name"; an empty entry, and an empty `search_path`,
//     mean the name itself (the current directory). As in getpath(), a
//     trailing ':' adds no entry.
// Relative paths are looked up from `base_dir` ("" = the process's current
// directory); the result is not joined with it, so it reads as the name or a
// directory of the search path does. "~user" names are not expanded.
// The toolchain's own library folders (rad/library_dir.h) for the program
// at `executable` (its absolute path, as rad::executablePath() gives it):
//   - a program of this build tree (under kBuildDir): the source tree's lib/;
//   - any other, an installed one: PREFIX/lib/ray for the program
//     PREFIX/bin/name, wherever the installation was put or moved;
//   - "" (the path is unknown): the configured installation's folder, then
//     the source tree's.
// The result is a search path (':'-separated).
std::string toolchainLibrary(std::string_view executable);

// The search path for files the toolchain ships (rayinit.cal, ...): the
// given one (RAYPATH, or kDefaultRaypath when unset), then the toolchain's
// own library folders `library` (toolchainLibrary()), so that a user's file
// of the same name wins.
std::string withToolchainLibrary(std::string_view search_path, std::string_view library);

std::optional<std::string> findOnRaypath(std::string_view name, std::string_view search_path,
                                         std::string_view base_dir = {});

// The absolute path of the running program (from /proc/self/exe), or "" when
// the system does not tell. For main(), which passes toolchainLibrary() of it
// down; library code does not ask.
std::string executablePath();

}  // namespace rad
