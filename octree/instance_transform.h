#pragma once
// The transform of an instance or mesh object (its strings after the file
// name), forward and inverse, computed as Radiance's fullxf does, so that
// the overlap test of an instance rounds as real oconv's. The words are read
// by the parser's reader of transform arguments (parser/transform_args.h),
// which xform shares.
#include <optional>
#include <span>
#include <string_view>

#include "octree/overlap.h"

namespace octree {

struct InstanceTransform {
  Matrix4 forward{};
  Matrix4 inverse{};
};

// std::nullopt unless every word is part of a transform (oconv then says
// "bad transform").
std::optional<InstanceTransform> instanceTransform(std::span<const std::string_view> words);

}  // namespace octree
