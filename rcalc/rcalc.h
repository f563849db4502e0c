#pragma once
// rcalc: Radiance's record calculator. Each input record (a line of columns,
// binary numbers, or a record matched by an -i format) gives values to $1,
// $2, ... (or to the format's variables); each output column $N = expr (or
// the -o format) is computed and written, for the records where `cond`, if
// defined, is positive. Expressions come from -e and from files (-f, found
// along RAYPATH and then in the toolchain's library).
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rad/raypath.h"

namespace rcalc {

struct Options {
  // -e expressions and -f files, in order (files by the name given).
  struct Definitions {
    bool is_file = false;
    std::string text;
  };
  std::vector<Definitions> definitions;
  std::vector<std::pair<std::string, std::string>> string_presets;  // -s name=value
  bool blanks_equal = true;   // -b toggles: blanks in formats match any run of blanks
  bool ignore_eol = false;    // -l toggles: newlines are blanks
  int passive = 0;            // -p 1, -P -1: copy unmatched input
  char separator = '\t';      // -tS: the column separator
  bool no_input = false;      // -n: one output record, no input
  long input_limit = 0;       // -in N (0: all)
  long output_limit = 0;      // -on N (0: all)
  char input_type = 'a';      // -ia, -id[N], -iD[N] (byte-swapped), -if[N], -iF[N]
  int binary_columns = 0;     // N of the binary input types (1 when not given)
  char output_type = 'a';     // -oa, -od, -oD, -of, -oF
  std::optional<std::string> input_format;   // -i: inline (has a '$') or a file
  std::optional<std::string> output_format;  // -o
  bool no_warnings = false;   // -w toggles
  bool unbuffered = false;    // -u toggles: flush after each record
  std::vector<std::string> files;  // inputs; none: standard input
};

// Parses rcalc's command line (argv[0] first). Throws rad::FormatError for a
// bad option.
Options parseOptions(const std::vector<std::string>& argv);

struct Environment {
  std::string raypath;  // RAYPATH, or rad::kDefaultRaypath
  std::string library = rad::toolchainLibrary({});  // the toolchain's own, searched after raypath
  // Radiance's warnings ("Division by zero", ...); none with -w.
  std::function<void(std::string_view)> warn;
};

// Runs rcalc on `in` (when there are no input files) and writes to `out`.
// Throws rad::FormatError for bad expressions or input (before any output
// for the expressions), rad::IoError for a file that cannot be read.
void run(const Options& options, const Environment& environment, std::FILE* in, std::FILE* out);

}  // namespace rcalc
