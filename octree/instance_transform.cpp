#include "octree/instance_transform.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "parser/transform_args.h"

namespace octree {

namespace {

Matrix4 identity() {
  Matrix4 m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
  return m;
}

// One pass of Radiance's xf (inverse false) or invxf (inverse true) over the
// steps: each elementary matrix inverted and multiplied on the left for the
// inverse.
Matrix4 transformPass(const std::vector<parser::TransformStep>& steps, bool inverse) {
  Matrix4 ret = identity();
  Matrix4 xfmat = identity();
  int icnt = 1;
  const auto flush = [&] {
    while (icnt-- > 0) ret = inverse ? multiply(xfmat, ret) : multiply(ret, xfmat);
  };
  const double sign = inverse ? -1.0 : 1.0;
  for (const parser::TransformStep& step : steps) {
    Matrix4 m4 = identity();
    switch (step.kind) {
      case parser::TransformStep::Kind::kTranslate:
        for (int k = 0; k < 3; ++k) m4[3][k] = sign * step.values[static_cast<std::size_t>(k)];
        break;
      case parser::TransformStep::Kind::kRotate: {
        const double a = sign * ((std::numbers::pi / 180.0) * step.values[0]);
        const double c = std::cos(a), s = std::sin(a);
        const int p = (step.axis + 1) % 3;  // the two axes that turn
        const int q = (step.axis + 2) % 3;
        m4[p][p] = m4[q][q] = c;
        m4[p][q] = s;
        m4[q][p] = -s;
        break;
      }
      case parser::TransformStep::Kind::kScale: {
        const double f = step.values[0];
        m4[0][0] = m4[1][1] = m4[2][2] = inverse ? 1.0 / f : f;
        break;
      }
      case parser::TransformStep::Kind::kMirror:
        m4[step.axis][step.axis] = -1.0;
        break;
      case parser::TransformStep::Kind::kRepeat:
        flush();
        icnt = step.count;
        xfmat = identity();
        continue;
    }
    xfmat = inverse ? multiply(m4, xfmat) : multiply(xfmat, m4);
  }
  flush();
  return ret;
}

}  // namespace

std::optional<InstanceTransform> instanceTransform(std::span<const std::string_view> words) {
  std::vector<parser::TransformStep> steps;
  if (parser::parseTransformSteps(words, steps) != words.size()) return std::nullopt;
  return InstanceTransform{transformPass(steps, false), transformPass(steps, true)};
}

}  // namespace octree
