// libFuzzer entry for the command lines of genprism, genrev, genworm and
// gensurf, in-process: any arguments and standard input either give text or
// are refused with SceneError (GeneratorFailure is one); nothing else may
// happen (no crash, no other exception, no huge allocation, no file read).
//
// The first byte picks the generator and, for the three that evaluate
// functions, the segment counts (1 to 8, so that a run stays short); the
// rest is split at newlines into the words after "program mat name", up to
// a line "--" after which everything is standard input (vertices, data).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "parser/error.h"
#include "parser/genprism.h"
#include "parser/genrev.h"
#include "parser/gensurf.h"
#include "parser/genworm.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int which = data[0] & 3;
  const std::string count = std::to_string(1 + ((data[0] >> 2) & 7));
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  static const char* const kNames[] = {"genprism", "genrev", "genworm", "gensurf"};
  std::vector<std::string> argv = {kNames[which], "m", "n"};
  std::string input;
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string word = text.substr(at, end - at);
    at = end + 1;
    if (word == "--") {
      if (at < text.size()) input = text.substr(at);
      break;
    }
    argv.push_back(std::move(word));
  }
  // The counts: nseg (genrev 5, genworm 7), m and n (gensurf 6, 7).
  const auto setCount = [&](std::size_t i) {
    if (i < argv.size()) argv[i] = count;
  };
  if (which == 1) setCount(5);
  if (which == 2) setCount(7);
  if (which == 3) {
    setCount(6);
    setCount(7);
  }
  parser::GeneratorInput in;
  in.ctx.policy = parser::CommandPolicy::no_shell;
  in.ctx.allow_file_reads = false;
  in.ctx.max_output = 1 << 20;
  in.read_stdin = [&input]() -> const std::string& { return input; };
  try {
    switch (which) {
      case 0: (void)parser::genprism(argv, in); break;
      case 1: (void)parser::genrev(argv, in); break;
      case 2: (void)parser::genworm(argv, in); break;
      default: (void)parser::gensurf(argv, in); break;
    }
  } catch (const parser::SceneError&) {
  }
  return 0;
}
