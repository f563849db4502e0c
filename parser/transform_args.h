#pragma once
// The transform arguments of xform, instances, meshes and pattern transforms
// (Radiance's xf()/invxf()/fullxf() words): -t x y z, -rx/-ry/-rz degrees,
// -s factor, -mx/-my/-mz, -i count. One reader of the words, as badarg()
// checks them; each user composes the matrices itself (xform forward with
// its net scale, oconv forward and inverse as fullxf rounds them).
#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace parser {

struct TransformStep {
  enum class Kind { kTranslate, kRotate, kScale, kMirror, kRepeat };
  Kind kind = Kind::kTranslate;
  int axis = 0;                     // kRotate, kMirror: 0 x, 1 y, 2 z
  std::array<double, 3> values{};   // kTranslate: x y z; kRotate: degrees; kScale: factor (never 0)
  int count = 0;                    // kRepeat: what -i gives (atoi's value); the steps after it repeat
};

// Reads steps from words[0...] until the first word that does not continue
// a transform (not an option, an option of the wrong form, arguments that are
// not numbers, a scale of 0). Returns how many words the steps use.
std::size_t parseTransformSteps(std::span<const std::string_view> words, std::vector<TransformStep>& steps);

}  // namespace parser
