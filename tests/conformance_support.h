#pragma once
// What the conformance tests share: running a command for its output, and
// reading a figure (mean_ratio, within0.1, rel_rmse, ...) from what pcompare
// prints.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace conformance {

// Standard output of a shell command ("" when it cannot run).
inline std::string commandOutput(const std::string& command) {
  std::string text;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) text += buf;
    ::pclose(p);
  }
  return text;
}

// The number after "key=" in pcompare's output, or -1 when there is none.
inline double field(const std::string& text, const std::string& key) {
  const auto at = text.find(key + "=");
  if (at == std::string::npos) return -1;
  return std::atof(text.c_str() + at + key.size() + 1);
}

}  // namespace conformance
