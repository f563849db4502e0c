#pragma once
// Errors thrown by the rad library. Only programs' main() print them.
#include <stdexcept>
#include <string>

namespace rad {

// A problem with the content of an input (picture, header, option). The message
// already names the input ("file: reason" or "file:line: reason").
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The operating system refused a read or a write.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rad
