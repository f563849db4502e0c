// pcompare: numeric and perceptual (Daly VDP) comparison of two Radiance pictures.
// Exit status 0 pass, 1 fail (a -rel/-rms/-max/-within/-vdp threshold exceeded),
// 2 error (message on standard error).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "pcompare/pcompare.h"

int main(int argc, char** argv) {
  try {
    std::string report;
    const int status = pcompare::runPcompare(std::vector<std::string>(argv, argv + argc), report);
    std::fputs(report.c_str(), stdout);
    return std::fflush(stdout) == 0 ? status : pcompare::kExitError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcompare: %s\n", e.what());
    return pcompare::kExitError;
  }
}
