#include "cal/error.h"

#include <utility>

namespace cal {

namespace {
std::string format(const std::string& file, int line, int column, const std::string& reason,
                   const std::string& prefix) {
  std::string text = prefix.empty() ? "" : prefix + ": ";
  if (line > 0) {
    text += file + ':' + std::to_string(line) + ':' + std::to_string(column);
  } else if (column > 0) {
    text += file + ": column " + std::to_string(column);
  } else {
    text += file;
  }
  return text + ": " + reason;
}
}  // namespace

CalError::CalError(std::string file, int line, int column, std::string reason, std::string prefix)
    : std::runtime_error(format(file, line, column, reason, prefix)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      reason_(std::move(reason)),
      prefix_(std::move(prefix)) {}

}  // namespace cal
