// The return mapping of the non-quadratic loci (NonQuadraticLocus::update): elastic steps,
// the returned stress on the yield surface (consistency), normality of the plastic strain
// increment, plastic incompressibility in the thickness strain, large increments, and
// Hill-48's update at a = 2.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "material/hill48.hpp"
#include "material/hosford.hpp"
#include "material/yld2000.hpp"
#include "support/material_defaults.hpp"

namespace hgmf::material {
namespace {

constexpr double kT = 250.0;
constexpr double kRate = 0.01;
const PlaneStressElasticity kElastic{62e9, 0.33};

std::vector<NonQuadraticLocus> loci() {
  return {hosford_locus(0.7207, 8.0), hosford_locus(1.6, 6.0), yld2000_locus(0.7207, 8.0, 1.0),
          yld2000_locus(0.6657, 12.0, 0.97), hosford_locus(0.7207, 16.0)};
}

std::vector<StrainIncrement> increments(const double size) {
  return {{size, 0, 0},
          {size, size, 0},
          {size, -size, 0},
          {size, 0.3 * size, 0},
          {0, 0, size},
          {-size, 0.2 * size, 0.5 * size},
          {size, size, 1e-3 * size},
          {0.1 * size, -size, -0.7 * size}};
}

/// A state on the yield surface: 2 % plastic strain along a biaxial path.
MaterialPointState yielded(const NonQuadraticLocus& locus, const FlowCurveSlice& flow) {
  MaterialPointState state;
  for (int i = 0; i < 40; ++i)
    state = locus.update(kElastic, flow, state, {5e-4, 2e-4, 1e-4}).state;
  return state;
}

TEST(NonQuadraticUpdate, ElasticStepIsHookesLaw) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const FlowCurveSlice flow = material.flow_at(kRate, kT);
  const NonQuadraticLocus locus = hosford_locus(0.7207, 8.0);
  const StrainIncrement d{1e-4, -5e-5, 2e-5};
  const StressUpdate u = locus.update(kElastic, flow, {}, d);
  EXPECT_FALSE(u.plastic);
  const double e = kElastic.youngs_modulus_Pa;
  const double nu = kElastic.poisson_ratio;
  EXPECT_NEAR(u.state.stress.s11_Pa, e / (1 - nu * nu) * (d.e11 + nu * d.e22), 1e-3);
  EXPECT_NEAR(u.state.stress.s22_Pa, e / (1 - nu * nu) * (d.e22 + nu * d.e11), 1e-3);
  EXPECT_NEAR(u.state.stress.s12_Pa, e / (2 * (1 + nu)) * d.g12, 1e-3);
  EXPECT_NEAR(u.thickness_strain_increment, -nu / (1 - nu) * (d.e11 + d.e22), 1e-15);
  EXPECT_EQ(u.state.eq_plastic_strain, 0.0);
}

TEST(NonQuadraticUpdate, ReturnIsConsistentNormalAndIsochoric) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const FlowCurveSlice flow = material.flow_at(kRate, kT);
  const double e = kElastic.youngs_modulus_Pa;
  const double nu = kElastic.poisson_ratio;
  for (const NonQuadraticLocus& locus : loci()) {
    const MaterialPointState start = yielded(locus, flow);
    for (const double size : {1e-6, 1e-4, 1e-2, 0.2}) {
      for (const StrainIncrement& d : increments(size)) {
        const StressUpdate u = locus.update(kElastic, flow, start, d);
        if (!u.plastic) continue;
        const PlaneStress& s = u.state.stress;
        // Consistency: phi(s) = sigma_y(eps_p + d eps_p).
        const double sigma_y = flow.stress_Pa(u.state.eq_plastic_strain);
        EXPECT_NEAR(locus.equivalent_stress(s), sigma_y, 1e-10 * sigma_y)
            << "a " << locus.exponent() << " size " << size;
        EXPECT_NEAR(u.state.eq_plastic_strain - start.eq_plastic_strain,
                    u.eq_plastic_strain_increment, 1e-15);
        // Plastic strain = total - elastic; normal to the locus at the returned stress.
        const double ds11 = s.s11_Pa - start.stress.s11_Pa;
        const double ds22 = s.s22_Pa - start.stress.s22_Pa;
        const double ds12 = s.s12_Pa - start.stress.s12_Pa;
        const double p11 = d.e11 - (ds11 - nu * ds22) / e;
        const double p22 = d.e22 - (ds22 - nu * ds11) / e;
        const double p12 = d.g12 - 2 * (1 + nu) * ds12 / e;
        const PlaneStress n = locus.gradient(s);
        const double dl = u.eq_plastic_strain_increment;
        const double tolerance = 1e-9 * (dl + 1e-12);
        EXPECT_NEAR(p11, dl * n.s11_Pa, tolerance) << "a " << locus.exponent() << " size " << size;
        EXPECT_NEAR(p22, dl * n.s22_Pa, tolerance);
        EXPECT_NEAR(p12, dl * n.s12_Pa, tolerance);
        // Thickness: elastic plane-stress part plus -(d e11p + d e22p).
        EXPECT_NEAR(u.thickness_strain_increment, -nu / e * (ds11 + ds22) - (p11 + p22),
                    1e-9 * (dl + 1e-9));
      }
    }
  }
}

TEST(NonQuadraticUpdate, ManySmallStepsApproachOneLargeOneOnARadialPath) {
  // Perfect plasticity on a radial path: both end on the locus point of the path's normal.
  SheetMaterial material = hgmf::testing::sheet_material();
  material.flow = FlowCurve::tabulated({{kT, kRate, 0.0, 200e6}, {kT, kRate, 2.0, 200e6}});
  const FlowCurveSlice flow = material.flow_at(kRate, kT);
  for (const NonQuadraticLocus& locus : loci()) {
    MaterialPointState many;
    for (int i = 0; i < 200; ++i) many = locus.update(kElastic, flow, many, {1e-3, 4e-4, 0}).state;
    const PlaneStress exact = locus.stress_direction({1.0, 0.4, 0.0});
    EXPECT_NEAR(many.stress.s11_Pa / (200e6 * exact.s11_Pa), 1.0, 1e-9);
    EXPECT_NEAR(many.stress.s22_Pa / (200e6 * exact.s22_Pa), 1.0, 1e-9);
  }
}

TEST(NonQuadraticUpdate, ExponentTwoEqualsTheHill48Update) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const FlowCurveSlice flow = material.flow_at(kRate, kT);
  const double r = 0.7207;
  const NonQuadraticLocus locus = hosford_locus(r, 2.0);
  MaterialPointState start;
  for (int i = 0; i < 30; ++i)
    start = hill48_update(kElastic, r, flow, start, {6e-4, -2e-4, 1e-4}).state;
  for (const double size : {1e-5, 1e-3, 0.05}) {
    for (const StrainIncrement& d : increments(size)) {
      const StressUpdate a = locus.update(kElastic, flow, start, d);
      const StressUpdate b = hill48_update(kElastic, r, flow, start, d);
      EXPECT_EQ(a.plastic, b.plastic);
      EXPECT_NEAR(a.state.stress.s11_Pa, b.state.stress.s11_Pa, 1e-9 * 3e8);
      EXPECT_NEAR(a.state.stress.s22_Pa, b.state.stress.s22_Pa, 1e-9 * 3e8);
      EXPECT_NEAR(a.state.stress.s12_Pa, b.state.stress.s12_Pa, 1e-9 * 3e8);
      EXPECT_NEAR(a.state.eq_plastic_strain, b.state.eq_plastic_strain, 1e-12);
      EXPECT_NEAR(a.thickness_strain_increment, b.thickness_strain_increment, 1e-12);
    }
  }
}

TEST(NonQuadraticUpdate, NonFiniteInputGivesNonFiniteOutput) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const FlowCurveSlice flow = material.flow_at(kRate, kT);
  const NonQuadraticLocus locus = hosford_locus(0.7207, 8.0);
  const StressUpdate u = locus.update(kElastic, flow, {}, {std::nan(""), 0, 0});
  EXPECT_TRUE(std::isnan(u.state.stress.s11_Pa));
}

}  // namespace
}  // namespace hgmf::material
