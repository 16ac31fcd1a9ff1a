#include "core/nearest_name.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hgmf {
namespace {

TEST(NearestName, EditDistanceCountsSingleCharacterEdits) {
  EXPECT_EQ(edit_distance("check", "check"), 0u);
  EXPECT_EQ(edit_distance("chek", "check"), 1u);
  EXPECT_EQ(edit_distance("shet", "sheet"), 1u);
  EXPECT_EQ(edit_distance("", "run"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(NearestName, SuggestsOnlyCloseNames) {
  const std::vector<std::string_view> commands{"run", "check", "show-default", "sweep"};
  EXPECT_EQ(nearest_name("chek", commands), "check");
  EXPECT_EQ(nearest_name("swep", commands), "sweep");
  EXPECT_EQ(nearest_name("show-defaults", commands), "show-default");
  EXPECT_EQ(nearest_name("completely-different", commands), std::nullopt);
  EXPECT_EQ(nearest_name(std::string(1000, 'c'), commands), std::nullopt);
}

}  // namespace
}  // namespace hgmf
