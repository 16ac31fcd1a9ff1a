// Strain-driven material-point tests of the non-quadratic updates (Hosford 1979 and
// Yld2000-2d, a = 8, r of equation 2 at 250 degC), the counterpart of test_strain_driven.cpp
// for Hill-48:
//  - uniaxial tension (s22 = s12 = 0 by iterating on e22) reproduces the flow curve
//    sigma_y(eps_p) with eps_p = e11 - s11/E (for a function normalised to uniaxial yield the
//    equivalent plastic strain is the uniaxial one), and the Lankford ratio
//    d e22p / d e33p = r;
//  - equibiaxial tension reaches s = sigma_b(eps_p), sigma_b / sigma_y = ((1+r)/2)^(1/a)
//    for Hosford and the chosen biaxial ratio for Yld2000-2d;
//  - on a proportional path e22 = rho e11 the plastic strain ratio tends to rho, and the
//    stress ratio is the one whose flow direction is that plastic ratio, found here by
//    bisection on the principal-stress formula of Hosford (independent of the library's
//    search along the locus).
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "material/hosford.hpp"
#include "material/yield_locus.hpp"
#include "support/material_defaults.hpp"

namespace hgmf::material {
namespace {

constexpr double kT = 250.0;
constexpr double kRate = 0.01;

SheetMaterial sheet(const YieldFunctionKind kind) {
  SheetMaterial material = hgmf::testing::sheet_material();
  material.yield.kind = kind;
  material.yield.exponent = 8.0;
  material.yield.biaxial_yield_ratio = 1.02;
  return material;
}

NonQuadraticLocus locus_of(const SheetMaterial& material) {
  return std::get<NonQuadraticLocus>(yield_locus_at(material, kT));
}

TEST(StrainDrivenNonQuadratic, UniaxialTensionReproducesTheFlowCurveAndR) {
  for (const auto kind : {YieldFunctionKind::hosford, YieldFunctionKind::yld2000}) {
    const SheetMaterial material = sheet(kind);
    const NonQuadraticLocus locus = locus_of(material);
    const PlaneStressElasticity elastic = elasticity_at(material, kT);
    const FlowCurveSlice flow = material.flow_at(kRate, kT);
    const double e = elastic.youngs_modulus_Pa;
    const double nu = elastic.poisson_ratio;
    const double r = material.r_value(kT);
    MaterialPointState state;
    double e11 = 0.0, e22 = 0.0, e33 = 0.0;
    double de22 = -nu * 5e-4;
    for (int step = 0; step < 600; ++step) {
      const double de11 = 5e-4;
      // Secant on e22 for s22 = 0 after the step.
      double x0 = de22, x1 = de22 - 1e-6;
      double f0 = locus.update(elastic, flow, state, {de11, x0, 0}).state.stress.s22_Pa;
      double f1 = locus.update(elastic, flow, state, {de11, x1, 0}).state.stress.s22_Pa;
      for (int i = 0; i < 50 && std::abs(f1) > 1e-3; ++i) {
        const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
        x0 = x1;
        f0 = f1;
        x1 = x2;
        f1 = locus.update(elastic, flow, state, {de11, x1, 0}).state.stress.s22_Pa;
      }
      de22 = x1;
      const StressUpdate u = locus.update(elastic, flow, state, {de11, de22, 0});
      state = u.state;
      e11 += de11;
      e22 += de22;
      e33 += u.thickness_strain_increment;
      const double s11 = state.stress.s11_Pa;
      if (u.plastic) {
        EXPECT_NEAR(s11, flow.stress_Pa(e11 - s11 / e), 1e-6 * s11)
            << yield_function_name(kind) << " step " << step;
        EXPECT_NEAR(state.eq_plastic_strain, e11 - s11 / e, 1e-9);
      }
    }
    const double s11 = state.stress.s11_Pa;
    const double e22p = e22 + nu * s11 / e;
    const double e33p = e33 + nu * s11 / e;
    EXPECT_NEAR(e22p / e33p, r, 1e-6) << yield_function_name(kind);
    // Each step's return is solved to 1e-12 of the yield stress: 600 steps sum to 1e-11.
    EXPECT_NEAR(e11 - s11 / e + e22p + e33p, 0.0, 1e-11);
  }
}

TEST(StrainDrivenNonQuadratic, EquibiaxialTensionReachesTheBiaxialYieldStress) {
  for (const auto kind : {YieldFunctionKind::hosford, YieldFunctionKind::yld2000}) {
    const SheetMaterial material = sheet(kind);
    const NonQuadraticLocus locus = locus_of(material);
    const PlaneStressElasticity elastic = elasticity_at(material, kT);
    const FlowCurveSlice flow = material.flow_at(kRate, kT);
    const double r = material.r_value(kT);
    const double ratio = kind == YieldFunctionKind::hosford ? std::pow((1 + r) / 2, 1.0 / 8.0)
                                                            : material.yield.biaxial_yield_ratio;
    MaterialPointState state;
    for (int step = 0; step < 200; ++step)
      state = locus.update(elastic, flow, state, {1e-3, 1e-3, 0}).state;
    const double sigma_y = flow.stress_Pa(state.eq_plastic_strain);
    EXPECT_NEAR(state.stress.s11_Pa / (ratio * sigma_y), 1.0, 1e-10) << yield_function_name(kind);
    EXPECT_NEAR(state.stress.s22_Pa, state.stress.s11_Pa, 1e-6);
  }
}

TEST(StrainDrivenNonQuadratic, ProportionalPathsTendToTheFlowRulesStressRatio) {
  const SheetMaterial material = sheet(YieldFunctionKind::hosford);
  const NonQuadraticLocus locus = locus_of(material);
  const PlaneStressElasticity elastic = elasticity_at(material, kT);
  const FlowCurveSlice flow = material.flow_at(kRate, kT);
  const double r = material.r_value(kT);
  const double a = 8.0;
  const double e = elastic.youngs_modulus_Pa;
  const double nu = elastic.poisson_ratio;
  for (const double rho : {-0.5, -0.25, 0.0, 0.3, 0.6}) {
    MaterialPointState state;
    MaterialPointState before;
    for (int step = 0; step < 300; ++step) {
      before = state;
      state = locus.update(elastic, flow, state, {1e-3, rho * 1e-3, 0}).state;
    }
    // The last step's plastic strain ratio: the total minus the elastic part.
    const double ds11 = state.stress.s11_Pa - before.stress.s11_Pa;
    const double ds22 = state.stress.s22_Pa - before.stress.s22_Pa;
    const double plastic_ratio =
        (rho * 1e-3 - (ds22 - nu * ds11) / e) / (1e-3 - (ds11 - nu * ds22) / e);
    // Elastic strain still changes with hardening, so the path ratio is approached.
    EXPECT_NEAR(plastic_ratio, rho, 1e-3);
    // d e2 / d e1 of Hosford at stresses (1, alpha), alpha in (-1, 1): from the derivatives
    // of r |1 - alpha|^a + 1 + |alpha|^a, rising with alpha.
    const auto flow_ratio = [&](const double alpha) {
      const double u = std::pow(std::abs(1 - alpha), a - 1);
      const double v = std::copysign(std::pow(std::abs(alpha), a - 1), alpha);
      return (-r * u + v) / (r * u + 1);
    };
    double low = -0.99, high = 1.0;
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (low + high);
      (flow_ratio(mid) < plastic_ratio ? low : high) = mid;
    }
    // Normality of the backward-Euler return: the stress is the one of that plastic ratio.
    EXPECT_NEAR(state.stress.s22_Pa / state.stress.s11_Pa, 0.5 * (low + high), 1e-8)
        << "rho = " << rho;
    EXPECT_NEAR(hosford_equivalent_stress(state.stress, r, a),
                flow.stress_Pa(state.eq_plastic_strain), 1e-9 * state.stress.s11_Pa);
  }
}

}  // namespace
}  // namespace hgmf::material
