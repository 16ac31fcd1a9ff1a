#include "app/sweep_plan.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace hgmf::app {
namespace {

TEST(SweepPlan, ParsesValuesWithUnits) {
  const VariedKey varied = parse_vary("process.temperature=200 degC, 250 degC,\"300 degC\"");
  EXPECT_EQ(varied.key, "process.temperature");
  EXPECT_EQ(varied.values, (std::vector<std::string>{"200 degC", "250 degC", "300 degC"}));
}

TEST(SweepPlan, CrossProductFirstKeySlowest) {
  const auto cases = plan_sweep({parse_vary("process.temperature=200 degC,300 degC"),
                                 parse_vary("tools.holder_gap_ratio=1.10,1.15,1.20")});
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0].assignments, (std::vector<std::string>{"process.temperature=200 degC",
                                                            "tools.holder_gap_ratio=1.10"}));
  EXPECT_EQ(cases[1].values, (std::vector<std::string>{"200 degC", "1.15"}));
  EXPECT_EQ(cases[5].values, (std::vector<std::string>{"300 degC", "1.20"}));
  EXPECT_EQ(cases[4].folder_name, "004_temperature-300degC_holder_gap_ratio-1.15");
}

TEST(SweepPlan, BadVaryArgumentsAreInputErrors) {
  EXPECT_THROW((void)parse_vary("process.temperature"), InputError);          // no '='
  EXPECT_THROW((void)parse_vary("process.temprature=200 degC"), InputError);  // unknown key
  EXPECT_THROW((void)parse_vary("process.temperature=200 degC,,300 degC"), InputError);
  EXPECT_THROW((void)parse_vary("bed.number_ratio=1,2,1"), InputError);  // a list key
  EXPECT_THROW((void)plan_sweep({parse_vary("sheet.blank_diameter=125 mm"),
                                 parse_vary("sheet.blank_diameter=130 mm")}),
               InputError);
}

}  // namespace
}  // namespace hgmf::app
