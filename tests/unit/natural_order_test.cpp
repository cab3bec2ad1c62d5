// natural_order_test.cpp: reports list values in natural order (ir::natural_less).
#include "ir/IR.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using fx::ir::natural_less;

TEST(NaturalOrder, IndicesByValue) {
  EXPECT_TRUE(natural_less("S::v[2]", "S::v[10]"));
  EXPECT_FALSE(natural_less("S::v[10]", "S::v[2]"));
  EXPECT_TRUE(natural_less("S::v[1][9]", "S::v[1][10]"));
  EXPECT_TRUE(natural_less("S::v[9][10]", "S::v[10][0]"));
  EXPECT_TRUE(natural_less("k::a", "k::b"));
  EXPECT_TRUE(natural_less("k::a", "k::a2"));
  EXPECT_TRUE(natural_less("k::x2", "k::x10"));
}

TEST(NaturalOrder, StrictWeakOrder) {
  EXPECT_FALSE(natural_less("S::v[3]", "S::v[3]"));
  EXPECT_TRUE(natural_less("k::x1", "k::x01")); // equal values: fewer leading zeros first
  EXPECT_FALSE(natural_less("k::x01", "k::x1"));
  std::vector<std::string> v{"a[10]", "a[2]", "a[1]", "b", "a[0][11]", "a[0][3]", "A", "a"};
  std::sort(v.begin(), v.end(), natural_less);
  const std::vector<std::string> want{"A", "a", "a[0][3]", "a[0][11]", "a[1]", "a[2]", "a[10]", "b"};
  EXPECT_EQ(v, want);
}
