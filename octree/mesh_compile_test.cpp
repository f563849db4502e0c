// obj2mesh's conversion against real obj2mesh: the meshes of
// tests/data/meshes were made by it from our OBJ files (README.md there);
// ours from the same files must be the same bytes. And the OBJ reader's
// statements, index forms and errors.
#include "octree/mesh_compile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "octree/wavefront.h"
#include "parser/mesh_file.h"
#include "parser/scene.h"

namespace octree {
namespace {

const std::string kData = CAPICT_MESH_TEST_DATA;

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::string compile(const std::string& obj, std::vector<std::string>& warnings) {
  parser::Scene materials;
  parser::ParseOptions po;
  po.commands.cwd = kData;
  materials.readFile("mats.rad", po);
  MeshCompileOptions opt;
  opt.command_line = "obj2mesh -a mats.rad " + obj;
  return compileMesh(readWavefront(slurp(kData + "/" + obj), obj), obj, materials, opt, warnings);
}

class RealObj2mesh : public ::testing::TestWithParam<const char*> {};

TEST_P(RealObj2mesh, SameBytes) {
  const std::string base = GetParam();
  std::vector<std::string> warnings;
  const std::string ours = compile(base + ".obj", warnings);
  const std::string theirs = slurp(kData + "/" + base + ".rtm");
  EXPECT_TRUE(warnings.empty());
  // Both decode to the same mesh (a readable message before the bytes).
  const auto a = parser::readMeshFile(std::span(reinterpret_cast<const std::uint8_t*>(ours.data()), ours.size()), "ours");
  const auto b = parser::readMeshFile(std::span(reinterpret_cast<const std::uint8_t*>(theirs.data()), theirs.size()), "theirs");
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(a.materials.size(), b.materials.size());
  EXPECT_EQ(ours.size(), theirs.size());
  EXPECT_TRUE(ours == theirs);
}

INSTANTIATE_TEST_SUITE_P(Meshes, RealObj2mesh, ::testing::Values("smooth", "flat", "tex", "torus", "soup", "farface"));

std::string errorOf(const std::string& text) {
  try {
    (void)readWavefront(text, "m.obj");
  } catch (const rad::FormatError& e) {
    return e.what();
  }
  return "";
}

TEST(Wavefront, IndexFormsAndMaterials) {
  const Wavefront w = readWavefront(
      "# c\nv 0 0 0\nv 1 0 0\nv 1 1 0 extra\nv 0 1 0\nvt 0 0\nvt 1 1\nvn 0 0 2\n"
      "g part\nf 1 2 3\nusemtl red\nf -4/1 -3/2/1 -2//1 \\\n 4\nusemtl void\nf 1 2 4\nfoo bar\n",
      "m.obj");
  ASSERT_EQ(w.positions.size(), 4u);
  EXPECT_EQ(w.normals[0][2], 1.0);
  ASSERT_EQ(w.faces.size(), 3u);
  EXPECT_EQ(w.faces[0].count, 3u);
  EXPECT_EQ(w.faces[1].count, 4u);  // continued on the next line
  EXPECT_EQ(w.faces[1].line, 13);
  ASSERT_EQ(w.materials.size(), 2u);
  EXPECT_EQ(w.materials[static_cast<std::size_t>(w.faces[0].material)], "part");  // the group, before any usemtl
  EXPECT_EQ(w.materials[static_cast<std::size_t>(w.faces[1].material)], "red");
  EXPECT_EQ(w.faces[2].material, kVoidMaterial);
  const WavefrontCorner* c = &w.corners[w.faces[1].first];
  EXPECT_EQ(c[0].v, 0);
  EXPECT_EQ(c[0].vt, 0);
  EXPECT_EQ(c[0].vn, -1);
  EXPECT_EQ(c[1].vt, 1);
  EXPECT_EQ(c[1].vn, 0);
  EXPECT_EQ(c[2].vt, -1);
  EXPECT_EQ(c[2].vn, 0);
  EXPECT_EQ(c[3].v, 3);
  EXPECT_EQ(w.unrecognized, 1);
}

TEST(Wavefront, Errors) {
  EXPECT_EQ(errorOf("v 1 2\n"), "m.obj:1: bad vertex");
  EXPECT_EQ(errorOf("v 0 0 0\n\nvn 0 0 0\n"), "m.obj:3: zero normal");
  EXPECT_EQ(errorOf("v 0 0 0\nf 1 1\n"), "m.obj:2: too few vertices");
  EXPECT_EQ(errorOf("v 0 0 0\nf 1 1 2\n"), "m.obj:2: bad vertex reference '2'");
  EXPECT_EQ(errorOf("v 0 0 0\nf 1 -1 -2\n"), "m.obj:2: bad vertex reference '-2'");
  EXPECT_EQ(errorOf("v 0 0 0\nf 1 1/1 1\n"), "m.obj:2: bad vertex reference '1/1'");
  EXPECT_EQ(errorOf("v 0 0 0\nf 0 1 1\n"), "m.obj:2: bad vertex reference '0'");
}

TEST(MeshCompile, UndefinedModifierAndMissingMaterials) {
  parser::Scene materials = parser::parseText("void plastic red 0 0 5 1 0 0 0 0\n", "mats.rad");
  const Wavefront bad = readWavefront("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl blue\nf 1 2 3\n", "m.obj");
  std::vector<std::string> warnings;
  try {
    (void)compileMesh(bad, "m.obj", materials, {}, warnings);
    FAIL();
  } catch (const rad::FormatError& e) {
    EXPECT_EQ(std::string(e.what()), "m.obj:5: undefined modifier \"blue\"");
  }
  const Wavefront mixed = readWavefront("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl red\nf 1 3 2\n", "m.obj");
  EXPECT_THROW((void)compileMesh(mixed, "m.obj", materials, {}, warnings), rad::FormatError);
  const Wavefront none = readWavefront("v 0 0 0\n", "m.obj");
  EXPECT_THROW((void)compileMesh(none, "m.obj", materials, {}, warnings), rad::FormatError);
}

}  // namespace
}  // namespace octree
