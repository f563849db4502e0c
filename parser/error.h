#pragma once
// The exception the parser throws for bad scene input, and the places in scene
// input its messages name ("file:line: type 'name': what is wrong"). Files
// the operating system will not open or read are rad::IoError instead. Only
// programs' main() print them.
#include <string>
#include <utility>

#include "rad/error.h"

namespace parser {

// A place in scene input: a line of a file, or a line of an inline command's
// output. The latter is located at the command's own line, and `within` says
// where in its output ("output of '!genbox m b 1 1 1', line 3").
struct Place {
  rad::FileLoc loc;
  std::string within;  // empty for a line of a file

  // "file:line", or "file:line: within".
  std::string toString() const {
    return within.empty() ? loc.toString() : loc.toString() + ": " + within;
  }
  // A reason prefixed with `within`, for an error located at `loc`.
  std::string explain(const std::string& reason) const {
    return within.empty() ? reason : within + ": " + reason;
  }
};

// Where the lines of one scene stream are: in a file (or a stream named like
// one, "standard input"), or in the output of the inline command at a place.
class StreamOrigin {
 public:
  static StreamOrigin file(std::string name) {
    return StreamOrigin(Place{rad::FileLoc{std::move(name)}, {}}, true);
  }
  static StreamOrigin commandOutput(const Place& command, const std::string& command_text) {
    return StreamOrigin(
        Place{command.loc, command.explain("output of '!" + command_text + "', line ")}, false);
  }

  // Objects of binary scene data, numbered instead of lined: object N of the
  // stream is placed as "name: object N".
  static StreamOrigin numberedObjects(std::string name) {
    return StreamOrigin(Place{rad::FileLoc{std::move(name)}, "object "}, false);
  }

  // The place of line `line` of the stream.
  Place at(int line) const {
    if (in_file_) return Place{rad::FileLoc{base_.loc.file, line}, {}};
    return Place{base_.loc, base_.within + std::to_string(line)};
  }

 private:
  StreamOrigin(Place base, bool in_file) : base_(std::move(base)), in_file_(in_file) {}
  Place base_;  // a file's name, or the command's place with "output of ..., line "
  bool in_file_;
};

class SceneError : public rad::FormatError {
 public:
  using rad::FormatError::FormatError;
  // An error at a place of scene input.
  SceneError(const Place& place, const std::string& reason)
      : rad::FormatError(place.loc, place.explain(reason)) {}
};

}  // namespace parser
