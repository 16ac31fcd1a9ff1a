#include "flc/hill_localized_necking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "core/errors.hpp"
#include "material/hill48.hpp"
#include "material/yield_locus.hpp"
#include "support/material_defaults.hpp"

namespace hgmf::flc {
namespace {

// For sigma_y = A (eps0 + eps_p)^n Hill's condition n / (eps0 + kappa eps1) = (1 + rho)/kappa
// gives eps1 + eps2 = (1 + rho) eps1 = n - (1 + rho) eps0 / kappa.
// kappa is the yield function's own equivalent strain of the path: Hill-48's closed form,
// and for Hosford and Yld2000-2d the dual norm of the non-quadratic locus.
TEST(HillLocalizedNecking, PowerLawGivesTheClosedForm) {
  for (const auto kind : {material::YieldFunctionKind::hill48, material::YieldFunctionKind::hosford,
                          material::YieldFunctionKind::yld2000}) {
    material::SheetMaterial material = hgmf::testing::sheet_material();
    material.yield.kind = kind;
    const double t = 250.0;
    const double rate = 0.01;
    const double eps0 = material.flow.initial_yield_strain(rate, t, material.youngs_modulus_Pa(t));
    const material::YieldLocus locus = material::yield_locus_at(material, t);
    for (const double rho : {-0.5, -0.3, -0.1, 0.0}) {
      const FlcPoint p = hill_localized_necking_point(material, t, rho, rate, 3.0);
      const double kappa = std::visit(
          [&](const auto& l) {
            return l.equivalent_strain({1.0, rho, 0.0});
          },
          locus);
      if (kind == material::YieldFunctionKind::hill48) {
        EXPECT_DOUBLE_EQ(kappa,
                         material::hill48_equivalent_strain({1.0, rho, 0.0}, material.r_value(t)));
      }
      EXPECT_TRUE(p.localized);
      EXPECT_NEAR(p.major_strain + p.minor_strain, 0.1328 - (1 + rho) * eps0 / kappa, 1e-9);
      EXPECT_NEAR(p.minor_strain, rho * p.major_strain, 1e-15);
      EXPECT_NEAR(std::tan(p.groove_angle_rad), std::sqrt(-rho), 1e-12);
    }
  }
}

TEST(HillLocalizedNecking, NoNeckWithoutThinning) {
  // rho = -1: d eps3 = 0, the neck force keeps rising with hardening.
  const material::SheetMaterial material = hgmf::testing::sheet_material();
  const FlcPoint p = hill_localized_necking_point(material, 250.0, -1.0, 0.01, 3.0);
  EXPECT_FALSE(p.localized);
  EXPECT_NEAR(std::tan(p.groove_angle_rad), 1.0, 1e-12);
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
  EXPECT_EQ(
      hill_localized_necking(material, 250.0, {-1.0, -0.5, -0.2, 0.0, 0.3, 1.0}, 0.01, 3.0).size(),
      4u);
  EXPECT_THROW((void)hill_localized_necking_point(material, 250.0, 0.2, 0.01, 3.0), InputError);
  EXPECT_THROW((void)hill_localized_necking_point(material, 250.0, -1.01, 0.01, 3.0), InputError);
}

}  // namespace
}  // namespace hgmf::flc
