#pragma once
// What the instance tests share: octree "files" given as scene text (read
// as the octree reader would give them), and xform's output of a text.
#include <map>
#include <string>
#include <vector>

#include "engine/geometry/instance_geometry.h"
#include "parser/xform.h"
#include "rad/error.h"

namespace engine::instance_test {

using Files = std::map<std::string, std::string>;

inline OctreeLoader loaderOf(const Files& files) {
  return [files](const std::string& file, const parser::Place& where) {
    const auto it = files.find(file);
    if (it == files.end()) throw rad::IoError(where.loc, where.explain("cannot find octree file \"" + file + "\""));
    return parser::parseText(it->second, file);
  };
}

inline std::string xformed(const std::vector<std::string>& args, const std::string& text) {
  std::vector<std::string> argv{"xform"};
  argv.insert(argv.end(), args.begin(), args.end());
  return parser::xform(argv, &text, {});
}

}  // namespace engine::instance_test
