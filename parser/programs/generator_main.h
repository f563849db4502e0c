#pragma once
// The main() of a generator program (gensky, gendaylit): the text is built
// whole first, so an error leaves standard output empty; the warnings go to
// standard error; a command line refused with UsageError gets
// "program: reason" and the program's usage summary, status 1.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "parser/gen_input.h"
#include "parser/generator.h"
#include "rad/program.h"
#include "rad/raypath.h"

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

// The main() of genprism, genrev, genworm and gensurf: standard input and
// RAYPATH as the real programs read them; a GeneratorFailure is printed as
// the real program words it (no "program:" prefix), status 1.
inline int runInputGenerator(const char* program,
                             GeneratorOutput (*generate)(const std::vector<std::string>&, const GeneratorInput&),
                             int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  std::string input;
  bool have_input = false;
  GeneratorInput in;
  in.read_stdin = [&]() -> const std::string& {
    if (!have_input) {
      input.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
      have_input = true;
    }
    return input;
  };
  if (const char* raypath = std::getenv("RAYPATH")) in.ctx.raypath = raypath;
  in.ctx.library = rad::toolchainLibrary(rad::executablePath());
  in.ctx.max_output = static_cast<std::size_t>(-1);
  return rad::runProgram(program, [&] {
    GeneratorOutput out;
    try {
      out = generate(args, in);
    } catch (const GeneratorFailure& e) {
      for (const std::string& w : out.warnings) std::fprintf(stderr, "%s\n", w.c_str());
      std::fprintf(stderr, "%s\n", e.what());
      return rad::kExitBadInput;
    }
    for (const std::string& w : out.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    std::fwrite(out.text.data(), 1, out.text.size(), stdout);
    return 0;
  });
}

}  // namespace parser
