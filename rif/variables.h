#pragma once
// A rad input file's variables (Radiance's vars.h/loadvars.c as rad uses
// them): the 31 variables rad knows, matched by any prefix at least as long as
// the variable's nickname; each assignment's value squeezed to single spaces
// outside quotes; then each variable's rule for several assignments: one
// value (the last counts, with a warning), or all values joined (scene=,
// render= ...), or kept as a list (view=). Every assignment remembers where
// it came from so that a bad value is reported at its line.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rad/error.h"

namespace rif {

// rad's variables, in its table's (alphabetical) order, which -e follows.
enum class Var {
  kAmbFile, kDetail, kExposure, kEyeSep, kIllum, kIndirect, kMaterials, kMkillum, kMkpmap,
  kObjects, kOconv, kOctree, kOptFile, kPcMap, kPenumbras, kPfilt, kPgMap, kPicture, kQuality,
  kRawFile, kRender, kReport, kResolution, kRpict, kRvu, kScene, kUp, kVariability, kViews,
  kZFile, kZone,
};
inline constexpr int kVarCount = 31;

// How a variable's assignments are checked and merged.
enum class Rule {
  kString,   // one value; surrounding quotes removed
  kQuality,  // one value: L, M or H (a prefix of LOW, MEDIUM, HIGH, any case)
  kReal,     // one value, a real number
  kInteger,  // one value, an integer
  kBoolean,  // one value: a prefix of TRUE or FALSE, any case
  kOne,      // one value, any text
  kJoin,     // every value, joined with a space
  kList,     // every value kept apart (view=)
};

struct VarInfo {
  const char* name;
  int nickname;  // characters a name needs at least
  Rule rule;
};
const VarInfo& varInfo(Var v);

struct Assignment {
  std::string value;
  std::optional<rad::FileLoc> where;  // none for a command-line assignment
};

class Variables {
 public:
  bool defined(Var v) const { return !values_[index(v)].empty(); }
  // The (first) value; empty when undefined.
  const std::string& value(Var v) const;
  const std::vector<Assignment>& assignments(Var v) const { return values_[index(v)]; }
  // Where the value that counts came from (for messages).
  std::optional<rad::FileLoc> where(Var v) const;
  // The value's first letter, upper case (rad's vlet/vscale); 0 when undefined.
  char letter(Var v) const;
  bool isTrue(Var v) const { return letter(v) == 'T'; }

  void add(Var v, Assignment a) { values_[index(v)].push_back(std::move(a)); }
  // Sets a default (rad's setdefaults): one value, no place.
  void set(Var v, std::string value);
  // Replaces every assignment with `a` (the merged value).
  void replace(Var v, Assignment a) { values_[index(v)].assign(1, std::move(a)); }

 private:
  static std::size_t index(Var v) { return static_cast<std::size_t>(v); }
  std::array<std::vector<Assignment>, kVarCount> values_;
};

// The variable `name` names (a prefix of a variable's name at least as long
// as its nickname, case as written), or none.
std::optional<Var> matchVariable(std::string_view name);

enum class AssignResult { kAssigned, kEmpty, kUnknown };

// One "NAME= value" (or "NAME value") assignment, as Radiance's setvariable
// reads it. kEmpty: no name or no value (rad ignores such lines); kUnknown:
// the name is no variable's (nothing assigned). `text` may hold deleted
// characters marked kDeletedChar (escapes, see loadRif).
AssignResult assign(Variables& vars, std::string_view text, std::optional<rad::FileLoc> where);
inline constexpr char kDeletedChar = 127;

// Reads a .rif file's text: lines (a backslash before the newline continues
// a line), '#' starts a comment, a backslash escapes the next character.
// Throws rad::FormatError "file:line: unknown variable 'NAME'".
void loadRif(Variables& vars, std::string_view text, const std::string& file_name);

// Applies each variable's rule (rad's checkvalues). Returns the warnings
// ("file:line: warning - multiple assignment of variable 'QUALITY'");
// throws rad::FormatError at the offending assignment for an illegal value.
std::vector<std::string> checkValues(Variables& vars);

// rad -e's listing: every assignment, long joined values split over lines.
std::string printVariables(const Variables& vars);

// A FormatError "bad value for variable 'NAME'" at the variable's place.
rad::FormatError badValue(const Variables& vars, Var v);

}  // namespace rif
