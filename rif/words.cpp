#include "rif/words.h"

#include <cstdio>
#include <cstdlib>

namespace rif {

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

std::string firstWord(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size() && isBlank(text[i])) ++i;
  std::size_t j = i;
  while (j < text.size() && !isBlank(text[j])) ++j;
  return std::string(text.substr(i, j - i));
}

std::string_view skipWords(std::string_view text, int n) {
  std::size_t i = 0;
  while (i < text.size() && isBlank(text[i])) ++i;
  for (; n > 0; --n) {
    while (i < text.size() && !isBlank(text[i])) ++i;
    while (i < text.size() && isBlank(text[i])) ++i;
  }
  return text.substr(i);
}

std::vector<std::string> fileWords(std::string_view text) {
  std::vector<std::string> words;
  std::size_t i = 0;
  for (;;) {
    while (i < text.size() && isBlank(text[i])) ++i;
    if (i >= text.size()) return words;
    char quote = 0;
    if (text[i] == '"' || text[i] == '\'') quote = text[i++];
    std::string word;
    while (i < text.size() && (quote != 0 ? text[i] != quote : !isBlank(text[i]))) word.push_back(text[i++]);
    if (quote != 0 && i < text.size()) ++i;
    words.push_back(std::move(word));
  }
}

void addArg(std::string& out, std::string_view arg) {
  out.push_back(' ');
  out.append(arg);
}

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

std::string formatInt(const char* fmt, int value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

int leadingInt(std::string_view text) {
  const std::string s(text);
  const long v = std::strtol(s.c_str(), nullptr, 10);
  if (v > 2147483647L) return 2147483647;
  if (v < -2147483647L) return -2147483647;
  return static_cast<int>(v);
}

double leadingReal(std::string_view text) {
  const std::string s(text);
  return std::strtod(s.c_str(), nullptr);
}

}  // namespace rif
