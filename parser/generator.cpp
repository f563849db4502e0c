#include "parser/generator.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace parser {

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
