// Unit tests of the renderers' scene arguments: octrees (recorded files,
// frozen), '!' commands, and what is refused.
#include "parser/scene_arguments.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "parser/error.h"

namespace parser {
namespace {

using ::testing::HasSubstr;

ParseOptions inData() {
  ParseOptions options;
  options.commands.cwd = CAPICT_OCTREE_TEST_DATA;
  return options;
}

std::string errorOf(const std::vector<std::string>& args) {
  try {
    (void)readSceneArguments(args, inData());
  } catch (const rad::Error& e) {
    return e.what();
  }
  return "no error";
}

void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.objects().size(), b.objects().size());
  for (std::size_t i = 0; i < a.objects().size(); ++i) {
    EXPECT_EQ(a.objects()[i].name, b.objects()[i].name);
    EXPECT_EQ(a.objects()[i].type, b.objects()[i].type);
    EXPECT_EQ(a.objects()[i].material, b.objects()[i].material);
  }
}

TEST(SceneArguments, TextFilesHaveNoCube) {
  const SceneInput in = readSceneArguments({"mat.rad", "geom.rad"}, inData());
  EXPECT_FALSE(in.cube.has_value());
  EXPECT_TRUE(in.octree_header.empty());
  EXPECT_EQ(in.scene.objects().size(), 21U);
}

TEST(SceneArguments, OctreeRecordingFiles) {
  const SceneInput text = readSceneArguments({"mat.rad", "geom.rad"}, inData());
  const SceneInput oct = readSceneArguments({"files.oct"}, inData());
  ASSERT_TRUE(oct.cube.has_value());
  EXPECT_EQ(oct.cube->size, 4.00002);
  EXPECT_EQ(oct.cube->origin[2], -0.50001);
  EXPECT_EQ(oct.octree_header, (std::vector<std::string>{"#?RADIANCE", "oconv mat.rad geom.rad"}));
  expectSameScene(text.scene, oct.scene);
  EXPECT_EQ(oct.scene.location(oct.scene.objects()[0]), "mat.rad:2");
}

TEST(SceneArguments, FrozenOctree) {
  const SceneInput text = readSceneArguments({"mat.rad", "geom.rad"}, inData());
  const SceneInput oct = readSceneArguments({"frozen.oct"}, inData());
  ASSERT_TRUE(oct.cube.has_value());
  expectSameScene(text.scene, oct.scene);
  EXPECT_THAT(oct.scene.location(oct.scene.objects()[3]), HasSubstr("frozen.oct: object 3"));
}

TEST(SceneArguments, Commands) {
  const SceneInput text = readSceneArguments({"mat.rad", "geom.rad"}, inData());
  // In-process xform, a shell command, and an octree on a command's output.
  expectSameScene(text.scene, readSceneArguments({"mat.rad", "!xform -rz 0 geom.rad"}, inData()).scene);
  expectSameScene(text.scene, readSceneArguments({"!cat mat.rad", "geom.rad"}, inData()).scene);
  const SceneInput oct = readSceneArguments({"!cat frozen.oct"}, inData());
  ASSERT_TRUE(oct.cube.has_value());
  expectSameScene(text.scene, oct.scene);
  const SceneInput moved = readSceneArguments({"mat.rad", "!xform -t 1 0 0 geom.rad"}, inData());
  const Object& ball = moved.scene.objects()[13];
  EXPECT_EQ(ball.name, "ball");
  EXPECT_EQ(ball.reals[0], 2.25);
  EXPECT_THAT(moved.scene.location(ball), HasSubstr("!xform -t 1 0 0 geom.rad:"));
}

TEST(SceneArguments, Refused) {
  EXPECT_EQ(errorOf({"files.oct", "mat.rad"}),
            "files.oct: an octree must be the only scene argument (as rpict takes one), got 2 arguments");
  EXPECT_THAT(errorOf({"mat.rad", "!cat frozen.oct"}), HasSubstr("!cat frozen.oct: an octree must be the only"));
  EXPECT_THAT(errorOf({"mat.rad", "!exit 3"}), HasSubstr("!exit 3: "));
  EXPECT_THAT(errorOf({"nothere.oct"}), HasSubstr("nothere.oct: cannot open"));
}

}  // namespace
}  // namespace parser
