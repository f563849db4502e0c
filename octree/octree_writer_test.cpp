// The octree format's pieces, against bytes real Radiance writes.
#include <gtest/gtest.h>

#include <string>

#include "octree/octree_writer.h"

namespace octree {
namespace {

std::string hex(const std::string& s) {
  std::string out;
  char buf[4];
  for (unsigned char c : s) {
    std::snprintf(buf, sizeof buf, "%02x", c);
    out += buf;
  }
  return out;
}

TEST(PutReal, AsRadiancePutflt) {
  std::string s;
  putReal(s, .5);  // seen in real oconv -f output for a plastic's .5
  EXPECT_EQ(hex(s), "3fffffff00");
  s.clear();
  putReal(s, -2.0);  // -0.5 * 2^2
  EXPECT_EQ(hex(s), "c000000102");
  s.clear();
  putReal(s, 0.0);
  EXPECT_EQ(hex(s), "0000000000");
  s.clear();
  putReal(s, 1e300);  // beyond the 1-byte exponent: the largest value
  EXPECT_EQ(hex(s), "7fffffff7f");
}

TEST(PutInt, BigEndianTwosComplement) {
  std::string s;
  putInt(s, -1, 4);
  putInt(s, 287, 2);
  putInt(s, 3, 1);
  EXPECT_EQ(hex(s), "ffffffff011f03");
}

TEST(PutTree, PreOrderWithSets) {
  Node root;
  root.kids = std::make_unique<std::array<Node, 8>>();
  (*root.kids)[1].set = {4, 9};
  std::string s;
  putTree(s, root);
  EXPECT_EQ(hex(s), "0200" "01" "00000002" "00000004" "00000009" "000000000000");
}

TEST(PutOctree, HeaderlessLayout) {
  Node leaf;
  leaf.set = {1};
  const std::vector<std::string> files{"a.rad"};
  OctreeContents c;
  c.cube = {{-2.00001, -2.00001, -2.00001}, 4.00002};
  c.files = files;
  c.object_count = 2;
  c.root = &leaf;
  std::string s;
  putOctree(s, c);
  const std::string want = std::string("\x01\x1f", 2) + "-2.00001" + '\0' + "-2.00001" + '\0' + "-2.00001" + '\0' +
                           "4.00002" + '\0' + "a.rad" + '\0' + '\0' + std::string("\0\0\0\x02", 4) + '\x01' +
                           std::string("\0\0\0\x01\0\0\0\x01", 8);
  EXPECT_EQ(hex(s), hex(want));
}

}  // namespace
}  // namespace octree
