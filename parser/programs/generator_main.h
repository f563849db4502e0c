#pragma once
// The main() of a generator program (gensky, gendaylit): the text is built
// whole first, so an error leaves standard output empty; the warnings go to
// standard error; a command line refused with UsageError gets
// "program: reason" and the program's usage summary, status 1.
#include <cstdio>
#include <string>
#include <vector>

#include "parser/generator.h"
#include "rad/program.h"

namespace parser {

inline int runGenerator(const char* program, GeneratorOutput (*generate)(const std::vector<std::string>&),
                        const char* usage, int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  return rad::runProgram(program, [&] {
    GeneratorOutput out;
    try {
      out = generate(args);
    } catch (const UsageError& e) {
      std::fprintf(stderr, "%s: %s\n%s", program, e.what(), usage);
      return rad::kExitBadInput;
    }
    for (const std::string& w : out.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    std::fwrite(out.text.data(), 1, out.text.size(), stdout);
    return 0;
  });
}

}  // namespace parser
