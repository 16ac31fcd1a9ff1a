#include "io/flc_from_case.hpp"

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "io/case_reader.hpp"

namespace hgmf::io {
namespace {

TEST(FlcFromCase, PathRatiosSpanTheCaseRange) {
  const LoadedCase loaded = load_case(
      std::nullopt, {"flc.path_ratios=4", "flc.path_ratio_min=-0.3", "flc.imperfection=0.97"});
  const flc::MkOptions options = make_mk_options(loaded);
  ASSERT_EQ(options.path_ratios.size(), 4u);
  EXPECT_DOUBLE_EQ(options.path_ratios.front(), -0.3);
  EXPECT_DOUBLE_EQ(options.path_ratios.back(), 1.0);
  EXPECT_NEAR(options.path_ratios[1], -0.3 + 1.3 / 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(options.imperfection_f0, 0.97);
}

TEST(FlcFromCase, DefaultsAreTheDocumentedOnes) {
  // The case schema is the one place defaults are declared (MkOptions has none of its
  // own); they must be the values docs/flc.md gives, or a user reading it is misled.
  const flc::MkOptions options = make_mk_options(load_case(std::nullopt, {}));
  EXPECT_DOUBLE_EQ(options.imperfection_f0, 0.99);
  EXPECT_DOUBLE_EQ(options.strain_rate_per_s, 0.01);
  EXPECT_NEAR(options.groove_angle_step_rad, 5.0 * pi / 180.0, 1e-15);
  EXPECT_NEAR(options.max_groove_angle_rad, 45.0 * pi / 180.0, 1e-15);
  EXPECT_NEAR(options.groove_angle_tolerance_rad, 0.25 * pi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(options.strain_increment, 1e-3);
  EXPECT_DOUBLE_EQ(options.localization_ratio, 10.0);
  EXPECT_DOUBLE_EQ(options.max_eq_strain, 3.0);
  ASSERT_EQ(options.path_ratios.size(), 21u);  // -1.0, -0.9, ..., 1.0
  for (std::size_t i = 0; i < options.path_ratios.size(); ++i)
    EXPECT_NEAR(options.path_ratios[i], -1.0 + 0.1 * static_cast<double>(i), 1e-12);
  // The module's struct has no defaults: zero-initialised options are refused, not run.
  EXPECT_THROW(flc::validate(flc::MkOptions{}), InputError);
}

}  // namespace
}  // namespace hgmf::io
