// Unit tests of the octree loader: the scene argument's and the instances'
// octrees read, and checked, by one reader.
#include "parser/octree_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "rad/error.h"

namespace parser {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace fs = std::filesystem;

const Place kInstance{rad::FileLoc{"room.rad", 4}, "instance 'piece'"};

ParseOptions in(const std::string& dir) {
  ParseOptions options;
  options.commands.cwd = dir;
  options.commands.raypath = ".";
  return options;
}

std::string bytesOf(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A scratch folder with the test octrees and their scene files.
class OctreeLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("capict_octree_loader_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    for (const char* f : {"files.oct", "frozen.oct", "mat.rad", "geom.rad"})
      fs::copy_file(fs::path(CAPICT_OCTREE_TEST_DATA) / f, dir_ / f, fs::copy_options::overwrite_existing);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
  }
  std::string errorOf(const std::string& file) const {
    try {
      (void)loadInstanceOctree(file, kInstance, in(dir_.string()));
    } catch (const rad::Error& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
};

TEST_F(OctreeLoader, RecordedAndFrozenOctreesGiveTheSameObjects) {
  const Scene recorded = loadInstanceOctree("files.oct", kInstance, in(dir_.string()));
  const Scene frozen = loadInstanceOctree("frozen.oct", kInstance, in(dir_.string()));
  ASSERT_EQ(recorded.objects().size(), frozen.objects().size());
  ASSERT_FALSE(recorded.objects().empty());
  for (std::size_t i = 0; i < recorded.objects().size(); ++i)
    EXPECT_EQ(recorded.objects()[i].name, frozen.objects()[i].name);
}

TEST_F(OctreeLoader, TheSceneArgumentKeepsCubeAndHeader) {
  const LoadedOctree l =
      loadOctree(readOctreeFile((dir_ / "files.oct").string(), kLoadReadOptions), "files.oct", in(dir_.string()));
  EXPECT_GT(l.cube.size, 0.0);
  ASSERT_FALSE(l.header.empty());
  EXPECT_EQ(l.header.front(), "#?RADIANCE");
}

TEST_F(OctreeLoader, AMissingOctreeNamesTheInstance) {
  try {
    (void)loadInstanceOctree("none.oct", kInstance, in(dir_.string()));
    FAIL() << "no error";
  } catch (const rad::IoError& e) {
    EXPECT_STREQ(e.what(), "room.rad:4: instance 'piece': cannot find octree file \"none.oct\"");
  }
}

TEST_F(OctreeLoader, TruncatedAndCorruptOctreesNameTheInstance) {
  write("cut.oct", bytesOf(dir_ / "files.oct").substr(0, 300));
  EXPECT_THAT(errorOf("cut.oct"), StartsWith("room.rad:4: instance 'piece': "));
  EXPECT_THAT(errorOf("cut.oct"), HasSubstr("cut.oct: truncated octree"));
  write("bad.oct", "#?RADIANCE\nFORMAT=Radiance_octree\n\n\x7f\x7f garbage");
  EXPECT_THAT(errorOf("bad.oct"), HasSubstr("bad.oct: incompatible octree format"));
  write("text.oct", "void plastic p 0 0 5 1 1 1 0 0\n");
  EXPECT_THAT(errorOf("text.oct"), HasSubstr("text.oct: not an octree"));
}

TEST_F(OctreeLoader, RecordedFilesMissingOrChangedAreStale) {
  const std::string geom = bytesOf(dir_ / "geom.rad");
  write("geom.rad", geom + "white sphere extra 0 0 4 1 1 1 .1\n");
  EXPECT_THAT(errorOf("files.oct"), StartsWith("room.rad:4: instance 'piece': "));
  EXPECT_THAT(errorOf("files.oct"), HasSubstr("files.oct: bad object count (21 in the octree, 22"));
  EXPECT_THAT(errorOf("files.oct"), HasSubstr("octree stale?"));
  write("geom.rad", std::string(geom).replace(geom.find("paint sphere ball 0 0 4 "), 24, "void plastic ball 0 0 5 .5 "));
  EXPECT_THAT(errorOf("files.oct"), HasSubstr("files.oct: modifier in tree (plastic 'ball' at geom.rad:5)"));
  fs::remove(dir_ / "mat.rad");
  try {
    (void)loadInstanceOctree("files.oct", kInstance, in(dir_.string()));
    FAIL() << "no error";
  } catch (const rad::IoError& e) {
    EXPECT_THAT(e.what(), StartsWith("room.rad:4: instance 'piece': "));
    EXPECT_THAT(e.what(), HasSubstr("files.oct: recorded scene file mat.rad: cannot open"));
  }
  // The frozen octree does not depend on the files.
  EXPECT_EQ(errorOf("frozen.oct"), "no error");
}

}  // namespace
}  // namespace parser
