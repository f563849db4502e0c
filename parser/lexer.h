#pragma once
// Character input and the word rules of Radiance's scene reader: white-space
// separated words with " or ' quoting anywhere in a word (fgetword),
// escaped-newline command lines (fgetline), and the integer and real formats
// that readfargs accepts (isint, isflt).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace parser {

// A buffered byte stream over a file, standard input or a string, counting lines.
class Input {
 public:
  static constexpr int kEof = -1;

  // Reads `text` (the Input keeps its own copy).
  explicit Input(std::string text);
  // Opens `path`, named `display_name` in messages; throws rad::IoError
  // "display_name: cannot open file: reason" on failure (and "display_name:
  // read error: reason" when a read fails later).
  static Input openFile(const std::string& path, const std::string& display_name);
  // Standard input (not closed afterwards).
  static Input standardInput();

  Input(Input&&) noexcept = default;
  Input& operator=(Input&&) noexcept = default;
  ~Input();

  int get() {
    if (pos_ == end_ && !refill()) return kEof;
    const int c = static_cast<unsigned char>(buf_[pos_++]);
    if (c == '\n') ++line_;
    return c;
  }
  // Puts back the character just read by get() (not kEof).
  void unget() {
    --pos_;
    if (buf_[pos_] == '\n') --line_;
  }
  int line() const { return line_; }

  // Fast path for readWord(): when the whole next word (unquoted) lies in
  // the buffer, appends it to `word`, consumes it and returns true. Leaves
  // the input just after any white space it skipped otherwise.
  bool takePlainWord(std::string& word);

 private:
  Input() = default;
  bool refill();

  std::vector<char> buf_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::FILE* file_ = nullptr;
  bool own_file_ = false;
  std::string name_;  // the file's name in messages
  int line_ = 1;
};

// Skips white space; returns the next character without consuming it, or kEof.
int peekNonspace(Input& in);

// Reads the next word into `word` (quotes removed). Returns false at end of
// input with nothing read.
bool readWord(Input& in, std::string& word);

// Reads a line from the current position up to an unescaped newline (which is
// consumed, not stored); a backslash-newline pair is kept, as fgetline does.
void readCommandLine(Input& in, std::string& line);

// Reads the rest of the line including its newline (if any) into `text`.
void readRestOfLine(Input& in, std::string& text);

// isint: optional sign, at least one digit, nothing else.
bool isIntegerWord(std::string_view s);
// isflt: optional sign, digits with optional '.' and fraction (at least one
// digit in all), optional e|E followed by an integer. No inf, nan or hex.
bool isRealWord(std::string_view s);
// Converts a word that passed isRealWord() (as atof would).
double toReal(std::string_view s);
// Converts a word that passed isIntegerWord(); nullopt if out of range.
std::optional<long long> toInteger(std::string_view s);

// Writes a word so that readWord() gives it back (Radiance's fputword).
void appendWord(std::string& out, std::string_view word);

}  // namespace parser
