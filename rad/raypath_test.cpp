#include "rad/raypath.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rad/library_dir.h"

namespace rad {
namespace {

namespace fs = std::filesystem;

// A fresh folder for each test, with directories a/ and b/ in it; relative
// search paths are resolved from it (the base_dir argument).
class Raypath : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("capict_raypath_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "a");
    fs::create_directories(root_ / "b");
  }
  void TearDown() override { fs::remove_all(root_); }

  void touch(const std::string& relative) {
    fs::create_directories((root_ / relative).parent_path());
    std::ofstream(root_ / relative) << "x\n";
  }
  std::optional<std::string> find(const std::string& name, const std::string& search_path) const {
    return findOnRaypath(name, search_path, root_.string());
  }

  fs::path root_;
};

TEST_F(Raypath, DirectoriesAreTriedInOrder) {
  touch("b/lamp.tab");
  EXPECT_EQ(find("lamp.tab", "a:b"), "b/lamp.tab");
  touch("a/lamp.tab");
  EXPECT_EQ(find("lamp.tab", "a:b"), "a/lamp.tab");
  EXPECT_EQ(find("lamp.tab", "b:a"), "b/lamp.tab");
  EXPECT_EQ(find("lamp.tab", "a/:b"), "a/lamp.tab");  // no doubled '/'
}

TEST_F(Raypath, NamesWithASlashInsideAreSearchedToo) {
  touch("b/sub/f.cal");
  EXPECT_EQ(find("sub/f.cal", "a:b"), "b/sub/f.cal");
}

TEST_F(Raypath, EmptyEntryAndEmptyPathMeanTheCurrentDirectory) {
  touch("here.rad");
  EXPECT_EQ(find("here.rad", ""), "here.rad");
  EXPECT_EQ(find("here.rad", "a::b"), "here.rad");
  EXPECT_EQ(find("here.rad", std::string(kDefaultRaypath)), "here.rad");
  // As in Radiance's getpath(), a trailing ':' is no empty entry.
  EXPECT_EQ(find("here.rad", "a:"), std::nullopt);
}

TEST_F(Raypath, AbsoluteNamesAreUsedAsTheyAre) {
  touch("a/abs.rad");
  const std::string abs = (root_ / "a" / "abs.rad").string();
  EXPECT_EQ(find(abs, "b"), abs);
  EXPECT_EQ(findOnRaypath(abs, "", "/nonexistent"), abs);  // base_dir does not apply
  touch("b/abs.rad");
  const std::string missing = (root_ / "nowhere" / "abs.rad").string();
  EXPECT_EQ(find(missing, "a:b"), std::nullopt);  // not looked for along the path
}

TEST_F(Raypath, DotRelativeNamesAreNotSearched) {
  touch("a/rel.rad");
  EXPECT_EQ(find("./rel.rad", "a"), std::nullopt);
  touch("rel.rad");
  EXPECT_EQ(find("./rel.rad", "a"), "./rel.rad");
  EXPECT_EQ(findOnRaypath("../rel.rad", "", (root_ / "b").string()), "../rel.rad");
}

TEST_F(Raypath, MissingFileIsNullopt) {
  EXPECT_EQ(find("no-such.tab", "a:b"), std::nullopt);
  EXPECT_EQ(find("no-such.tab", ""), std::nullopt);
  EXPECT_EQ(find("", "a:b"), std::nullopt);
}

TEST(ToolchainLibrary, IsSearchedAfterTheGivenPathAndHoldsRayinit) {
  const std::string path = withToolchainLibrary("a:b", "/lib1:/lib2");
  EXPECT_EQ(path, "a:b:/lib1:/lib2");
  EXPECT_EQ(withToolchainLibrary("", "/l"), ":/l");  // the current directory first
  EXPECT_EQ(withToolchainLibrary("a:", "/l"), "a:/l");
  // The build tree's programs find the source tree's lib/rayinit.cal.
  const std::optional<std::string> found = findOnRaypath(
      "rayinit.cal", withToolchainLibrary("/nonexistent", toolchainLibrary(std::string(kBuildDir) + "/engine/programs/tpict")));
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(*found, std::string(kSourceLibraryDir) + "/rayinit.cal");
}

TEST(ToolchainLibrary, AnInstalledProgramFindsItBesideItsBinFolder) {
  EXPECT_EQ(toolchainLibrary("/opt/capict/bin/tpict"), "/opt/capict/lib/ray");
  EXPECT_EQ(toolchainLibrary("/tmp/p/bin/rcalc"), "/tmp/p/lib/ray");
  // Never the source tree's: an installation stands on its own.
  EXPECT_EQ(toolchainLibrary("/usr/local/bin/pcomb").find(kSourceLibraryDir), std::string::npos);
}

TEST(ToolchainLibrary, AnUnknownProgramSearchesTheConfiguredInstallationThenTheSourceTree) {
  EXPECT_EQ(toolchainLibrary(""), std::string(kInstalledLibraryDir) + ":" + std::string(kSourceLibraryDir));
}

TEST(ToolchainLibrary, ThisTestKnowsItsOwnPath) {
  const std::string self = executablePath();
  ASSERT_FALSE(self.empty());
  EXPECT_EQ(self.front(), '/');
  EXPECT_TRUE(self.ends_with("/rad_test")) << self;
}

}  // namespace
}  // namespace rad
