#pragma once
// pcomb: Radiance's picture combiner. Equal-sized Radiance pictures (or
// float matrices) are combined pixel by pixel: by default the sum of the
// inputs times their -s and -c coefficients, or the values of ro, go, bo
// (or lo, black and white) defined by -e and -f in the function language,
// where ri(n), gi(n), bi(n), li(n) read input n (with optional x and y
// offsets), x and y are the output position and the rest of pcomb's names
// are defined (README.md, "pcomb").
#include <cstdio>
#include <ctime>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "rad/raypath.h"

namespace pcomb {

struct Options {
  // -x, -y, -e and -f, in command-line order.
  struct Global {
    char kind = 'e';  // 'x', 'y', 'e' or 'f'
    std::string text;
  };
  std::vector<Global> globals;
  bool no_warnings = false;  // -w toggles
  bool echo_header = true;   // -h toggles
  bool float_out = false;    // -ff: a float matrix instead of a picture
  struct Input {
    std::string name;        // a file, "-" for standard input, "!command"
    bool original = false;   // -o: undo the input's exposure
    float coef[3] = {1, 1, 1};  // -s and -c
  };
  std::vector<Input> inputs;
  std::vector<std::string> argv;  // for the header
};

// Parses pcomb's command line (argv[0] first). Throws rad::FormatError (the
// usage) for a bad option.
Options parseOptions(const std::vector<std::string>& argv);

struct Environment {
  std::string raypath;  // RAYPATH, or rad::kDefaultRaypath
  std::string library = rad::toolchainLibrary({});  // the toolchain's own, searched after raypath
  std::function<void(std::string_view)> warn;  // Radiance's warnings; none with -w
  std::tm local_time{};  // CAPDATE=
  std::tm gmt{};         // GMT=
  int threads = 1;       // output pixels of a row evaluated in parallel
};

// Runs pcomb, reading "-" from `in`, writing the result to `out`. Throws
// rad::FormatError for bad input or expressions (before any output for
// those found in headers and expressions), rad::IoError when an input
// cannot be opened or read.
void run(const Options& options, const Environment& environment, std::FILE* in, std::FILE* out);

}  // namespace pcomb
