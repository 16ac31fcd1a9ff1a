#include "material/hill48.hpp"
#include "support/material_defaults.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hgmf::material {
namespace {

constexpr double kT = 250.0;
constexpr double kRate = 0.01;

/// A perfectly plastic sheet (flat table) at 200 MPa, so that yield points are exact.
SheetMaterial perfectly_plastic(const double r) {
  SheetMaterial material = hgmf::testing::sheet_material();
  material.flow = FlowCurve::tabulated({{kT, kRate, 0.0, 200e6}, {kT, kRate, 1.0, 200e6}});
  material.r_slope_per_C = 0.0;
  material.r_intercept = r;
  return material;
}

TEST(Hill48, ReducesToVonMisesForRIsOne) {
  for (const PlaneStress s : {PlaneStress{100e6, 0, 0}, PlaneStress{100e6, 50e6, 30e6},
                              PlaneStress{-80e6, 120e6, -10e6}}) {
    const double mises = std::sqrt(s.s11_Pa * s.s11_Pa + s.s22_Pa * s.s22_Pa - s.s11_Pa * s.s22_Pa +
                                   3.0 * s.s12_Pa * s.s12_Pa);
    EXPECT_NEAR(hill48_equivalent_stress(s, 1.0), mises, 1e-6);
  }
}

TEST(Hill48, ClosedFormYieldPoints) {
  for (const double r : {0.5, 0.7207, 1.0, 2.0}) {
    const double sigma_y = 200e6;
    EXPECT_NEAR(hill48_equivalent_stress({sigma_y, 0, 0}, r), sigma_y, 1e-6);
    const double equibiaxial = sigma_y * std::sqrt((1.0 + r) / 2.0);
    EXPECT_NEAR(hill48_equivalent_stress({equibiaxial, equibiaxial, 0}, r), sigma_y, 1e-6);
    // Plane strain (d e22p = 0): s22 = r/(1+r) s11, s11 = sigma_y (1+r)/sqrt(1+2r).
    const double s11 = sigma_y * (1.0 + r) / std::sqrt(1.0 + 2.0 * r);
    const PlaneStress plane_strain{s11, r / (1.0 + r) * s11, 0};
    EXPECT_NEAR(hill48_equivalent_stress(plane_strain, r), sigma_y, 1e-6);
    EXPECT_NEAR(hill48_gradient(plane_strain, r).s22_Pa, 0.0, 1e-12);
  }
}

TEST(Hill48, GradientMatchesFiniteDifferencesAndIsHomogeneous) {
  const double r = 0.7;
  const PlaneStress s{150e6, -40e6, 25e6};
  const PlaneStress gradient = hill48_gradient(s, r);
  const double h = 1.0;
  const auto phi = [&](PlaneStress p) { return hill48_equivalent_stress(p, r); };
  EXPECT_NEAR(
      gradient.s11_Pa,
      (phi({s.s11_Pa + h, s.s22_Pa, s.s12_Pa}) - phi({s.s11_Pa - h, s.s22_Pa, s.s12_Pa})) / (2 * h),
      1e-6);
  EXPECT_NEAR(
      gradient.s22_Pa,
      (phi({s.s11_Pa, s.s22_Pa + h, s.s12_Pa}) - phi({s.s11_Pa, s.s22_Pa - h, s.s12_Pa})) / (2 * h),
      1e-6);
  EXPECT_NEAR(
      gradient.s12_Pa,
      (phi({s.s11_Pa, s.s22_Pa, s.s12_Pa + h}) - phi({s.s11_Pa, s.s22_Pa, s.s12_Pa - h})) / (2 * h),
      1e-6);
  // Euler: s : grad(phi) = phi.
  EXPECT_NEAR(s.s11_Pa * gradient.s11_Pa + s.s22_Pa * gradient.s22_Pa + s.s12_Pa * gradient.s12_Pa,
              phi(s), 1e-4);
}

TEST(Hill48, DualNormAndStressDirectionInvertTheFlowRule) {
  for (const double r : {0.5, 0.7207, 1.0, 1.8}) {
    for (const PlaneStress s : {PlaneStress{1, 0, 0}, PlaneStress{1, 1, 0},
                                PlaneStress{0.3, -0.8, 0.4}, PlaneStress{-0.2, 0.1, -0.7}}) {
      const double phi = hill48_equivalent_stress(s, r);
      const PlaneStress n = hill48_gradient(s, r);
      const double eq_strain = 0.013;
      const StrainIncrement d{eq_strain * n.s11_Pa, eq_strain * n.s22_Pa, eq_strain * n.s12_Pa};
      EXPECT_NEAR(hill48_equivalent_strain(d, r), eq_strain, 1e-14);
      const PlaneStress direction = hill48_stress_direction(d, r);
      EXPECT_NEAR(direction.s11_Pa, s.s11_Pa / phi, 1e-12);
      EXPECT_NEAR(direction.s22_Pa, s.s22_Pa / phi, 1e-12);
      EXPECT_NEAR(direction.s12_Pa, s.s12_Pa / phi, 1e-12);
    }
  }
}

TEST(Hill48Update, SmallIncrementIsElasticPlaneStress) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const double e = material.youngs_modulus_Pa(kT);
  const double nu = material.poisson_ratio;
  const StrainIncrement d{1e-4, -2e-5, 3e-5};
  const StressUpdate u = hill48_update(material, {}, d, kRate, kT);
  EXPECT_FALSE(u.plastic);
  const double c = e / (1 - nu * nu);
  EXPECT_NEAR(u.state.stress.s11_Pa, c * (d.e11 + nu * d.e22), 1e-3);
  EXPECT_NEAR(u.state.stress.s22_Pa, c * (d.e22 + nu * d.e11), 1e-3);
  EXPECT_NEAR(u.state.stress.s12_Pa, e / (2 * (1 + nu)) * d.g12, 1e-3);
  EXPECT_NEAR(u.thickness_strain_increment, -nu / (1 - nu) * (d.e11 + d.e22), 1e-15);
  EXPECT_EQ(u.eq_plastic_strain_increment, 0.0);
}

TEST(Hill48Update, ReturnedStressLiesOnTheYieldSurface) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const double r = material.r_value(kT);
  const std::vector<StrainIncrement> increments = {
      {0.01, 0, 0}, {0.01, 0.01, 0}, {0.02, -0.01, 0.005}, {-0.005, 0.003, -0.02}, {0.2, 0.1, 0}};
  MaterialPointState start;
  start.stress = {150e6, 60e6, 20e6};
  start.eq_plastic_strain = 0.05;
  for (const StrainIncrement& d : increments) {
    const StressUpdate u = hill48_update(material, start, d, kRate, kT);
    ASSERT_TRUE(u.plastic);
    const double sigma_y = material.flow_stress_Pa(u.state.eq_plastic_strain, kRate, kT);
    EXPECT_NEAR(hill48_equivalent_stress(u.state.stress, r), sigma_y, 1e-9 * sigma_y);
    EXPECT_GT(u.eq_plastic_strain_increment, 0.0);
    EXPECT_DOUBLE_EQ(u.state.eq_plastic_strain,
                     start.eq_plastic_strain + u.eq_plastic_strain_increment);
  }
}

// The plastic strain increment (total minus elastic) is normal to the yield surface at the
// returned stress (backward Euler), has the equivalent strain d eps_p, and is isochoric:
// the plastic thickness strain is -(d e11p + d e22p).
TEST(Hill48Update, FlowRuleAndPlasticIncompressibility) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const double e = material.youngs_modulus_Pa(kT);
  const double nu = material.poisson_ratio;
  const double r = material.r_value(kT);
  MaterialPointState start;
  start.stress = {180e6, 90e6, -15e6};
  start.eq_plastic_strain = 0.02;
  const StrainIncrement d{0.006, -0.002, 0.004};
  const StressUpdate u = hill48_update(material, start, d, kRate, kT);
  ASSERT_TRUE(u.plastic);
  const PlaneStress& s = u.state.stress;
  const double ds11 = s.s11_Pa - start.stress.s11_Pa;
  const double ds22 = s.s22_Pa - start.stress.s22_Pa;
  const double ds12 = s.s12_Pa - start.stress.s12_Pa;
  const StrainIncrement plastic{d.e11 - (ds11 - nu * ds22) / e, d.e22 - (ds22 - nu * ds11) / e,
                                d.g12 - ds12 * 2 * (1 + nu) / e};
  const PlaneStress n = hill48_gradient(s, r);
  const double dp = u.eq_plastic_strain_increment;
  EXPECT_NEAR(plastic.e11, dp * n.s11_Pa, 1e-12);
  EXPECT_NEAR(plastic.e22, dp * n.s22_Pa, 1e-12);
  EXPECT_NEAR(plastic.g12, dp * n.s12_Pa, 1e-12);
  EXPECT_NEAR(hill48_equivalent_strain(plastic, r), dp, 1e-12);
  const double elastic_thickness = -nu / e * (ds11 + ds22);
  EXPECT_NEAR(u.thickness_strain_increment - elastic_thickness, -(plastic.e11 + plastic.e22),
              1e-14);
}

TEST(Hill48Update, HugeIncrementStillConverges) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const StressUpdate u = hill48_update(material, {}, {0.5, -0.25, 0.3}, kRate, kT);
  ASSERT_TRUE(u.plastic);
  const double sigma_y = material.flow_stress_Pa(u.state.eq_plastic_strain, kRate, kT);
  EXPECT_NEAR(hill48_equivalent_stress(u.state.stress, material.r_value(kT)), sigma_y,
              1e-9 * sigma_y);
}

TEST(Hill48Update, PerfectPlasticityReturnsToTheClosedFormPoints) {
  const double r = 0.7207;
  const SheetMaterial material = perfectly_plastic(r);
  // Equibiaxial stretching stays equibiaxial: s = sigma_y sqrt((1+r)/2).
  const StressUpdate equibiaxial = hill48_update(material, {}, {0.05, 0.05, 0}, kRate, kT);
  EXPECT_NEAR(equibiaxial.state.stress.s11_Pa, 200e6 * std::sqrt((1 + r) / 2), 1e-3);
  EXPECT_NEAR(equibiaxial.state.stress.s22_Pa, 200e6 * std::sqrt((1 + r) / 2), 1e-3);
}

}  // namespace
}  // namespace hgmf::material

namespace hgmf::material {
namespace {

TEST(Hill48Update, SharedSliceOverloadGivesTheSameUpdate) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  MaterialPointState start;
  start.stress = {150e6, 60e6, 10e6};
  start.eq_plastic_strain = 0.05;
  const StrainIncrement d{2e-3, -1e-3, 5e-4};
  const StressUpdate a = hill48_update(material, start, d, 0.3, 220.0);
  const StressUpdate b = hill48_update(material, material.flow_at(0.3, 220.0), start, d, 220.0);
  EXPECT_EQ(a.state.stress.s11_Pa, b.state.stress.s11_Pa);
  EXPECT_EQ(a.state.stress.s22_Pa, b.state.stress.s22_Pa);
  EXPECT_EQ(a.state.eq_plastic_strain, b.state.eq_plastic_strain);
  EXPECT_EQ(a.thickness_strain_increment, b.thickness_strain_increment);
}

}  // namespace
}  // namespace hgmf::material
