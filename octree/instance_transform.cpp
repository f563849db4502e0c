#include "octree/instance_transform.h"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "rad/options.h"

namespace octree {

namespace {

Matrix4 identity() {
  Matrix4 m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
  return m;
}

double real(std::string_view w) { return std::strtod(std::string(w).c_str(), nullptr); }

// Radiance's badarg for the words after an option: 'f' reals, 'i' integers.
bool argsOk(std::span<const std::string_view> w, std::size_t first, std::string_view format) {
  for (std::size_t k = 0; k < format.size(); ++k) {
    if (first + k >= w.size()) return false;
    const bool ok = format[k] == 'f' ? rad::isRadianceReal(w[first + k]) : rad::isRadianceInt(w[first + k]);
    if (!ok) return false;
  }
  return true;
}

// One pass of Radiance's xf (inverse false) or invxf (inverse true): each
// elementary matrix inverted and multiplied on the left for the inverse.
// Returns how many words were used.
std::size_t transformPass(std::span<const std::string_view> av, bool inverse, Matrix4& ret) {
  ret = identity();
  Matrix4 xfmat = identity();
  int icnt = 1;
  const auto flush = [&] {
    while (icnt-- > 0) ret = inverse ? multiply(xfmat, ret) : multiply(ret, xfmat);
  };
  const double sign = inverse ? -1.0 : 1.0;
  std::size_t i = 0;
  for (; i < av.size() && !av[i].empty() && av[i][0] == '-'; ++i) {
    const std::string_view w = av[i];
    Matrix4 m4 = identity();
    const char opt = w.size() > 1 ? w[1] : 0;
    const char axis = w.size() > 2 ? w[2] : 0;
    if (opt == 't') {
      if (w.size() != 2 || !argsOk(av, i + 1, "fff")) break;
      for (int k = 0; k < 3; ++k) m4[3][k] = sign * real(av[++i]);
    } else if (opt == 'r' && axis >= 'x' && axis <= 'z') {
      if (w.size() != 3 || !argsOk(av, i + 1, "f")) break;
      const double a = sign * ((std::numbers::pi / 180.0) * real(av[++i]));
      const double c = std::cos(a), s = std::sin(a);
      const int p = axis == 'x' ? 1 : axis == 'y' ? 2 : 0;  // the two axes that turn
      const int q = axis == 'x' ? 2 : axis == 'y' ? 0 : 1;
      m4[p][p] = m4[q][q] = c;
      m4[p][q] = s;
      m4[q][p] = -s;
    } else if (opt == 's') {
      if (w.size() != 2 || !argsOk(av, i + 1, "f")) break;
      const double f = real(av[i + 1]);
      if (f == 0.0) break;
      ++i;
      m4[0][0] = m4[1][1] = m4[2][2] = inverse ? 1.0 / f : f;
    } else if (opt == 'm' && axis >= 'x' && axis <= 'z') {
      if (w.size() != 3) break;
      m4[axis - 'x'][axis - 'x'] = -1.0;
    } else if (opt == 'i') {
      if (w.size() != 2 || !argsOk(av, i + 1, "i")) break;
      flush();
      icnt = std::atoi(std::string(av[++i]).c_str());
      xfmat = identity();
      continue;
    } else {
      break;
    }
    xfmat = inverse ? multiply(m4, xfmat) : multiply(xfmat, m4);
  }
  flush();
  return i;
}

}  // namespace

std::optional<InstanceTransform> instanceTransform(std::span<const std::string_view> words) {
  InstanceTransform t;
  transformPass(words, false, t.forward);
  if (transformPass(words, true, t.inverse) != words.size()) return std::nullopt;
  return t;
}

}  // namespace octree
