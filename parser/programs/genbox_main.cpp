// genbox: Radiance's genbox, in-process.
#include <cstdio>
#include <string>
#include <vector>

#include "parser/error.h"
#include "parser/genbox.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  try {
    const std::string out = parser::genbox(args);
    std::fwrite(out.data(), 1, out.size(), stdout);
    if (std::fflush(stdout) != 0) {
      std::fprintf(stderr, "genbox: error writing standard output\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "genbox: %s\n", e.what());
    return 1;
  }
  return 0;
}
