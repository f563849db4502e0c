// Unit tests of the octree reader on octrees made by real oconv
// (tests/data/octree/README.md gives the commands), on the same octrees
// rewritten with 2- and 8-byte object indices, and on every kind of damage.
#include "parser/octree_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <fstream>
#include <sstream>

#include "parser/error.h"
#include "parser/scene.h"

namespace parser {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kData = CAPICT_OCTREE_TEST_DATA;

std::string slurp(const std::string& name) {
  std::ifstream in(kData + "/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  EXPECT_TRUE(in.good() || in.eof()) << name;
  return s.str();
}

Scene parseData(const std::vector<std::string>& files) {
  ParseOptions options;
  options.commands.cwd = kData;
  options.commands.policy = CommandPolicy::no_shell;  // genbox and xform run in-process
  return parseFiles(files, options);
}

std::string errorOf(const std::string& bytes, const std::string& name = "bad.oct") {
  try {
    (void)readOctree(bytes, name);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

// Rewrites an octree with another object-index size, walking the layout of
// octree_file.h: the 2- and 8-byte files Radiance writes when OBJECT is
// int16 or int64 (our oconv here writes 4 bytes only).
class SizeRewriter {
 public:
  SizeRewriter(std::string_view in, int to) : in_(in), to_(to) {}

  std::string run() {
    const std::size_t header_end = in_.find("\n\n") + 2;
    out_.append(in_.substr(0, header_end));
    pos_ = header_end;
    from_ = static_cast<int>(get(2)) - 283;
    put(283 + to_, 2);
    bool frozen = true;
    for (int i = 0; i < 4; ++i) copyString();
    while (!copyString().empty()) frozen = false;
    index();  // object count
    tree();
    if (!frozen) return out_;
    while (!copyString().empty()) {}
    for (;;) {
      const auto t = static_cast<signed char>(get(1));
      put(t, 1);
      if (t == -1) break;
      index();  // modifier
      copyString();
      const std::int64_t ns = get(2);
      put(ns, 2);
      for (std::int64_t i = 0; i < ns; ++i) copyString();
      const std::int64_t nr = get(2);
      put(nr, 2);
      out_.append(in_.substr(pos_, static_cast<std::size_t>(5 * nr)));
      pos_ += static_cast<std::size_t>(5 * nr);
    }
    return out_;
  }

 private:
  std::int64_t get(int n) {
    std::uint64_t r = static_cast<unsigned char>(in_[pos_]) & 0x80 ? ~std::uint64_t{0} : 0;
    for (int i = 0; i < n; ++i) r = (r << 8) | static_cast<unsigned char>(in_[pos_++]);
    return static_cast<std::int64_t>(r);
  }
  void put(std::int64_t v, int n) {
    for (int i = n - 1; i >= 0; --i) out_.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xff));
  }
  std::int64_t index() {
    const std::int64_t v = get(from_);
    put(v, to_);
    return v;
  }
  std::string_view copyString() {
    const std::size_t nul = in_.find('\0', pos_);
    const std::string_view s = in_.substr(pos_, nul - pos_);
    out_.append(in_.substr(pos_, nul + 1 - pos_));
    pos_ = nul + 1;
    return s;
  }
  void tree() {
    const int tag = static_cast<unsigned char>(in_[pos_++]);
    out_.push_back(static_cast<char>(tag));
    if (tag == 1) {
      const std::int64_t n = index();
      for (std::int64_t i = 0; i < n; ++i) index();
    } else if (tag == 2) {
      for (int k = 0; k < 8; ++k) tree();
    }
  }

  std::string_view in_;
  int to_;
  int from_ = 0;
  std::size_t pos_ = 0;
  std::string out_;
};

// Every object read from the frozen octree equals the one read from text.
void expectSameObjects(const Scene& text, const Scene& frozen, bool frozen_reals = true) {
  ASSERT_EQ(text.objects().size(), frozen.objects().size());
  for (std::size_t i = 0; i < text.objects().size(); ++i) {
    const Object& a = text.objects()[i];
    const Object& b = frozen.objects()[i];
    SCOPED_TRACE("object " + std::to_string(i) + " '" + std::string(a.name) + "'");
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.modifier, b.modifier);
    EXPECT_EQ(a.material, b.material);
    ASSERT_EQ(a.strings.size(), b.strings.size());
    for (std::size_t k = 0; k < a.strings.size(); ++k) EXPECT_EQ(a.strings[k], b.strings[k]);
    ASSERT_EQ(a.reals.size(), b.reals.size());
    // Frozen reals are the text's through Radiance's 31-bit portable form.
    for (std::size_t k = 0; k < a.reals.size(); ++k)
      EXPECT_EQ(frozen_reals ? decodePortableReal(encodePortableReal(a.reals[k])) : a.reals[k], b.reals[k]);
  }
  for (const Object& o : text.objects())
    if (isModifier(o.type)) EXPECT_EQ(text.findModifier(o.name), frozen.findModifier(o.name)) << o.name;
}

struct Box {
  std::array<double, 3> lo, hi;
};

// Bounds of the test scene's polygons and spheres.
Box boundsOf(const Object& o) {
  Box b{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
  if (o.type == Type::sphere) {
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = o.reals[k] - o.reals[3];
      b.hi[k] = o.reals[k] + o.reals[3];
    }
  } else {
    for (std::size_t v = 0; v + 2 < o.reals.size(); v += 3)
      for (std::size_t k = 0; k < 3; ++k) {
        b.lo[k] = std::min(b.lo[k], o.reals[v + k]);
        b.hi[k] = std::max(b.hi[k], o.reals[v + k]);
      }
  }
  return b;
}

// Walks the tree with each node's cube; calls leaf(cube origin, size, set).
template <class F>
void walk(const OctreeTree& tree, OctreeTree::Node n, std::array<double, 3> org, double size, const F& leaf) {
  if (OctreeTree::isEmpty(n)) return;
  if (OctreeTree::isSet(n)) {
    leaf(org, size, tree.set(n));
    return;
  }
  const double half = size / 2;
  for (int k = 0; k < 8; ++k) {
    std::array<double, 3> o = org;
    for (int a = 0; a < 3; ++a)
      if (k & (1 << a)) o[static_cast<std::size_t>(a)] += half;
    walk(tree, tree.child(n, k), o, half, leaf);
  }
}

TEST(OctreeFile, RecordedFilesHeaderAndCube) {
  const OctreeFile oct = readOctreeFile(kData + "/files.oct");
  EXPECT_EQ(oct.header.lines, (std::vector<std::string>{"#?RADIANCE", "oconv mat.rad geom.rad", "FORMAT=Radiance_octree"}));
  EXPECT_EQ(oct.object_size, 4);
  EXPECT_FALSE(oct.frozen());
  EXPECT_FALSE(oct.scene.has_value());
  EXPECT_EQ(oct.scene_files, (std::vector<std::string>{"mat.rad", "geom.rad"}));
  // The stored text, parsed exactly: "-9.99999999984e-06" ... "4.00002".
  EXPECT_EQ(oct.cube.origin[0], -9.99999999984e-06);
  EXPECT_EQ(oct.cube.origin[1], -9.99999999984e-06);
  EXPECT_EQ(oct.cube.origin[2], -0.50001);
  EXPECT_EQ(oct.cube.size, 4.00002);
  const Scene scene = parseData(oct.scene_files);
  EXPECT_EQ(oct.object_count, static_cast<std::int64_t>(scene.objects().size()));
}

TEST(OctreeFile, TreeLeavesHoldTheSurfacesInTheirCubes) {
  const OctreeFile oct = readOctreeFile(kData + "/files.oct");
  const Scene scene = parseData(oct.scene_files);
  ASSERT_TRUE(OctreeTree::isTree(oct.tree.root()));
  EXPECT_GT(oct.tree.treeNodeCount(), 1U);
  std::vector<int> seen(scene.objects().size(), 0);
  walk(oct.tree, oct.tree.root(), oct.cube.origin, oct.cube.size,
       [&](const std::array<double, 3>& org, double size, std::span<const std::int32_t> set) {
         for (const std::int32_t i : set) {
           const Object& o = scene.objects()[static_cast<std::size_t>(i)];
           ASSERT_FALSE(isModifier(o.type)) << o.name;
           ++seen[static_cast<std::size_t>(i)];
           const Box b = boundsOf(o);
           // oconv keeps an object in a leaf only where it touches the cube
           // (its test is exact; ours is the bounds, which contain it).
           for (std::size_t a = 0; a < 3; ++a) {
             EXPECT_LE(b.lo[a], org[a] + size + 1e-9) << o.name;
             EXPECT_GE(b.hi[a], org[a] - 1e-9) << o.name;
           }
         }
       });
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (!isModifier(scene.objects()[i].type)) EXPECT_GT(seen[i], 0) << scene.objects()[i].name;
}

TEST(OctreeFile, FrozenObjectsEqualTheText) {
  const OctreeFile oct = readOctree(slurp("frozen.oct"), "frozen.oct");
  EXPECT_TRUE(oct.frozen());
  ASSERT_TRUE(oct.scene.has_value());
  EXPECT_EQ(oct.header.lines[1], "oconv -f mat.rad geom.rad");
  expectSameObjects(parseData({"mat.rad", "geom.rad"}), *oct.scene);
  EXPECT_EQ(oct.scene->location(oct.scene->objects()[7]), "frozen.oct: object 7");
}

TEST(OctreeFile, FrozenAliasesPatternsAndQuotedStrings) {
  const OctreeFile oct = readOctreeFile(kData + "/misc.oct");
  ASSERT_TRUE(oct.scene.has_value());
  const Scene text = parseData({"misc.rad"});
  expectSameObjects(text, *oct.scene);
  EXPECT_EQ(oct.scene->objects()[0].strings[0], "half value");
  // The redefined "grey" is the one found by name; g3 keeps its target's name.
  EXPECT_EQ(oct.scene->findModifier("grey"), 2);
  EXPECT_EQ(oct.scene->objects()[5].strings.size(), 1U);
}

// Octrees from oconv built with 2- and 8-byte OBJECT (README.md): the same
// octree as the 4-byte one, index size apart.
TEST(OctreeFile, RealTwoAndEightByteOctrees) {
  for (const int size : {2, 8}) {
    const std::string tag = std::to_string(8 * size);
    SCOPED_TRACE(tag);
    const OctreeFile four = readOctreeFile(kData + "/files.oct");
    const OctreeFile files = readOctreeFile(kData + "/files" + tag + ".oct");
    EXPECT_EQ(files.object_size, size);
    EXPECT_EQ(files.scene_files, four.scene_files);
    EXPECT_EQ(files.cube.origin, four.cube.origin);
    EXPECT_EQ(files.cube.size, four.cube.size);
    EXPECT_EQ(files.object_count, four.object_count);
    EXPECT_EQ(files.tree.treeNodeCount(), four.tree.treeNodeCount());
    EXPECT_EQ(files.tree.setCount(), four.tree.setCount());
    const OctreeFile misc = readOctreeFile(kData + "/misc" + tag + ".oct");
    EXPECT_EQ(misc.object_size, size);
    ASSERT_TRUE(misc.scene.has_value());
    expectSameObjects(parseData({"misc.rad"}), *misc.scene);
  }
}

TEST(OctreeFile, OtherObjectSizesReadTheSame) {
  for (const char* file : {"files.oct", "frozen.oct", "misc.oct", "big.oct"}) {
    const std::string bytes = slurp(file);
    const OctreeFile four = readOctree(bytes, file);
    for (const int size : {2, 8, 1, 3}) {
      SCOPED_TRACE(std::string(file) + " with " + std::to_string(size) + "-byte objects");
      const std::string rewritten = SizeRewriter(bytes, size).run();
      EXPECT_NE(rewritten, bytes);
      const OctreeFile other = readOctree(rewritten, file);
      EXPECT_EQ(other.object_size, size);
      EXPECT_EQ(other.header.lines, four.header.lines);
      EXPECT_EQ(other.cube.origin, four.cube.origin);
      EXPECT_EQ(other.cube.size, four.cube.size);
      EXPECT_EQ(other.scene_files, four.scene_files);
      EXPECT_EQ(other.object_count, four.object_count);
      ASSERT_EQ(other.tree.treeNodeCount(), four.tree.treeNodeCount());
      ASSERT_EQ(other.tree.setCount(), four.tree.setCount());
      EXPECT_EQ(other.tree.root(), four.tree.root());
      for (std::size_t n = 0; n < four.tree.treeNodeCount(); ++n)
        for (int k = 0; k < 8; ++k)
          EXPECT_EQ(other.tree.child(static_cast<OctreeTree::Node>(n), k), four.tree.child(static_cast<OctreeTree::Node>(n), k));
      for (std::size_t s = 0; s < four.tree.setCount(); ++s) {
        const auto leaf = static_cast<OctreeTree::Node>(-static_cast<int>(s) - 2);
        EXPECT_TRUE(std::ranges::equal(other.tree.set(leaf), four.tree.set(leaf)));
      }
      EXPECT_EQ(other.scene.has_value(), four.scene.has_value());
      if (four.scene) expectSameObjects(*four.scene, *other.scene, false);
    }
  }
}

TEST(OctreeFile, ReadOptionsSkipTheTreeOrTheObjects) {
  const std::string bytes = slurp("frozen.oct");
  const OctreeFile no_tree = readOctree(bytes, "frozen.oct", {.tree = false, .objects = true});
  EXPECT_EQ(no_tree.tree.root(), OctreeTree::kEmpty);
  EXPECT_EQ(no_tree.tree.treeNodeCount(), 0U);
  EXPECT_TRUE(no_tree.scene.has_value());
  const OctreeFile no_objects = readOctree(bytes, "frozen.oct", {.tree = true, .objects = false});
  EXPECT_FALSE(no_objects.scene.has_value());
  EXPECT_TRUE(OctreeTree::isTree(no_objects.tree.root()));
}

TEST(OctreeFile, LooksLikeOctree) {
  EXPECT_TRUE(looksLikeOctree(slurp("files.oct")));
  const std::string frozen = slurp("frozen.oct");  // FORMAT= seen, header not ended:
  EXPECT_TRUE(looksLikeOctree(frozen.substr(0, frozen.find("FORMAT=Radiance_octree\n") + 23)));
  EXPECT_FALSE(looksLikeOctree(slurp("mat.rad")));
  EXPECT_FALSE(looksLikeOctree("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n"));
  // No FORMAT= line: the magic number decides.
  EXPECT_TRUE(looksLikeOctree(std::string("#?RADIANCE\noconv x\n\n\x01\x1f", 22)));
  EXPECT_FALSE(looksLikeOctree("#?RADIANCE a comment in scene text\n\nvoid plastic p 0 0 5 1 1 1 0 0\n"));
  EXPECT_FALSE(looksLikeOctree(""));
}

TEST(OctreeFile, PortableReals) {
  for (const double v : {0.0, 0.75, -0.75, 1.0, -1.0, 2.875, 16.00002, 1e30, 0.1, -3e-30}) {
    const auto b = encodePortableReal(v);
    const double back = decodePortableReal(b);
    EXPECT_NEAR(back, v, std::abs(v) * 1e-9) << v;
  }
  // putflt's bytes for 0.75: mantissa trunc(0.75 * 0x7fffffff), exponent 0;
  // getflt adds half a unit: only powers of two come back exactly.
  EXPECT_EQ(encodePortableReal(0.75), (std::array<std::uint8_t, 5>{0x5f, 0xff, 0xff, 0xff, 0x00}));
  EXPECT_EQ(decodePortableReal(encodePortableReal(0.75)), 1610612735.5 / 2147483647.0);
  EXPECT_EQ(encodePortableReal(-2.875), (std::array<std::uint8_t, 5>{0xa4, 0x00, 0x00, 0x01, 0x02}));
  EXPECT_EQ(decodePortableReal(encodePortableReal(0.5)), 0.5);
  EXPECT_EQ(decodePortableReal(encodePortableReal(-4.0)), -4.0);
  // Beyond the exponent byte: saturation, and a flush to zero.
  EXPECT_GT(decodePortableReal(encodePortableReal(1e300)), 1e38);
  EXPECT_EQ(decodePortableReal(encodePortableReal(1e-300)), 0.0);
}

// Every prefix of a real octree is refused as truncated or damaged, with the
// file named; nothing else escapes.
TEST(OctreeFile, EveryTruncationIsRefused) {
  for (const char* file : {"files.oct", "frozen.oct", "misc.oct"}) {
    const std::string bytes = slurp(file);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const std::string e = errorOf(bytes.substr(0, n), "cut.oct");
      EXPECT_THAT(e, StartsWith("cut.oct: ")) << file << " cut at " << n;
    }
  }
}

// Flipping any byte reads or is refused with SceneError, never more.
TEST(OctreeFile, ByteFlipsNeverCrash) {
  for (const char* file : {"files.oct", "frozen.oct"}) {
    const std::string bytes = slurp(file);
    for (std::size_t i = 0; i < bytes.size(); ++i)
      for (const unsigned char x : {0x01, 0x80, 0xff}) {
        std::string b = bytes;
        b[i] = static_cast<char>(static_cast<unsigned char>(b[i]) ^ x);
        try {
          (void)readOctree(b, "flip.oct");
        } catch (const SceneError& e) {
          EXPECT_THAT(e.what(), StartsWith("flip.oct: "));
        }
      }
  }
}

// The offset just after the header, the magic and the cube of `bytes`.
std::size_t afterCube(const std::string& bytes) {
  std::size_t p = bytes.find("\n\n") + 4;
  for (int i = 0; i < 4; ++i) p = bytes.find('\0', p) + 1;
  return p;
}

TEST(OctreeFile, DamageMessages) {
  const std::string files = slurp("files.oct");
  const std::string frozen = slurp("frozen.oct");
  const std::size_t magic = files.find("\n\n") + 2;

  EXPECT_EQ(errorOf("void plastic p 0 0 5 1 1 1 0 0\n"), "bad.oct: not an octree (no information header)");
  std::string other = files;
  other.replace(other.find("Radiance_octree"), 15, "Radiance_spheres");
  EXPECT_EQ(errorOf(other), "bad.oct: not an octree (FORMAT=Radiance_spheres)");

  std::string bad_magic = files;
  bad_magic[magic + 1] = static_cast<char>(0x2f);  // 303
  EXPECT_THAT(errorOf(bad_magic), HasSubstr("bad.oct: incompatible octree format (magic number 303"));

  std::string bad_cube = files;
  bad_cube.replace(bad_cube.find("4.00002"), 7, "4.0x002");
  EXPECT_EQ(errorOf(bad_cube), "bad.oct: bad cube size '4.0x002'");
  std::string zero_cube = files;
  zero_cube.replace(zero_cube.find("4.00002"), 7, "0000000");
  EXPECT_EQ(errorOf(zero_cube), "bad.oct: bad cube size '0000000'");

  // The object count, then the tree: a negative count, a bad node type, a
  // set naming an object beyond the count, an absurd set size.
  const std::size_t count = afterCube(frozen) + 1;  // no file names: one NUL
  std::string negative = frozen;
  negative[count] = static_cast<char>(0xff);
  EXPECT_THAT(errorOf(negative), HasSubstr("bad.oct: bad object count -"));
  std::string bad_node = frozen;
  bad_node[count + 4] = 7;
  EXPECT_EQ(errorOf(bad_node), "bad.oct: damaged octree (bad node type 7)");

  std::string tiny = std::string(frozen.substr(0, count)) + std::string("\0\0\0\x02\x01\0\0\0\x01\0\0\0\x05", 13);
  EXPECT_EQ(errorOf(tiny), "bad.oct: damaged octree (a set names object 5 of 2)");
  std::string huge_set = std::string(frozen.substr(0, count)) + std::string("\0\0\0\x02\x01\x7f\xff\xff\xff", 9);
  EXPECT_EQ(errorOf(huge_set), "bad.oct: damaged octree (a set of 2147483647 objects)");
  std::string short_set = std::string(frozen.substr(0, count)) + std::string("\0\0\0\x02\x01\0\0\x01\xff\0\0\0\0", 13);
  EXPECT_EQ(errorOf(short_set), "bad.oct: truncated octree (ends in the object set)");
  // Endless nesting costs no recursion.
  std::string deep = std::string(frozen.substr(0, count)) + std::string("\0\0\0\x02", 4) + std::string(200000, '\x02');
  EXPECT_EQ(errorOf(deep), "bad.oct: truncated octree (ends in the tree)");
}

// Builds a small frozen octree by hand: type table, then objects.
std::string frozenWith(const std::string& types, const std::string& objects, int count) {
  std::string b = "#?RADIANCE\noconv -f x\nFORMAT=Radiance_octree\n\n";
  b += std::string("\x01\x1f", 2);
  b += std::string("0\0" "0\0" "0\0" "1\0" "\0", 9);
  b += std::string("\0\0\0", 3) + static_cast<char>(count);
  b += std::string("\0", 1);  // empty tree
  b += types + std::string("\0", 1) + objects + "\xff";
  return b;
}

std::string object(int type, int modifier, const std::string& name, const std::string& args) {
  std::string o(1, static_cast<char>(type));
  for (int i = 3; i >= 0; --i) o.push_back(static_cast<char>((static_cast<unsigned>(modifier) >> (8 * i)) & 0xff));
  return o + name + std::string("\0", 1) + args;
}

TEST(OctreeFile, FrozenObjectDamage) {
  const std::string types = std::string("plastic\0sphere\0mystery\0", 23);
  const std::string no_args("\0\0\0\0", 4);
  const auto reals5 = [] {
    std::string s("\0\0\0\x05", 4);
    for (int i = 0; i < 5; ++i) {
      const auto b = encodePortableReal(0.5);
      s.append(b.begin(), b.end());
    }
    return s;
  }();
  const auto sphere = [] {
    std::string s("\0\0\0\x04", 4);
    for (int i = 0; i < 4; ++i) {
      const auto b = encodePortableReal(1.0);
      s.append(b.begin(), b.end());
    }
    return s;
  }();
  const std::string mat = object(0, -1, "m", reals5);
  // A good one first.
  const OctreeFile ok = readOctree(frozenWith(types, mat + object(1, 0, "s", sphere), 2), "ok.oct");
  ASSERT_TRUE(ok.scene.has_value());
  EXPECT_EQ(ok.scene->objects()[1].material, 0);
  EXPECT_EQ(ok.scene->objects()[1].reals[3], 1.0);

  EXPECT_EQ(errorOf(frozenWith(types, mat + object(2, 0, "s", sphere), 2)), "bad.oct: object 1: unknown type 'mystery'");
  EXPECT_EQ(errorOf(frozenWith(types, mat + object(9, 0, "s", sphere), 2)),
            "bad.oct: object 1: type index 9 is not in the type table (3 types)");
  EXPECT_THAT(errorOf(frozenWith(types, mat + object(1, 1, "s", sphere), 2)),
              HasSubstr("bad.oct: object 1: sphere 's': modifier index 1 is not an earlier object's"));
  EXPECT_THAT(errorOf(frozenWith(types, mat + object(1, 5, "s", sphere), 2)), HasSubstr("modifier index 5"));
  EXPECT_EQ(errorOf(frozenWith(types, mat + object(1, -7, "s", sphere), 2)), "bad.oct: object 1: bad modifier index -7");
  EXPECT_THAT(errorOf(frozenWith(types, object(1, -1, "s", sphere) + object(1, 0, "t", sphere), 2)),
              HasSubstr("which is not a modifier"));
  EXPECT_EQ(errorOf(frozenWith(types, mat + object(1, 0, "s", no_args), 2)),
            "bad.oct: object 1: sphere 's': expected 4 real arguments, got 0");
  EXPECT_EQ(errorOf(frozenWith(types, object(0, -1, "void", reals5), 1)),
            "bad.oct: object 0: plastic 'void': a modifier may not be named 'void'");
  EXPECT_EQ(errorOf(frozenWith(types, mat + object(1, 0, "s", sphere), 5)),
            "bad.oct: bad object count (5 in the octree's count, 2 in its scene)");
  EXPECT_EQ(errorOf(frozenWith(types, mat + object(1, 0, "s", sphere), 1)),
            "bad.oct: object 1: more objects than the octree's count of 1");
  // Absurd argument counts with a few bytes left allocate nothing.
  EXPECT_EQ(errorOf(frozenWith(types, object(0, -1, "m", std::string("\x7f\xff", 2)), 1)),
            "bad.oct: truncated octree (ends in the objects)");
  EXPECT_EQ(errorOf(frozenWith(types, object(0, -1, "m", std::string("\0\0\x7f\xff", 4)), 1)),
            "bad.oct: truncated octree (ends in the objects)");
  EXPECT_EQ(errorOf(frozenWith(types, object(0, -1, "m", std::string("\xff\xfe", 2)), 1)),
            "bad.oct: object 0: bad string argument count -2");
}

}  // namespace
}  // namespace parser
