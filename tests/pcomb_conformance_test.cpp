// pcomb against real pcomb's outputs (tests/data/pcomb): the same header
// (but for CAPDATE= and GMT=) and the same pixels, byte for byte, whatever
// the number of threads.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pcomb/pcomb.h"
#include "rad/error.h"

namespace {

const std::string kDir = CAPICT_PCOMB_DATA_DIR;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The output less its date lines.
std::string withoutDates(const std::string& out) {
  std::string kept;
  size_t at = 0;
  const size_t header_end = out.find("\n\n");
  while (at < out.size()) {
    const size_t end = out.find('\n', at);
    if (at > header_end || end == std::string::npos) {
      kept += out.substr(at);
      break;
    }
    const std::string line = out.substr(at, end - at + 1);
    if (line.rfind("CAPDATE=", 0) != 0 && line.rfind("GMT=", 0) != 0) kept += line;
    at = end + 1;
  }
  return kept;
}

// Ours for one command line; "" and the error when it fails.
std::string ours(const std::vector<std::string>& argv, int threads, std::string& error) {
  pcomb::Environment env;
  env.raypath = CAPICT_LIB_DIR;
  env.threads = threads;
  char* buffer = nullptr;
  size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  try {
    const pcomb::Options options = pcomb::parseOptions(argv);
    pcomb::run(options, env, stdin, out);
  } catch (const rad::Error& e) {
    error = e.what();
  }
  std::fclose(out);
  std::string result(buffer, size);
  std::free(buffer);
  return error.empty() ? result : "";
}

TEST(PcombConformance, EveryCaseEqualsRealPcomb) {
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(kDir);  // the cases name their inputs relatively
  std::istringstream cases(readFile("cases.txt"));
  std::string line;
  int n = 0;
  while (std::getline(cases, line)) {
    if (line.empty() || line[0] == '#') continue;
    ++n;
    std::vector<std::string> argv{"pcomb"};
    std::istringstream words(line);
    std::string w;
    while (words >> w) argv.push_back(w);
    const std::string expected = readFile("expected/" + std::to_string(n) + ".out");
    const bool real_failed = readFile("expected/" + std::to_string(n) + ".err").find("status") != std::string::npos;
    for (const int threads : {1, 3}) {
      std::string error;
      const std::string got = ours(argv, threads, error);
      if (real_failed) {
        EXPECT_FALSE(error.empty()) << "case " << n << ": " << line << " should fail";
        continue;
      }
      EXPECT_EQ(error, "") << "case " << n << ": " << line;
      EXPECT_TRUE(withoutDates(got) == withoutDates(expected))
          << "case " << n << " (" << threads << " threads): " << line << "\n--- ours\n"
          << withoutDates(got).substr(0, 600) << "\n--- real\n"
          << withoutDates(expected).substr(0, 600);
    }
  }
  EXPECT_GE(n, 20);
  std::filesystem::current_path(before);
}

}  // namespace
