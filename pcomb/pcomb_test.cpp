#include "pcomb/pcomb.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rad/error.h"

namespace pcomb {
namespace {

namespace fs = std::filesystem;

TEST(PcombOptions, GlobalOptionsThenInputsWithTheirCoefficients) {
  const Options o = parseOptions({"pcomb", "-w", "-h", "-ff", "-x", "8", "-e", "lo=1", "-f", "f.cal", "-o", "-s",
                                  "2", "a.hdr", "-c", "1", ".5", "2", "-s", "3", "-", "!cmd"});
  EXPECT_TRUE(o.no_warnings);
  EXPECT_FALSE(o.echo_header);
  EXPECT_TRUE(o.float_out);
  ASSERT_EQ(o.globals.size(), 3u);
  EXPECT_EQ(o.globals[0].kind, 'x');
  EXPECT_EQ(o.globals[2].text, "f.cal");
  ASSERT_EQ(o.inputs.size(), 3u);
  EXPECT_TRUE(o.inputs[0].original);
  EXPECT_EQ(o.inputs[0].coef[0], 2);
  EXPECT_FALSE(o.inputs[1].original);
  EXPECT_EQ(o.inputs[1].name, "-");
  EXPECT_EQ(o.inputs[1].coef[1], 1.5f);
  EXPECT_EQ(o.inputs[1].coef[2], 6);
  EXPECT_EQ(o.inputs[2].name, "!cmd");
  EXPECT_THROW(parseOptions({"pcomb", "a.hdr", "-e", "x"}), rad::FormatError);  // -e after an input
  EXPECT_THROW(parseOptions({"pcomb", "-x"}), rad::FormatError);
}

// A folder with a small picture (written by pcomb itself from nothing).
class Pcomb : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pcomb_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "a.hdr", std::ios::binary) << run({"-x", "9", "-y", "5", "-e", "ro=x;go=y;bo=x*y/10"});
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const char* name) const { return (dir_ / name).string(); }

  // pcomb's output for the arguments after "pcomb"; throws what it throws.
  std::string run(const std::vector<std::string>& args, int threads = 2) {
    std::vector<std::string> argv{"pcomb"};
    argv.insert(argv.end(), args.begin(), args.end());
    Environment env;
    env.raypath = ".";
    env.threads = threads;
    env.warn = [this](std::string_view m) { warnings_.emplace_back(m); };
    char* buffer = nullptr;
    size_t size = 0;
    std::FILE* out = open_memstream(&buffer, &size);
    try {
      runWith(parseOptions(argv), env, out);
    } catch (...) {
      std::fclose(out);
      std::free(buffer);
      throw;
    }
    std::fclose(out);
    std::string s(buffer, size);
    std::free(buffer);
    return s;
  }
  static void runWith(const Options& o, const Environment& e, std::FILE* out) { pcomb::run(o, e, stdin, out); }

  std::string errorOf(const std::vector<std::string>& args) {
    try {
      run(args);
    } catch (const rad::Error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::vector<std::string> warnings_;
};

TEST_F(Pcomb, SameOutputWhateverTheThreads) {
  const std::vector<std::string> args{"-h", "-e", "ro=ri(1,1,1)*2;go=sqrt(gi(1)-1);bo=rand(x+y*9)", path("a.hdr")};
  const std::string one = run(args, 1);
  const std::vector<std::string> warned = warnings_;
  warnings_.clear();
  const std::string four = run(args, 4);
  EXPECT_EQ(one.substr(one.find("\n\n")), four.substr(four.find("\n\n")));
  EXPECT_EQ(warned, warnings_);  // in pixel order
  EXPECT_FALSE(warned.empty());
  EXPECT_EQ(warned[0], "sqrt(): domain error");
}

TEST_F(Pcomb, BadInputIsRefusedBeforeAnyOutput) {
  std::ofstream(path("bad.hdr")) << "#?RADIANCE\nFORMAT=ascii\n\n-Y 1 +X 1\n";
  const std::string small = run({"-x", "3", "-y", "2", "-e", "lo=1"});
  std::ofstream(path("small.hdr"), std::ios::binary) << small;
  EXPECT_EQ(errorOf({path("a.hdr"), path("small.hdr")}), path("small.hdr") + ": resolution mismatch");
  EXPECT_EQ(errorOf({path("bad.hdr")}), path("bad.hdr") + ": not a Radiance picture or float matrix");
  EXPECT_EQ(errorOf({"-e", "ro=nothing", path("a.hdr")}), "-e:1:4: undefined variable 'nothing'");
  EXPECT_EQ(errorOf({"-e", "ro=ri(1", path("a.hdr")}), "-e:1:8: ')' expected after the arguments of 'ri'");
  EXPECT_EQ(errorOf({"-x", "0", "-e", "lo=1"}), "illegal output resolution");
  EXPECT_EQ(errorOf({"-f", "nonexistent.cal", "-e", "lo=1"}), "cannot find file 'nonexistent.cal'");
  EXPECT_NE(errorOf({path("missing.hdr")}).find("missing.hdr"), std::string::npos);
}

TEST_F(Pcomb, XAndYAreTheUsersWhenDefined) {
  // A definition of x replaces the pixel position, as in pcomb.
  const std::string out = run({"-h", "-ff", "-x", "2", "-y", "1", "-e", "x=7;lo=x+y"});
  const std::string data = out.substr(out.find("\n\n") + 2);
  ASSERT_EQ(data.size(), 2 * sizeof(float));
  float v[2];
  std::memcpy(v, data.data(), sizeof v);
  EXPECT_EQ(v[0], 7);
  EXPECT_EQ(v[1], 7);
}

}  // namespace
}  // namespace pcomb
