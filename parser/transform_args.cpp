#include "parser/transform_args.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include "parser/lexer.h"

namespace parser {

namespace {

// atof/atoi: the leading number, the rest ignored, as Radiance converts.
double lenientReal(std::string_view s) { return std::strtod(std::string(s).c_str(), nullptr); }
int lenientInt(std::string_view s) { return std::atoi(std::string(s).c_str()); }

// badarg(): the next words must be reals ('f') or integers ('i'), blanks
// around them allowed (isfltd/isintd with " \t\r\n").
bool argsOk(std::span<const std::string_view> args, std::size_t first, const char* format) {
  for (std::size_t k = 0; format[k] != 0; ++k) {
    if (first + k >= args.size()) return false;
    std::string_view w = args[first + k];
    while (!w.empty() && std::strchr(" \t\r\n", w.back())) w.remove_suffix(1);
    while (!w.empty() && std::strchr(" \t\r\n", w.front())) w.remove_prefix(1);
    if (format[k] == 'f' ? !isRealWord(w) : !isIntegerWord(w)) return false;
  }
  return true;
}

}  // namespace

std::size_t parseTransformSteps(std::span<const std::string_view> av, std::vector<TransformStep>& steps) {
  std::size_t i = 0;
  for (; i < av.size() && !av[i].empty() && av[i][0] == '-'; ++i) {
    const std::string_view w = av[i];
    const char opt = w.size() > 1 ? w[1] : 0;
    const char axis = w.size() > 2 ? w[2] : 0;
    const bool has_axis = axis >= 'x' && axis <= 'z';
    TransformStep s;
    if (opt == 't') {
      if (w.size() != 2 || !argsOk(av, i + 1, "fff")) break;
      s.kind = TransformStep::Kind::kTranslate;
      for (double& v : s.values) v = lenientReal(av[++i]);
    } else if (opt == 'r' && has_axis) {
      if (w.size() != 3 || !argsOk(av, i + 1, "f")) break;
      s.kind = TransformStep::Kind::kRotate;
      s.axis = axis - 'x';
      s.values[0] = lenientReal(av[++i]);
    } else if (opt == 's') {
      if (w.size() != 2 || !argsOk(av, i + 1, "f")) break;
      const double f = lenientReal(av[i + 1]);
      if (f == 0.0) break;  // a zero scale ends the transform
      ++i;
      s.kind = TransformStep::Kind::kScale;
      s.values[0] = f;
    } else if (opt == 'm' && has_axis) {
      if (w.size() != 3) break;
      s.kind = TransformStep::Kind::kMirror;
      s.axis = axis - 'x';
    } else if (opt == 'i') {
      if (w.size() != 2 || !argsOk(av, i + 1, "i")) break;
      s.kind = TransformStep::Kind::kRepeat;
      s.count = lenientInt(av[++i]);
    } else {
      break;
    }
    steps.push_back(s);
  }
  return i;
}

}  // namespace parser
