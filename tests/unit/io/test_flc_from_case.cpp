#include "io/flc_from_case.hpp"

#include <gtest/gtest.h>

#include "io/case_reader.hpp"

namespace hgmf::io {
namespace {

TEST(FlcFromCase, PathRatiosSpanTheCaseRange) {
  const LoadedCase loaded = load_case(
      std::nullopt, {"flc.path_ratios=4", "flc.path_ratio_min=-0.3", "flc.imperfection=0.97"});
  const flc::MkOptions options = make_mk_options(loaded.spec);
  ASSERT_EQ(options.path_ratios.size(), 4u);
  EXPECT_DOUBLE_EQ(options.path_ratios.front(), -0.3);
  EXPECT_DOUBLE_EQ(options.path_ratios.back(), 1.0);
  EXPECT_NEAR(options.path_ratios[1], -0.3 + 1.3 / 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(options.imperfection_f0, 0.97);
}

TEST(FlcFromCase, DefaultsAreTheLibrarysDefaults) {
  // The case schema is the one place defaults are declared; it must agree with what the FLC
  // module documents as its defaults, or a user reading docs/flc.md is misled.
  const flc::MkOptions from_case = make_mk_options(default_case());
  const flc::MkOptions library;
  EXPECT_DOUBLE_EQ(from_case.imperfection_f0, library.imperfection_f0);
  EXPECT_DOUBLE_EQ(from_case.strain_rate_per_s, library.strain_rate_per_s);
  EXPECT_NEAR(from_case.groove_angle_step_rad, library.groove_angle_step_rad, 1e-15);
  EXPECT_NEAR(from_case.max_groove_angle_rad, library.max_groove_angle_rad, 1e-15);
  EXPECT_NEAR(from_case.groove_angle_tolerance_rad, library.groove_angle_tolerance_rad, 1e-15);
  EXPECT_DOUBLE_EQ(from_case.strain_increment, library.strain_increment);
  EXPECT_DOUBLE_EQ(from_case.localization_ratio, library.localization_ratio);
  ASSERT_EQ(from_case.path_ratios.size(), library.path_ratios.size());
  for (std::size_t i = 0; i < library.path_ratios.size(); ++i)
    EXPECT_NEAR(from_case.path_ratios[i], library.path_ratios[i], 1e-12);
}

}  // namespace
}  // namespace hgmf::io
