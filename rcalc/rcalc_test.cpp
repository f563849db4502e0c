#include "rcalc/rcalc.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rad/error.h"

namespace rcalc {
namespace {

// What rcalc writes for argv (after "rcalc") on `input`, and its warnings.
// The expected outputs below are real rcalc's (Radiance 6) for the same
// commands.
struct Result {
  std::string out;
  std::vector<std::string> warnings;
};

Result runOn(const std::vector<std::string>& args, const std::string& input, const std::string& raypath = ".") {
  std::vector<std::string> argv{"rcalc"};
  argv.insert(argv.end(), args.begin(), args.end());
  const Options options = parseOptions(argv);
  Result result;
  Environment env;
  env.raypath = raypath;
  env.warn = [&](std::string_view m) { result.warnings.emplace_back(m); };
  std::string in_copy = input;
  std::FILE* in = fmemopen(in_copy.data(), in_copy.size(), "r");
  if (input.empty()) in = std::fopen("/dev/null", "r");
  char* buffer = nullptr;
  size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  try {
    run(options, env, in, out);
  } catch (...) {
    std::fclose(in);
    std::fclose(out);
    std::free(buffer);
    throw;
  }
  std::fclose(in);
  std::fclose(out);
  result.out.assign(buffer, size);
  std::free(buffer);
  return result;
}

std::string out(const std::vector<std::string>& args, const std::string& input) { return runOn(args, input).out; }

std::string errorOf(const std::vector<std::string>& args, const std::string& input = "") {
  try {
    runOn(args, input);
  } catch (const rad::Error& e) {
    return e.what();
  }
  return "";
}

const std::string kColumns = "1 2 3\n4 5 6\n  7\t8 9  \n-1e3 2.5x abc\n";

TEST(Rcalc, ColumnsInOutOutputColumns) {
  EXPECT_EQ(out({"-e", "$1=$1+$2;$3=$3*2"}, kColumns), "3\t\t6\n9\t\t12\n15\t\t18\n-997.5\t\t0\n");
  EXPECT_EQ(out({"-e", "$1=in(0);$2=recno;$3=outno"}, kColumns), "3\t1\t1\n3\t2\t2\n3\t3\t3\n3\t4\t4\n");
  EXPECT_EQ(out({"-e", "cond=$1-2;$1=$1;$2=outno"}, kColumns), "4\t1\n7\t2\n");
  EXPECT_EQ(out({"-t,", "-e", "$1=$2"}, kColumns), "0\n0\n0\n0\n");
  EXPECT_EQ(out({"-t,", "-e", "$1=$2*2;$2=in(0)"}, "1,2,3\n,5\n"), "4,3\n10,2\n");
  EXPECT_EQ(out({"-e", "$1=$1", "-in", "2"}, kColumns), "1\n4\n");
  EXPECT_EQ(out({"-e", "$1=$1", "-on", "3"}, kColumns), "1\n4\n7\n");
  EXPECT_EQ(out({"-n", "-e", "$1=PI;$2=rand(3)"}, ""), "3.14159265\t0.318359184\n");
}

TEST(Rcalc, WarningsAndErrors) {
  const Result r = runOn({"-n", "-e", "$1=1/x;x=0"}, "");
  EXPECT_EQ(r.out, "0\n");
  EXPECT_EQ(r.warnings, std::vector<std::string>{"Division by zero"});
  EXPECT_TRUE(runOn({"-w", "-n", "-e", "$1=1/x;x=0"}, "").warnings.empty());
  EXPECT_EQ(runOn({"-n", "-e", "$1=sqrt(-1)"}, "").out, "0\n");  // -n: not folded
  EXPECT_EQ(errorOf({"-e", "$1=sqrt(-1)"}, kColumns), "-e:1:4: bad constant expression");
  EXPECT_EQ(errorOf({"-e", "$1=x"}, kColumns), "-e:1:4: undefined variable 'x'");
  EXPECT_EQ(errorOf({"-e", "$1=1", "-n", "file"}), "file argument(s) incompatible with -n");
  EXPECT_EQ(errorOf({"-p", "-e", "$1=1"}, kColumns), "options -p and -P require -i and -o formats");
  EXPECT_EQ(errorOf({"-e", "cond:1;$1=1"}, kColumns), "cond: defined as constant");
  EXPECT_EQ(errorOf({"-f", "nonexistent.cal", "-e", "$1=1"}), "cannot find file 'nonexistent.cal'");
  EXPECT_EQ(errorOf({"-n", "-e", "$1=$1"}), "no column input");
  EXPECT_EQ(errorOf({"-x"}), "command line error at '-x'");
  EXPECT_EQ(errorOf({"-o", "a$b"}, kColumns), "format error");
}

TEST(Rcalc, InputAndOutputFormats) {
  const std::string pairs = "a=1,b=2\njunk\na=3,b=4 tail\n";
  EXPECT_EQ(out({"-i", "a=${a},b=${b}", "-o", "${b}:${a}"}, pairs), "   2:1\n");
  EXPECT_EQ(out({"-i", "a=${a},b=${b}", "-o", "${b}:${a}", "-p"}, pairs), "   2:1\njunk\na=3,b=4 tail\n");
  EXPECT_EQ(out({"-i", "a=${a},b=${b}", "-o", "[${a+b}]", "-e", "cond=a-2", "-P"}, pairs),
            "a=1,b=2\njunk\na=3,b=4 tail\n");
  EXPECT_EQ(out({"-s", "who=me", "-o", "$(who) ${ 1/3 } ${1e6} |${ 2 }|", "-n"}, ""),
            "    me 0.333333 1000000 |2|\n");
  EXPECT_EQ(out({"-i", "$(name) ${v}", "-o", "$(name)=${v*10}"}, "x 1\nyy 2\n"), "      x=10\n     yy=20\n");
  EXPECT_EQ(out({"-s", "name=x", "-i", "$(name) ${v}", "-o", "$(name)=${v*10}"}, "x 1\nyy 2\n"), "      x=10\n");
}

TEST(Rcalc, BinaryInputAndOutput) {
  const double in[] = {1.5, 2.0, -3.0, 4.25};
  const std::string bytes(reinterpret_cast<const char*>(in), sizeof in);
  EXPECT_EQ(out({"-id2", "-e", "$1=$1+$2;$2=in(0)"}, bytes), "3.5\t2\n1.25\t2\n");
  const std::string d = out({"-id", "-e", "$2=$1*2", "-od"}, bytes);
  ASSERT_EQ(d.size(), 4 * 2 * sizeof(double));
  double v[8];
  std::memcpy(v, d.data(), d.size());
  EXPECT_EQ(v[0], 0);  // the missing column 1
  EXPECT_EQ(v[1], 3);
  EXPECT_EQ(v[7], 8.5);
  const std::string f = out({"-e", "$1=$1", "-oF"}, "1\n");
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(static_cast<unsigned char>(f[0]), 0x3f);  // big-endian 1.0f
  EXPECT_EQ(static_cast<unsigned char>(f[1]), 0x80);
}

TEST(Rcalc, FilesAreFoundOnRaypathThenInTheToolchainLibrary) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rcalc_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "mine.cal") << "twice(x) = 2*x;\n";
  const Result r = runOn({"-f", "mine.cal", "-f", "rayinit.cal", "-n", "-e", "$1=twice(sq(3))"}, "", dir.string());
  EXPECT_EQ(r.out, "18\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rcalc
