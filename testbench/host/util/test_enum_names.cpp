// SPDX-License-Identifier: Apache-2.0
// Table-driven enum names: name of a value, parse (exact and case-ignoring), the error listing the
// allowed names, the name list the CLI validators use.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "host/util/enum_names.h"
#include "host/util/error.h"

namespace {

enum class Fruit { kApple, kPear, kFig };
constexpr ldc::EnumNames<Fruit, 3> kFruitNames{
    {{Fruit::kApple, "apple"}, {Fruit::kPear, "pear"}, {Fruit::kFig, "fig"}}};

TEST(EnumNames, NameOfEveryValue) {
  EXPECT_EQ(ldc::enum_name(kFruitNames, Fruit::kApple), "apple");
  EXPECT_EQ(ldc::enum_name(kFruitNames, Fruit::kPear), "pear");
  EXPECT_EQ(ldc::enum_name(kFruitNames, Fruit::kFig), "fig");
  EXPECT_EQ(ldc::enum_name(kFruitNames, static_cast<Fruit>(7)), "unknown");
}

TEST(EnumNames, ParsesExactNames) {
  EXPECT_EQ(ldc::enum_from_name(kFruitNames, "apple", "fruit"), Fruit::kApple);
  EXPECT_EQ(ldc::enum_from_name(kFruitNames, "fig", "fruit"), Fruit::kFig);
  EXPECT_THROW(ldc::enum_from_name(kFruitNames, "Fig", "fruit"), ldc::Error);
  EXPECT_EQ(ldc::enum_from_name(kFruitNames, "Fig", "fruit", true), Fruit::kFig);
  EXPECT_EQ(ldc::enum_from_name(kFruitNames, "PEAR", "fruit", true), Fruit::kPear);
}

TEST(EnumNames, ErrorNamesTheValueAndTheAllowedSet) {
  try {
    ldc::enum_from_name(kFruitNames, "plum", "fruit");
    FAIL() << "no error for 'plum'";
  } catch (const ldc::Error& e) {
    EXPECT_EQ(std::string(e.what()), "unknown fruit 'plum' (expected apple, pear or fig)");
    EXPECT_EQ(e.code(), ldc::Error::kUsage);
  }
  EXPECT_THROW(ldc::enum_from_name(kFruitNames, "", "fruit"), ldc::Error);
}

TEST(EnumNames, ListsNamesInTableOrder) {
  EXPECT_EQ(ldc::enum_names(kFruitNames), (std::vector<std::string>{"apple", "pear", "fig"}));
  EXPECT_EQ(ldc::enum_names_text(kFruitNames), "apple, pear or fig");
  constexpr ldc::EnumNames<Fruit, 1> kOne{{{Fruit::kFig, "fig"}}};
  EXPECT_EQ(ldc::enum_names_text(kOne), "fig");
}

}  // namespace
