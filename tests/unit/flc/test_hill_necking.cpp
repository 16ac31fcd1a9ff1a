#include "flc/hill_localized_necking.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "material/hill48.hpp"
#include "support/material_defaults.hpp"

namespace hgmf::flc {
namespace {

// For sigma_y = A (eps0 + eps_p)^n Hill's condition n / (eps0 + kappa eps1) = (1 + rho)/kappa
// gives eps1 + eps2 = (1 + rho) eps1 = n - (1 + rho) eps0 / kappa.
TEST(HillLocalizedNecking, PowerLawGivesTheClosedForm) {
  const material::SheetMaterial material = hgmf::testing::sheet_material();
  const double t = 250.0;
  const double rate = 0.01;
  const double r = material.r_value(t);
  const double eps0 = material.flow.initial_yield_strain(rate, t, material.youngs_modulus_Pa(t));
  for (const double rho : {-0.5, -0.3, -0.1, 0.0}) {
    const FlcPoint p = hill_localized_necking_point(material, t, rho, rate, 3.0);
    const double kappa = material::hill48_equivalent_strain({1.0, rho, 0.0}, r);
    EXPECT_TRUE(p.localized);
    EXPECT_NEAR(p.major_strain + p.minor_strain, 0.1328 - (1 + rho) * eps0 / kappa, 1e-9);
    EXPECT_NEAR(p.minor_strain, rho * p.major_strain, 1e-15);
    EXPECT_NEAR(std::tan(p.groove_angle_rad), std::sqrt(-rho), 1e-12);
  }
}

TEST(HillLocalizedNecking, WithoutEps0ItIsTheLineEps1PlusEps2EqualsN) {
  material::SheetMaterial material = hgmf::testing::sheet_material();
  material.youngs_modulus_20C_Pa = material.youngs_modulus_300C_Pa = 1e30;  // eps0 -> 0
  for (const double rho : {-0.5, -0.25, 0.0}) {
    const FlcPoint p = hill_localized_necking_point(material, 200.0, rho, 0.01, 3.0);
    EXPECT_NEAR(p.major_strain + p.minor_strain, 0.1328, 1e-9);
  }
}

TEST(HillLocalizedNecking, TabulatedPerfectPlasticityNecksAtOnce) {
  material::SheetMaterial material = hgmf::testing::sheet_material();
  material.flow = material::FlowCurve::tabulated({{250, 0.01, 0.0, 2e8}, {250, 0.01, 1.0, 2e8}});
  EXPECT_DOUBLE_EQ(hill_localized_necking_point(material, 250.0, -0.3, 0.01, 3.0).major_strain,
                   0.0);
}

TEST(HillLocalizedNecking, LineSkipsPositiveRatiosAndRejectsBadOnes) {
  const material::SheetMaterial material = hgmf::testing::sheet_material();
  EXPECT_EQ(hill_localized_necking(material, 250.0, {-0.5, -0.2, 0.0, 0.3, 1.0}, 0.01, 3.0).size(),
            3u);
  EXPECT_THROW((void)hill_localized_necking_point(material, 250.0, 0.2, 0.01, 3.0), InputError);
  EXPECT_THROW((void)hill_localized_necking_point(material, 250.0, -1.0, 0.01, 3.0), InputError);
}

}  // namespace
}  // namespace hgmf::flc
