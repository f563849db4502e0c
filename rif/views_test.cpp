// rad's views: standard names from the zone, named views, UP, and -v.
// Expected strings from real rad -n (ZONE I 0 10 0 8 0 3 unless noted).
#include "rif/views.h"

#include <gtest/gtest.h>

namespace rif {
namespace {

Variables settings(const std::string& text) {
  Variables v;
  loadRif(v, text, "t.rif");
  checkValues(v);
  return v;
}

TEST(ViewOptions, StandardViewsFromTheZone) {
  const Variables v = settings("ZONE= I 0 10 0 8 0 3\n");
  EXPECT_EQ(viewOptions(v, "X"), "-vtv -vp 9.5 4 1.5 -vd -10 0 0 -vu 0 0 1 -vh 45 -vv 45");
  EXPECT_EQ(viewOptions(v, "xyZa -vh 90"),
            "-vta -vp 0.5 0.4 2.85 -vd 10 8 -3 -vu 0 0 1 -vh 180 -vv 180 -vh 90");
  // Straight down: Y is up then.
  EXPECT_EQ(viewOptions(v, "z"), "-vtv -vp 5 4 0.15 -vd 0 0 3 -vu 0 1 0 -vh 45 -vv 45");
  EXPECT_EQ(viewOptions(v, "Yl"), "-vtl -vp 5 7.6 1.5 -vd 0 -8 0 -vu 0 0 1 -vh 13.2 -vv 13.2");
  const Variables e = settings("ZONE= E 0 10 0 8 0 3\nUP= -Y\n");
  EXPECT_EQ(viewOptions(e, "Zc"), "-vtc -vp 5 4 7.5 -vd 0 0 -3 -vu 0 -1 0 -vh 180 -vv 90");
}

TEST(ViewOptions, NamedViewsAndOptions) {
  const Variables v = settings("ZONE= I 0 10 0 8 0 3\n");
  EXPECT_EQ(viewOptions(v, "a -vp 1 1 1 -vd 1 0 0"), "-vp 1 1 1 -vd 1 0 0");
  EXPECT_EQ(viewOptions(v, "-vf v.vf -vh 30"), "-vf v.vf -vh 30");
  EXPECT_EQ(viewOptions(v, "lonely"), std::nullopt);
  const Variables up = settings("ZONE= I 0 10 0 8 0 3\nUP=X\n");
  EXPECT_EQ(viewOptions(up, "a -vp 1 1 1"), "-vu 1 0 0 -vp 1 1 1");
  Variables bad = settings("ZONE= I 0 10 0 8 0 3\nUP=W\n");
  EXPECT_THROW(viewOptions(bad, "X"), rad::FormatError);
}

TEST(SelectView, ListNumbersNamesAndOptions) {
  const Variables v = settings("ZONE= I 0 10 0 8 0 3\nview= a -vp 1 1 1\nview= -vf x.vf\nview= X\n");
  auto first = selectView(v, std::nullopt, 0);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->name, "a");
  EXPECT_EQ(first->options, "-vp 1 1 1");
  EXPECT_EQ(selectView(v, std::nullopt, 1)->name, "2");  // options only: its number
  EXPECT_EQ(selectView(v, std::nullopt, 2)->name, "X");
  EXPECT_FALSE(selectView(v, std::nullopt, 3));
  EXPECT_EQ(selectView(v, std::string("2"), 0)->options, "-vf x.vf");
  EXPECT_FALSE(selectView(v, std::string("2"), 1));
  EXPECT_EQ(selectView(v, std::string("a"), 0)->options, "-vp 1 1 1");
  const auto given = selectView(v, std::string("-vp 2 2 2"), 0);
  EXPECT_EQ(given->name, "0");
  EXPECT_EQ(given->options, "-vp 2 2 2");
  EXPECT_EQ(selectView(v, std::string("Y"), 0)->name, "Y");
  EXPECT_FALSE(selectView(v, std::string("nosuch"), 0));
}

}  // namespace
}  // namespace rif
