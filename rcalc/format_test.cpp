#include "rcalc/format.h"

#include <gtest/gtest.h>

#include "rad/error.h"

namespace rcalc {
namespace {

TEST(RcalcFormat, FieldsAndWidths) {
  const std::vector<Field> f = parseFormat("x=${ a + 1 } $$ $(s)", false);
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0].text, "x=");
  EXPECT_EQ(f[1].kind, Field::Kind::number);
  EXPECT_EQ(f[1].text, "a+1");
  EXPECT_EQ(f[1].width, 10);
  EXPECT_EQ(f[2].text, " $ ");
  EXPECT_EQ(f[3].kind, Field::Kind::string);
  EXPECT_EQ(f[3].width, 4);
  EXPECT_EQ(f[4].text, "\n");  // a final newline
  EXPECT_EQ(parseFormat("${a}\n", false).size(), 1u + 1u);
  EXPECT_EQ(parseFormat("${a}", true).size(), 1u);  // -l: no newline added
  EXPECT_THROW(parseFormat("a $ b", false), rad::FormatError);
  EXPECT_THROW(parseFormat("a $", false), rad::FormatError);
}

}  // namespace
}  // namespace rcalc
