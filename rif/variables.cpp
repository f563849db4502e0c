#include "rif/variables.h"

#include "rad/options.h"
#include "rif/words.h"

namespace rif {
namespace {

constexpr std::array<VarInfo, kVarCount> kTable = {{
    {"AMBFILE", 3, Rule::kString},     {"DETAIL", 3, Rule::kQuality},   {"EXPOSURE", 3, Rule::kReal},
    {"EYESEP", 3, Rule::kReal},        {"illum", 3, Rule::kJoin},       {"INDIRECT", 3, Rule::kInteger},
    {"materials", 3, Rule::kJoin},     {"mkillum", 3, Rule::kJoin},     {"mkpmap", 3, Rule::kJoin},
    {"objects", 3, Rule::kJoin},       {"oconv", 3, Rule::kJoin},       {"OCTREE", 3, Rule::kString},
    {"OPTFILE", 3, Rule::kString},     {"PCMAP", 2, Rule::kString},     {"PENUMBRAS", 3, Rule::kBoolean},
    {"pfilt", 2, Rule::kJoin},         {"PGMAP", 2, Rule::kString},     {"PICTURE", 3, Rule::kString},
    {"QUALITY", 3, Rule::kQuality},    {"RAWFILE", 3, Rule::kString},   {"render", 3, Rule::kJoin},
    {"REPORT", 3, Rule::kOne},         {"RESOLUTION", 3, Rule::kOne},   {"rpict", 3, Rule::kJoin},
    {"rvu", 3, Rule::kJoin},           {"scene", 3, Rule::kJoin},       {"UP", 2, Rule::kOne},
    {"VARIABILITY", 3, Rule::kQuality}, {"view", 2, Rule::kList},       {"ZFILE", 2, Rule::kString},
    {"ZONE", 2, Rule::kOne},
}};

const std::string kEmptyString;

char upper(char c) { return static_cast<char>(c & ~0x20); }  // rad's ASCII trick

// Radiance's badmatch: `value` (any case) is a non-empty prefix of `word`.
bool prefixOf(const std::string& value, const char* word) {
  if (value.empty()) return false;
  for (std::size_t i = 0; i < value.size(); ++i)
    if (word[i] == '\0' || upper(value[i]) != word[i]) return false;
  return true;
}

std::string where(const Assignment& a) { return a.where ? a.where->toString() + ": " : std::string(); }

rad::FormatError errorAt(const Assignment& a, const std::string& reason) {
  if (a.where) return rad::FormatError(*a.where, reason);
  return rad::FormatError(reason + " (command line)");
}

}  // namespace

const VarInfo& varInfo(Var v) { return kTable[static_cast<std::size_t>(v)]; }

const std::string& Variables::value(Var v) const {
  const auto& list = values_[index(v)];
  return list.empty() ? kEmptyString : list.front().value;
}

std::optional<rad::FileLoc> Variables::where(Var v) const {
  const auto& list = values_[index(v)];
  if (list.empty()) return std::nullopt;
  return list.front().where;
}

char Variables::letter(Var v) const {
  const std::string& s = value(v);
  return s.empty() ? '\0' : upper(s[0]);
}

void Variables::set(Var v, std::string value) {
  values_[index(v)].assign(1, Assignment{std::move(value), std::nullopt});
}

std::optional<Var> matchVariable(std::string_view name) {
  for (int i = 0; i < kVarCount; ++i) {
    const std::string_view full = kTable[static_cast<std::size_t>(i)].name;
    if (static_cast<int>(name.size()) >= kTable[static_cast<std::size_t>(i)].nickname &&
        name.size() <= full.size() && full.substr(0, name.size()) == name)
      return static_cast<Var>(i);
  }
  return std::nullopt;
}

AssignResult assign(Variables& vars, std::string_view text, std::optional<rad::FileLoc> where) {
  std::size_t i = 0;
  while (i < text.size() && isBlank(text[i])) ++i;
  std::string name;
  // Radiance reads at most 31 characters of a name; the rest then starts the value.
  while (name.size() < 31 && i < text.size() && !isBlank(text[i]) && text[i] != '=') name.push_back(text[i++]);
  if (name.empty()) return AssignResult::kEmpty;
  while (i < text.size() && (isBlank(text[i]) || text[i] == '=')) ++i;
  std::string_view rest = text.substr(i);
  while (!rest.empty() && isBlank(rest.back())) rest.remove_suffix(1);
  if (rest.empty()) return AssignResult::kEmpty;
  const std::optional<Var> v = matchVariable(name);
  if (!v) return AssignResult::kUnknown;
  // Copy the value: runs of blanks outside quotes become their first blank,
  // deleted characters go, quoted parts stay as written.
  std::string value(1, rest[0]);
  char quote = 0;
  for (std::size_t k = 1; k < rest.size(); ++k) {
    if (rest[k] == kDeletedChar) continue;
    if (quote != 0) {
      if (rest[k] == quote) quote = 0;
    } else {
      if (isBlank(value.back()))
        while (k < rest.size() && (isBlank(rest[k]) || rest[k] == kDeletedChar)) ++k;
      if (k >= rest.size()) break;
      if (rest[k] == '"' || rest[k] == '\'') quote = rest[k];
    }
    value.push_back(rest[k]);
  }
  if (isBlank(value.back())) value.pop_back();
  vars.add(*v, Assignment{std::move(value), std::move(where)});
  return AssignResult::kAssigned;
}

void loadRif(Variables& vars, std::string_view text, const std::string& file_name) {
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    ++line_number;
    const int first_line = line_number;
    // A line: up to a newline not escaped by a backslash; "\r\n" and a lone
    // '\r' end lines too (Radiance's fgetline).
    std::string line;
    while (pos < text.size()) {
      char c = text[pos++];
      if (c == '\r') {
        if (pos < text.size() && text[pos] == '\n') ++pos;
        c = '\n';
      }
      if (c == '\n') {
        if (line.empty() || line.back() != '\\') break;
        ++line_number;
      }
      line.push_back(c);
    }
    // Escapes and comments: a backslash deletes itself and protects the next
    // character; '#' ends the line.
    for (std::size_t k = 0; k < line.size(); ++k) {
      if (line[k] == '\\') {
        line[k] = kDeletedChar;
        ++k;
      } else if (line[k] == '#') {
        line.resize(k);
        break;
      }
    }
    const rad::FileLoc loc{file_name, first_line, 0};
    if (assign(vars, line, loc) == AssignResult::kUnknown)
      throw rad::FormatError(loc, "unknown variable '" + firstWord(line.substr(0, line.find('='))) + "'");
  }
}

std::vector<std::string> checkValues(Variables& vars) {
  std::vector<std::string> warnings;
  for (int i = 0; i < kVarCount; ++i) {
    const Var v = static_cast<Var>(i);
    const VarInfo& info = varInfo(v);
    const std::vector<Assignment> list = vars.assignments(v);
    if (list.empty() || info.rule == Rule::kList) continue;
    if (info.rule == Rule::kJoin) {
      Assignment joined = list.front();
      for (std::size_t k = 1; k < list.size(); ++k) joined.value += " " + list[k].value;
      vars.replace(v, std::move(joined));
      continue;
    }
    if (list.size() > 1)
      warnings.push_back(where(list.back()) + "warning - multiple assignment of variable '" + info.name + "'");
    Assignment a = list.back();
    switch (info.rule) {
      case Rule::kQuality:
        if (!(prefixOf(a.value, "LOW") || prefixOf(a.value, "MEDIUM") || prefixOf(a.value, "HIGH")))
          throw errorAt(a, std::string("illegal value for qualitative variable '") + info.name + "'");
        break;
      case Rule::kBoolean:
        if (!(prefixOf(a.value, "TRUE") || prefixOf(a.value, "FALSE")))
          throw errorAt(a, std::string("illegal value for boolean variable '") + info.name + "'");
        break;
      case Rule::kInteger:
        if (!rad::isRadianceInt(a.value))
          throw errorAt(a, std::string("illegal value for integer variable '") + info.name + "'");
        break;
      case Rule::kReal:
        if (!rad::isRadianceReal(a.value))
          throw errorAt(a, std::string("illegal value for real variable '") + info.name + "'");
        break;
      case Rule::kString:
        if (a.value.size() >= 2 && (a.value[0] == '"' || a.value[0] == '\'') && a.value.back() == a.value[0])
          a.value = a.value.substr(1, a.value.size() - 2);
        break;
      default:
        break;
    }
    vars.replace(v, std::move(a));
  }
  return warnings;
}

std::string printVariables(const Variables& vars) {
  std::string out;
  for (int i = 0; i < kVarCount; ++i) {
    const Var v = static_cast<Var>(i);
    const VarInfo& info = varInfo(v);
    const bool single = info.rule != Rule::kJoin && info.rule != Rule::kOne && info.rule != Rule::kList;
    const std::string name = info.name;
    const int clip = (info.rule == Rule::kJoin ? 64 : 236) - static_cast<int>(name.size());
    for (const Assignment& a : vars.assignments(v)) {
      out += name + "=";
      if (!single) out += ' ';
      int left = clip;
      const std::string& s = a.value;
      std::size_t k = 0;
      while (k < s.size()) {
        out += s[k++];
        if (--left <= 0) {
          while (k < s.size() && !isBlank(s[k])) out += s[k++];  // finish the word
          if (k < s.size()) {
            out += info.rule == Rule::kJoin ? "\n" + name + "=" : std::string(" \\\n");
            left = clip;
          }
        }
      }
      out += '\n';
    }
  }
  return out;
}

rad::FormatError badValue(const Variables& vars, Var v) {
  const std::string reason = std::string("bad value for variable '") + varInfo(v).name + "'";
  if (const auto loc = vars.where(v)) return rad::FormatError(*loc, reason);
  return rad::FormatError(reason);
}

}  // namespace rif
