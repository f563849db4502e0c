// gensky: Radiance's gensky (parser/gensky.h). The sky is built whole first,
// so an error leaves standard output empty.
#include <cstdio>
#include <string>
#include <vector>

#include "parser/gensky.h"
#include "rad/program.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  return rad::runProgram("gensky", [&] {
    parser::GeneratorOutput out;
    try {
      out = parser::gensky(args);
    } catch (const parser::UsageError& e) {
      std::fprintf(stderr,
                   "gensky: %s\n"
                   "Usage: gensky month day time [options]\n"
                   "   Or: gensky -ang altitude azimuth [options]\n"
                   "   Or: gensky -defaults\n",
                   e.what());
      return rad::kExitBadInput;
    }
    for (const std::string& w : out.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    std::fwrite(out.text.data(), 1, out.text.size(), stdout);
    return 0;
  });
}
