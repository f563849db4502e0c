#include "rif/views.h"

#include <array>
#include <cmath>
#include <cstdio>

#include "rad/options.h"
#include "rif/words.h"

namespace rif {
namespace {

constexpr double kTiny = 1e-6;

char upper(char c) { return static_cast<char>(c & ~0x20); }

// rad's up axis: 1, 2, 3 for X, Y, Z, negative for -X ..., 0 unset.
int upAxis(const Variables& vars) {
  if (!vars.defined(Var::kUp)) return 0;
  const std::string& up = vars.value(Var::kUp);
  int axis = 0;
  if (up[0] == '-' || up[0] == '+')
    axis = up.size() > 1 ? 1 - 'X' + upper(up[1]) : -1;
  else
    axis = 1 - 'X' + upper(up[0]);
  if (axis < 1 || axis > 3) throw badValue(vars, Var::kUp);
  return up[0] == '-' ? -axis : axis;
}

// -vu for axis -3 .. 3 (0: Z).
constexpr std::array<const char*, 7> kUpVectors = {"-vu 0 0 -1", "-vu 0 -1 0", "-vu -1 0 0", "-vu 0 0 1",
                                                   "-vu 1 0 0",  "-vu 0 1 0",  "-vu 0 0 1"};

bool isViewType(char c) { return c == 'v' || c == 'l' || c == 'a' || c == 'h' || c == 's' || c == 'c'; }

// Radiance's matchword: the first words of both are equal.
bool sameFirstWord(std::string_view a, std::string_view b) { return firstWord(a) == firstWord(b) && !firstWord(a).empty(); }

std::string g3(double v) { return format("%.3g", v); }

}  // namespace

std::optional<std::string> viewOptions(const Variables& vars, std::string_view spec) {
  if (spec.empty() || spec[0] == '-') return std::string(spec);
  int up = upAxis(vars);
  std::size_t i = 0;
  int pos[3] = {0, 0, 0};
  const char axes[3] = {'X', 'Y', 'Z'};
  for (int a = 0; a < 3; ++a) {
    if (i < spec.size() && spec[i] == axes[a]) {
      pos[a] = 1;
      ++i;
    } else if (i < spec.size() && spec[i] == axes[a] + ('x' - 'X')) {
      pos[a] = -1;
      ++i;
    }
  }
  char type = 'v';
  if (i < spec.size() && isViewType(spec[i])) type = spec[i++];
  std::string out;
  const bool standard = (i >= spec.size() || isBlank(spec[i])) && (pos[0] | pos[1] | pos[2]) != 0;
  std::string_view rest;
  if (standard) {
    out = std::string("-vt") + type;
    std::array<double, 3> cent{}, dim{};
    if (std::sscanf(vars.value(Var::kZone).c_str(), "%*s %lf %lf %lf %lf %lf %lf", &cent[0], &dim[0], &cent[1],
                    &dim[1], &cent[2], &dim[2]) != 6)
      throw badValue(vars, Var::kZone);
    for (std::size_t k = 0; k < 3; ++k) {
      dim[k] -= cent[k];
      if (!(dim[k] > kTiny)) throw badValue(vars, Var::kZone);
      cent[k] += .5 * dim[k];
    }
    const double mult = vars.letter(Var::kZone) == 'E' ? 2.0 : .45;
    out += " -vp " + g3(cent[0] + pos[0] * mult * dim[0]) + " " + g3(cent[1] + pos[1] * mult * dim[1]) + " " +
           g3(cent[2] + pos[2] * mult * dim[2]);
    out += " -vd " + g3(-pos[0] * dim[0]) + " " + g3(-pos[1] * dim[1]) + " " + g3(-pos[2] * dim[2]);
    // Looking along the up axis: another axis is up.
    switch (up) {
      case 3: case -3: case 0:
        if ((pos[0] | pos[1]) == 0) up = 2;
        break;
      case 2: case -2:
        if ((pos[0] | pos[2]) == 0) up = 1;
        break;
      default:
        if ((pos[1] | pos[2]) == 0) up = 3;
        break;
    }
    addArg(out, kUpVectors[static_cast<std::size_t>(up + 3)]);
    switch (type) {
      case 'v': addArg(out, "-vh 45 -vv 45"); break;
      case 'l': {
        const double d = std::sqrt(dim[0] * dim[0] + dim[1] * dim[1] + dim[2] * dim[2]);
        out += " -vh " + g3(d) + " -vv " + g3(d);
        break;
      }
      case 'c': addArg(out, "-vh 180 -vv 90"); break;
      default: addArg(out, "-vh 180 -vv 180"); break;
    }
    rest = spec.substr(i);
  } else {
    std::size_t k = 0;
    while (k < spec.size() && !isBlank(spec[k])) ++k;  // the name
    if (k >= spec.size()) return std::nullopt;
    if (up != 0) out = kUpVectors[static_cast<std::size_t>(up + 3)];
    rest = spec.substr(k);
  }
  if (out.empty()) rest.remove_prefix(1);  // no leading blank then
  out.append(rest);
  return out;
}

std::optional<SelectedView> selectView(const Variables& vars, const std::optional<std::string>& select, int n) {
  const std::vector<Assignment>& list = vars.assignments(Var::kViews);
  int index = n;
  if (select) {
    if (n != 0) return std::nullopt;
    if (rad::isRadianceInt(*select)) {
      index = leadingInt(*select) - 1;
    } else if ((*select)[0] == '-') {
      return SelectedView{"0", *select};
    } else {
      const std::string name = firstWord(*select);
      for (const Assignment& a : list)
        if (sameFirstWord(*select, a.value)) {
          auto options = viewOptions(vars, a.value);
          if (!options) return std::nullopt;
          return SelectedView{name, *options};
        }
      auto options = viewOptions(vars, *select);
      if (!options) return std::nullopt;
      return SelectedView{name, *options};
    }
  }
  if (index < 0 || index >= static_cast<int>(list.size())) return std::nullopt;
  const std::string& value = list[static_cast<std::size_t>(index)].value;
  auto options = viewOptions(vars, value);
  if (!options) return std::nullopt;
  return SelectedView{value[0] != '-' ? firstWord(value) : std::to_string(index + 1), *options};
}

}  // namespace rif
