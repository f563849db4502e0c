#pragma once
// pfilt's command line: the options as an immutable value, and the parser.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace pfilt {

// An output dimension: either an explicit count, or a ratio of the input size.
struct SizeRequest {
  int count = 0;       // > 0: exactly this many; 0: input size times `ratio`
  double ratio = 1.0;  // from "/f": 1/f
};

struct Options {
  SizeRequest x, y;
  double output_aspect = 0.0;  // -p; only values above .01 take effect
  bool correct_aspect = false; // -c (toggle)
  // The exposure vector from -e/-er/-eg/-eb, in single precision as Radiance
  // keeps it, so that repeated scalings round the same way.
  std::array<float, 3> exposure = {1.f, 1.f, 1.f};
  std::optional<std::string> lamp_type;  // -t
  std::string lamp_table = "lamp.tab";   // -f
  bool single_pass = false;              // -1 / -2
  double radius = 0.0;                   // -r (and -m's default)
  double threshold = 0.0;                // -m
  double hot_level = 100.0;              // -h
  int star_lines = 0;                    // -n N gives N/2 lines
  double star_spread = 1e-4;             // -s
  bool average_hot = false;              // -a (toggle)

  std::string input = "-";  // "-" is standard input
  // Program name and options, without the input file: what goes in the header.
  std::vector<std::string> command_line;
};

// Parses argv (argv[0] is the program name). Throws rad::FormatError with a
// message meant to follow "pfilt: ".
Options parseOptions(const std::vector<std::string>& argv);

// Strict number parsing: the whole text must be a number (no trailing junk).
// Throw rad::FormatError("bad value for -o: \"text\"").
double parseReal(const std::string& text, const std::string& option);
int parseInt(const std::string& text, const std::string& option);

}  // namespace pfilt
