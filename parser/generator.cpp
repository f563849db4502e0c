#include "parser/generator.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include "rad/maths.h"

namespace parser {

void useError(const std::string& reason) { throw UsageError("Use error - " + reason); }

SkyStart parseSkyStart(const std::vector<std::string>& argv) {
  if (argv.size() < 4) useError("arg count");
  SkyStart start;
  if (argv[1] == "-ang") {
    start.altitude = leadingReal(argv[2]) * (rad::kPi / 180);
    start.azimuth = leadingReal(argv[3]) * (rad::kPi / 180);
    return start;
  }
  start.month = leadingInt(argv[1]);
  if (start.month < 1 || start.month > 12) useError("bad month");
  start.day = leadingInt(argv[2]);
  if (start.day < 1 || start.day > 31) useError("bad day");
  return start;
}

bool OptionWords::next() {
  if (++at_ >= argv_.size()) return false;
  option_ = at_;
  if (word()[0] != '-' && word()[0] != '+') useError("bad option");
  return true;
}

const std::string& OptionWords::value() {
  if (at_ + 1 >= argv_.size()) useError("missing value after " + word());
  return argv_[++at_];
}

void appendFormat(std::string& out, const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::va_list again;
  va_copy(again, args);
  char buf[256];
  const int n = std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  if (n >= 0 && static_cast<std::size_t>(n) < sizeof buf) {
    out.append(buf, static_cast<std::size_t>(n));
  } else if (n > 0) {  // a huge number printed with %f
    const std::size_t at = out.size();
    out.resize(at + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(out.data() + at, static_cast<std::size_t>(n) + 1, format, again);
    out.resize(at + static_cast<std::size_t>(n));
  }
  va_end(again);
}

double leadingReal(const std::string& word) { return std::strtod(word.c_str(), nullptr); }

int leadingInt(const std::string& word) {
  // atoi is strtol cut to an int (glibc keeps the low bits).
  return static_cast<int>(std::strtol(word.c_str(), nullptr, 10));
}

}  // namespace parser
