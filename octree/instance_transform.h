#pragma once
// The transform of an instance or mesh object (its strings after the file
// name), forward and inverse, computed as Radiance's fullxf does, so that
// the overlap test of an instance rounds as real oconv's. Our xform program
// has its own parser (parser/xform.h) for the forward transform only.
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
