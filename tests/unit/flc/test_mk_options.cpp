// The M-K options that bound a run's cost, and their agreement with the case schema's
// ranges (a value the case accepts must not be refused later by validate()).
#include <gtest/gtest.h>

#include <chrono>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "flc/marciniak_kuczynski.hpp"
#include "support/flc_defaults.hpp"
#include "support/material_defaults.hpp"

namespace hgmf::flc {
namespace {

TEST(MkOptions, OptionsThatWouldNeverFinishAreInputErrors) {
  MkOptions options = hgmf::testing::mk_options();
  options.groove_angle_step_rad = 1e-300;  // 1e299 groove angles; the int count overflowed
  EXPECT_THROW(validate(options), InputError);
  options = hgmf::testing::mk_options();
  options.strain_increment = 1e-300;  // 3e300 increments
  EXPECT_THROW(validate(options), InputError);
  options = hgmf::testing::mk_options();
  options.max_eq_strain = 1e300;
  EXPECT_THROW(validate(options), InputError);
  options = hgmf::testing::mk_options();
  options.localization_ratio = 1e300;  // never localises, increments shrink towards 0
  EXPECT_THROW(validate(options), InputError);
  options = hgmf::testing::mk_options();
  options.groove_angle_step_rad = min_groove_angle_step_rad;
  options.strain_increment = min_strain_increment;
  EXPECT_NO_THROW(validate(options));
}

TEST(MkOptions, TinyGrooveAngleToleranceStillEnds) {
  // The golden-section search used to loop for ever once the interval stopped shrinking in
  // floating point (a tolerance below its rounding, here 1e-300 rad); it is now capped.
  const material::SheetMaterial material = hgmf::testing::sheet_material();
  MkOptions options = hgmf::testing::mk_options();
  options.groove_angle_step_rad = 15.0 * pi / 180.0;
  options.max_groove_angle_rad = 30.0 * pi / 180.0;
  options.strain_increment = 0.01;
  options.groove_angle_tolerance_rad = 1e-300;
  validate(options);
  const auto start = std::chrono::steady_clock::now();
  const FlcPoint point = marciniak_kuczynski_limit(material, 250.0, -0.3, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(point.localized);
  // 100 golden-section steps of a coarse M-K run take well under a second in Release; the
  // bound only catches a loop that does not end (the test would time out without the cap).
  EXPECT_LT(seconds, 60.0);
  options.groove_angle_tolerance_rad = 0.25 * pi / 180.0;
  const FlcPoint coarse = marciniak_kuczynski_limit(material, 250.0, -0.3, options);
  // The refined search can only find a lower (or equal) limit than a 0.25 deg one, and the
  // curve is flat near its minimum: within 0.5 %.
  EXPECT_LE(point.major_strain, coarse.major_strain * (1.0 + 1e-12));
  EXPECT_NEAR(point.major_strain / coarse.major_strain, 1.0, 5e-3);
}

}  // namespace
}  // namespace hgmf::flc
