// The .rtm reader on meshes real obj2mesh made from our OBJ files
// (tests/data/meshes, README.md there), on every truncation and on corrupt
// counts; and the scene's loading of mesh objects.
#include "parser/mesh_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "parser/scene.h"

namespace parser {
namespace {

const std::string kData = CAPICT_MESH_TEST_DATA;

std::vector<std::uint8_t> bytesOf(const std::string& name) {
  std::ifstream f(kData + "/" + name, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::string errorOf(std::span<const std::uint8_t> bytes) {
  try {
    (void)readMeshFile(bytes, "bad.rtm");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

double length(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

TEST(MeshFile, ReadsTexturedGrid) {
  const MeshFile m = readMeshFile(bytesOf("tex.rtm"), "tex.rtm");
  ASSERT_EQ(m.vertices.size(), 25u);
  ASSERT_EQ(m.triangles.size(), 32u);  // 16 quads
  EXPECT_GT(m.size, 1.0);
  EXPECT_NEAR(m.uv_min[0], 0.0, 1e-3);
  EXPECT_NEAR(m.uv_max[0], 2.0, 1e-3);
  EXPECT_NEAR(m.uv_max[1], 1.0, 1e-3);
  for (const MeshVertex& v : m.vertices) {
    EXPECT_FALSE(v.has_normal);
    ASSERT_TRUE(v.has_uv);
    // tex.obj: u = 2x, v = y, on quarter steps; positions on the same grid.
    EXPECT_NEAR(v.uv[0], 2 * v.position[0], 1e-6);
    EXPECT_NEAR(v.uv[1], v.position[1], 1e-6);
    EXPECT_NEAR(v.position[0] * 4, std::round(v.position[0] * 4), 1e-6);
    EXPECT_NEAR(v.position[2], 0.0, 1e-6);
  }
  // Every triangle uses uvmat, whose chain (uvcolor, a colorfunc) is among
  // the stored modifiers before it.
  ASSERT_FALSE(m.materials.empty());
  for (const MeshTriangle& t : m.triangles) {
    ASSERT_GE(t.material, 0);
    const BinaryObject& mat = m.materials[static_cast<std::size_t>(t.material)];
    EXPECT_EQ(mat.name, "uvmat");
    EXPECT_EQ(mat.type, Type::plastic);
    ASSERT_GE(mat.modifier, 0);
    EXPECT_EQ(m.materials[static_cast<std::size_t>(mat.modifier)].name, "uvcolor");
    EXPECT_EQ(m.materials[static_cast<std::size_t>(mat.modifier)].strings.size(), 4u);
    ASSERT_EQ(mat.reals.size(), 5u);
    EXPECT_NEAR(mat.reals[0], .9, 1e-9);
  }
}

TEST(MeshFile, ReadsNormalsAndPerTriangleMaterials) {
  const MeshFile m = readMeshFile(bytesOf("smooth.rtm"), "smooth.rtm");
  ASSERT_EQ(m.vertices.size(), 52u);
  ASSERT_EQ(m.triangles.size(), 20u + 2 * 40u);  // fans at the poles, 4 rows of 10 quads
  for (const MeshVertex& v : m.vertices) {
    ASSERT_TRUE(v.has_normal);
    EXPECT_FALSE(v.has_uv);
    EXPECT_NEAR(length(v.position), 1.0, 2e-6);
    EXPECT_NEAR(length(v.normal), 1.0, 1e-9);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(v.normal[k], v.position[k], 2e-4);  // 0.0058 degrees at most
  }
  int red = 0, blue = 0;
  for (const MeshTriangle& t : m.triangles) {
    double z = 0;
    for (auto i : t.vertex) z += m.vertices[i].position[2];
    ASSERT_GE(t.material, 0);
    const std::string& name = m.materials[static_cast<std::size_t>(t.material)].name;
    EXPECT_EQ(name, z > 0 ? "red" : "blue");
    (name == "red" ? red : blue)++;
  }
  EXPECT_EQ(red, 10 + 2 * 20);
  EXPECT_EQ(blue, 10 + 2 * 20);
}

TEST(MeshFile, EveryTruncationIsRefused) {
  const auto bytes = bytesOf("tex.rtm");
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string e = errorOf(std::span(bytes).first(n));
    ASSERT_EQ(e.rfind("bad.rtm: ", 0), 0u) << n << ": " << e;
  }
}

TEST(MeshFile, CorruptBytesReadOrAreRefused) {
  auto bytes = bytesOf("smooth.rtm");
  for (std::size_t at = 0; at < bytes.size(); at += 7) {
    for (std::uint8_t x : {std::uint8_t{0x01}, std::uint8_t{0x80}, std::uint8_t{0xff}}) {
      auto b = bytes;
      b[at] ^= x;
      try {
        const MeshFile m = readMeshFile(b, "bad.rtm");
        for (const MeshTriangle& t : m.triangles)
          for (auto i : t.vertex) ASSERT_LT(i, m.vertices.size());
      } catch (const SceneError& e) {
        ASSERT_EQ(std::string(e.what()).rfind("bad.rtm: ", 0), 0u) << e.what();
      }
    }
  }
}

TEST(MeshFile, AbsurdCountsAllocateNothing) {
  // A header and bounds, an empty octree, no objects, then 2^31-1 patches.
  std::string s = "#?RADIANCE\nFORMAT=Radiance_tmesh\n\n";
  s += std::string("\x01\x43", 2);                 // 8 + 311 + 4: 4-byte objects
  s += std::string("0\0" "0\0" "0\0" "1\0", 8);   // cube
  for (int i = 0; i < 4; ++i) s += std::string("\0\0\0\0\0", 5);
  s += std::string("\0", 1);                       // octree: empty
  s += std::string("\0", 1);                       // no type names
  s += std::string("\xff", 1);                     // no objects
  s += std::string("\x7f\xff\xff\xff", 4);         // patches
  const std::vector<std::uint8_t> b(s.begin(), s.end());
  EXPECT_EQ(errorOf(b), "bad.rtm: truncated mesh file");
  auto zero = b;
  zero.resize(zero.size() - 4);
  for (int i = 0; i < 4; ++i) zero.push_back(0);
  EXPECT_EQ(errorOf(zero), "");  // no patches: an empty mesh
  // An octree that nests without end.
  std::string deep = s.substr(0, s.size() - 7) + std::string(100000, '\x02');
  EXPECT_EQ(errorOf(std::vector<std::uint8_t>(deep.begin(), deep.end())), "bad.rtm: truncated mesh octree");
  std::string odd = s;
  odd[s.find("\x01\x43")] = 2;
  EXPECT_EQ(errorOf(std::vector<std::uint8_t>(odd.begin(), odd.end())), "bad.rtm: incompatible mesh format");
  EXPECT_EQ(errorOf(std::vector<std::uint8_t>{'x', '\n', '\n'}), "bad.rtm: not a Radiance mesh file (no header)");
}

TEST(MeshFile, DirectionCodes) {
  // Radiance's accuracy: 0.0058 degrees at most.
  const double max_error = 0.0058 * M_PI / 180;
  for (int i = 0; i < 2000; ++i) {
    const double th = std::acos(1 - 2 * ((i * 0.618034) - std::floor(i * 0.618034))), ph = i * 2.39996;
    const std::array<double, 3> v{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    const std::int32_t code = encodeDirection(v);
    ASSERT_NE(code, 0);
    const auto d = decodeDirection(code);
    const double dot = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
    ASSERT_LT(std::acos(std::min(1.0, dot)), max_error) << i;
  }
  EXPECT_EQ(encodeDirection({0, 0, 0}), 0);
  // The codes real obj2mesh stored for smooth.obj's normals are ours too.
  const MeshFile m = readMeshFile(bytesOf("smooth.rtm"), "smooth.rtm");
  for (const MeshVertex& v : m.vertices) EXPECT_EQ(decodeDirection(encodeDirection(v.normal)), v.normal);
}

ParseOptions inData() {
  ParseOptions o;
  o.commands.cwd = kData;
  return o;
}

TEST(MeshScene, AppendsTheMeshMaterials) {
  const Scene s = parseText("void mesh a 1 smooth.rtm\n0\n0\nvoid plastic p 0 0 5 1 1 1 0 0\n"
                            "p mesh b 5 smooth.rtm -t 1 0 0\n0\n0\nvoid mesh c 1 tex.rtm\n0\n0\n",
                            "t.rad", inData());
  const MeshFile smooth = readMeshFile(bytesOf("smooth.rtm"), "smooth.rtm");
  const MeshFile tex = readMeshFile(bytesOf("tex.rtm"), "tex.rtm");
  ASSERT_EQ(s.objects().size(), 4 + smooth.materials.size() + tex.materials.size());
  const Scene::MeshUse* a = s.mesh(0);
  const Scene::MeshUse* b = s.mesh(2);
  const Scene::MeshUse* c = s.mesh(3);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(s.mesh(1), nullptr);
  EXPECT_EQ(a, b);  // one file, read once
  EXPECT_EQ(a->first_material, 4);
  EXPECT_EQ(c->first_material, 4 + static_cast<std::int32_t>(smooth.materials.size()));
  EXPECT_EQ(a->file->triangles.size(), smooth.triangles.size());
  for (std::size_t k = 0; k < tex.materials.size(); ++k) {
    const Object& o = s.objects()[static_cast<std::size_t>(c->first_material) + k];
    EXPECT_EQ(o.name, tex.materials[k].name);
    EXPECT_EQ(o.modifier, tex.materials[k].modifier < 0 ? kVoid : c->first_material + tex.materials[k].modifier);
    if (o.name == "uvmat") {
      EXPECT_EQ(o.material, c->first_material + static_cast<std::int32_t>(k));
      EXPECT_EQ(s.location(o), "tex.rtm");
    }
  }
  // The mesh's modifiers do not shadow the scene's names.
  EXPECT_EQ(s.findModifier("red"), kVoid);
}

std::string sceneError(const std::string& text, const ParseOptions& options) {
  try {
    (void)parseText(text, "t.rad", options);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshScene, BadMeshFilesNameTheObjectAndTheFile) {
  EXPECT_EQ(sceneError("void plastic p 0 0 5 1 1 1 0 0\np mesh m 1 nope.rtm\n0\n0\n", inData()),
            "t.rad:2: mesh 'm': cannot find mesh file \"nope.rtm\"");
  const auto dir = std::filesystem::temp_directory_path() / ("mesh_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto bytes = bytesOf("tex.rtm");
  bytes.resize(bytes.size() / 2);
  std::ofstream(dir / "cut.rtm", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                       static_cast<std::streamsize>(bytes.size()));
  ParseOptions o;
  o.commands.cwd = dir.string();
  EXPECT_EQ(sceneError("void mesh m 1 cut.rtm\n0\n0\n", o).rfind("t.rad:1: mesh 'm': cut.rtm: truncated mesh", 0), 0u);
  std::filesystem::remove_all(dir);
  ParseOptions closed = inData();
  closed.commands.allow_file_reads = false;
  EXPECT_EQ(sceneError("void mesh m 1 tex.rtm\n0\n0\n", closed),
            "t.rad:1: mesh 'm': cannot read \"tex.rtm\": reading files is refused");
}

}  // namespace
}  // namespace parser
