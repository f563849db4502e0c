#pragma once
// The word handling rad applies to variable values (Radiance's nextword,
// atos, sskip2, addarg): values are single-space separated words, scene
// lists may quote a file name, and option strings are built by appending
// " word". Kept apart so that every part of rad splits words alike.
#include <string>
#include <string_view>
#include <vector>

namespace rif {

// The first blank-delimited word of `text` (leading blanks skipped).
std::string firstWord(std::string_view text);

// `text` after its first `n` words and the blanks after them.
std::string_view skipWords(std::string_view text, int n);

// The words of a file list, a word in double or single quotes kept whole
// (without its quotes), as Radiance's nextword splits scene= and illum=.
std::vector<std::string> fileWords(std::string_view text);

// Appends " arg" to `out`: how rad builds every command and option string,
// so an empty `arg` still leaves its space (rad's commands show it).
void addArg(std::string& out, std::string_view arg);

// C's isspace in the "C" locale, for a char of any value.
bool isBlank(char c);

// printf-style formatting into a std::string (one number at a time here).
std::string format(const char* fmt, double value);
std::string formatInt(const char* fmt, int value);

// Radiance's atoi/atof on a value: leading blanks, then as much of a number
// as there is (0 without one).
int leadingInt(std::string_view text);
double leadingReal(std::string_view text);

}  // namespace rif
