#include "material/flow_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "support/material_defaults.hpp"

namespace hgmf::material {
namespace {

constexpr double kE = 65e9;

// Equation 1 at total equivalent strain, written out independently of the library.
double equation1_Pa(const double total_strain, const double rate, const double t) {
  return 791.59e6 * std::pow(total_strain, 0.1328) * std::pow(rate, 0.0208) * std::exp(-0.0017 * t);
}

TEST(FlowLaw, InitialYieldStrainMeetsTheElasticLine) {
  const FlowCurve curve = FlowCurve::power_law(hgmf::testing::power_flow_law());
  for (const double t : {20.0, 200.0, 250.0, 300.0}) {
    for (const double rate : {1e-3, 1e-2, 1.0}) {
      const double eps0 = curve.initial_yield_strain(rate, t, kE);
      EXPECT_GT(eps0, 0.0);
      // E * eps0 = sigma(eps0) and the plastic curve starts there.
      EXPECT_NEAR(kE * eps0, equation1_Pa(eps0, rate, t), 1e-9 * kE * eps0);
      EXPECT_NEAR(curve.flow_stress_Pa(0.0, rate, t, kE), kE * eps0, 1e-9 * kE * eps0);
    }
  }
}

TEST(FlowLaw, PlasticCurveIsEquationOneShiftedByEps0) {
  const FlowCurve curve = FlowCurve::power_law(hgmf::testing::power_flow_law());
  const double rate = 0.05;
  const double t = 250.0;
  const double eps0 = curve.initial_yield_strain(rate, t, kE);
  for (const double eps_p : {0.0, 0.01, 0.1, 0.5}) {
    const double expected = equation1_Pa(eps0 + eps_p, rate, t);
    EXPECT_NEAR(curve.flow_stress_Pa(eps_p, rate, t, kE), expected, 1e-12 * expected);
    const double slope = 0.1328 * expected / (eps0 + eps_p);
    EXPECT_NEAR(curve.hardening_modulus_Pa(eps_p, rate, t, kE), slope, 1e-12 * slope);
  }
}

TEST(FlowLaw, HardeningModulusIsTheSlope) {
  const FlowCurve curve = FlowCurve::power_law(hgmf::testing::power_flow_law());
  const double h = 1e-7;
  for (const double eps_p : {0.001, 0.05, 0.3}) {
    const double numeric = (curve.flow_stress_Pa(eps_p + h, 0.01, 250.0, kE) -
                            curve.flow_stress_Pa(eps_p - h, 0.01, 250.0, kE)) /
                           (2 * h);
    EXPECT_NEAR(curve.hardening_modulus_Pa(eps_p, 0.01, 250.0, kE), numeric, 1e-5 * numeric);
  }
}

TEST(FlowLaw, RatesBelowTheFloorAreRaisedToIt) {
  const FlowCurve curve = FlowCurve::power_law(hgmf::testing::power_flow_law());
  const double at_floor = curve.flow_stress_Pa(0.1, 1e-5, 250.0, kE);
  EXPECT_DOUBLE_EQ(curve.flow_stress_Pa(0.1, 1e-8, 250.0, kE), at_floor);
  EXPECT_DOUBLE_EQ(curve.flow_stress_Pa(0.1, 0.0, 250.0, kE), at_floor);
  EXPECT_DOUBLE_EQ(curve.flow_stress_Pa(0.1, -1.0, 250.0, kE), at_floor);
  // A NaN rate (0/0 of an element that has not moved) is raised to the floor too; it used
  // to pass through std::max(NaN, floor) = NaN into the stress.
  EXPECT_DOUBLE_EQ(curve.flow_stress_Pa(0.1, std::nan(""), 250.0, kE), at_floor);
  EXPECT_DOUBLE_EQ(curve.initial_yield_strain(std::nan(""), 250.0, kE),
                   curve.initial_yield_strain(1e-5, 250.0, kE));
  EXPECT_GT(curve.flow_stress_Pa(0.1, 2e-5, 250.0, kE), at_floor);
  PowerFlowLaw law = hgmf::testing::power_flow_law();
  law.strain_rate_floor_per_s = 1e-3;
  const FlowCurve raised = FlowCurve::power_law(law);
  EXPECT_DOUBLE_EQ(raised.flow_stress_Pa(0.1, 1e-4, 250.0, kE),
                   raised.flow_stress_Pa(0.1, 1e-3, 250.0, kE));
}

TEST(FlowLaw, ThermalFactorAndRateSensitivity) {
  const FlowCurve curve = FlowCurve::power_law(hgmf::testing::power_flow_law());
  // At a fixed total strain the stress scales as exp(-0.0017 dt) and rate^0.0208; compare
  // through eps0-free ratios at large plastic strain where eps0 << eps_p is not needed:
  // use the exact eps0 of each state.
  const double e1 = curve.initial_yield_strain(0.01, 200.0, kE);
  const double e2 = curve.initial_yield_strain(0.01, 300.0, kE);
  EXPECT_NEAR(curve.flow_stress_Pa(0.2 - e1, 0.01, 200.0, kE) /
                  curve.flow_stress_Pa(0.2 - e2, 0.01, 300.0, kE),
              std::exp(0.0017 * 100.0), 1e-12);
  const double e3 = curve.initial_yield_strain(1.0, 250.0, kE);
  const double e4 = curve.initial_yield_strain(1e-2, 250.0, kE);
  EXPECT_NEAR(curve.flow_stress_Pa(0.2 - e3, 1.0, 250.0, kE) /
                  curve.flow_stress_Pa(0.2 - e4, 1e-2, 250.0, kE),
              std::pow(100.0, 0.0208), 1e-12);
}

TEST(FlowLaw, BadParametersAreInputErrors) {
  PowerFlowLaw law = hgmf::testing::power_flow_law();
  law.hardening_exponent = 1.0;
  EXPECT_THROW((void)FlowCurve::power_law(law), InputError);
  law = {};
  law.strength_coefficient_Pa = -1.0;
  EXPECT_THROW((void)FlowCurve::power_law(law), InputError);
  law = {};
  law.strain_rate_floor_per_s = 0.0;
  EXPECT_THROW((void)FlowCurve::power_law(law), InputError);
  law = {};
  law.rate_sensitivity = std::nan("");
  EXPECT_THROW((void)FlowCurve::power_law(law), InputError);
}

// --- tables -------------------------------------------------------------------------

TEST(FlowTable, InterpolatesLinearlyInStrainTemperatureAndLogRate) {
  const std::vector<FlowTablePoint> points = {
      {200.0, 0.01, 0.0, 100e6}, {200.0, 0.01, 0.1, 200e6},  //
      {200.0, 1.00, 0.0, 120e6}, {200.0, 1.00, 0.1, 240e6},  //
      {300.0, 0.01, 0.0, 60e6},  {300.0, 0.01, 0.1, 100e6},
  };
  const FlowCurve curve = FlowCurve::tabulated(points);
  EXPECT_EQ(curve.kind(), FlowCurve::Kind::tabulated);
  // In strain.
  EXPECT_NEAR(curve.flow_stress_Pa(0.05, 0.01, 200.0, kE), 150e6, 1e-6);
  EXPECT_NEAR(curve.hardening_modulus_Pa(0.05, 0.01, 200.0, kE), 1e9, 1e-3);
  // In log(rate): 0.1 1/s is halfway between 0.01 and 1 in log.
  EXPECT_NEAR(curve.flow_stress_Pa(0.05, 0.1, 200.0, kE), 0.5 * (150e6 + 180e6), 1e-4);
  // In temperature (300 degC has one rate: rate-independent there).
  EXPECT_NEAR(curve.flow_stress_Pa(0.05, 0.01, 250.0, kE), 0.5 * (150e6 + 80e6), 1e-4);
  EXPECT_NEAR(curve.flow_stress_Pa(0.05, 1.0, 250.0, kE), 0.5 * (180e6 + 80e6), 1e-4);
  EXPECT_NEAR(curve.hardening_modulus_Pa(0.05, 0.01, 250.0, kE), 0.5 * (1e9 + 4e8), 1e-3);
}

TEST(FlowTable, BeyondItsEndsExtrapolatesHardeningAndClampsTheRest) {
  const FlowCurve curve = FlowCurve::tabulated({{250.0, 0.01, 0.02, 100e6},
                                                {250.0, 0.01, 0.2, 200e6},
                                                {250.0, 1.0, 0.02, 110e6},
                                                {250.0, 1.0, 0.2, 220e6}});
  // Below the first strain: the first stress, slope zero.
  EXPECT_DOUBLE_EQ(curve.flow_stress_Pa(0.0, 0.01, 250.0, kE), 100e6);
  EXPECT_DOUBLE_EQ(curve.hardening_modulus_Pa(0.0, 0.01, 250.0, kE), 0.0);
  // Beyond the last strain: the last segment's power law, n = ln 2 / ln 10 (continuous in
  // stress, and its slope is n sigma / eps).
  const double n = std::log(2.0) / std::log(10.0);
  EXPECT_NEAR(curve.flow_stress_Pa(0.5, 0.01, 250.0, kE), 200e6 * std::pow(2.5, n), 1e-3);
  EXPECT_NEAR(curve.hardening_modulus_Pa(0.5, 0.01, 250.0, kE), n * 200e6 * std::pow(2.5, n) / 0.5,
              1e-3);
  EXPECT_NEAR(curve.flow_stress_Pa(0.2 + 1e-12, 0.01, 250.0, kE), 200e6, 1e-2);
  // Temperatures outside the table take the nearest; rates below the lowest too.
  EXPECT_DOUBLE_EQ(curve.flow_stress_Pa(0.2, 0.01, 20.0, kE), 200e6);
  EXPECT_DOUBLE_EQ(curve.flow_stress_Pa(0.2, 1e-6, 400.0, kE), 200e6);
  EXPECT_DOUBLE_EQ(curve.flow_stress_Pa(0.2, 0.0, 250.0, kE), 200e6);
  // Rates above the highest: linear in log(rate) through the two highest, 100 1/s is one
  // more interval of two decades: 220 + (220 - 200) = 240 MPa.
  EXPECT_NEAR(curve.flow_stress_Pa(0.2, 100.0, 250.0, kE), 240e6, 1e-3);
  EXPECT_NEAR(curve.flow_stress_Pa(0.2, 10.0, 250.0, kE), 230e6, 1e-3);
  EXPECT_DOUBLE_EQ(curve.initial_yield_strain(0.01, 250.0, kE), 0.0);
}

TEST(FlowTable, ExtrapolationIsMonotoneAndKeepsAFallingOrFlatEnd) {
  // A curve whose last segment softens stays flat beyond it; a perfectly plastic one too.
  const FlowCurve softening = FlowCurve::tabulated(
      {{250.0, 0.01, 0.0, 100e6}, {250.0, 0.01, 0.1, 150e6}, {250.0, 0.01, 0.2, 140e6}});
  EXPECT_DOUBLE_EQ(softening.flow_stress_Pa(1.0, 0.01, 250.0, kE), 140e6);
  EXPECT_DOUBLE_EQ(softening.hardening_modulus_Pa(1.0, 0.01, 250.0, kE), 0.0);
  // A two-point curve from zero strain goes on linearly.
  const FlowCurve two_points =
      FlowCurve::tabulated({{250.0, 0.01, 0.0, 100e6}, {250.0, 0.01, 0.1, 120e6}});
  EXPECT_NEAR(two_points.flow_stress_Pa(0.3, 0.01, 250.0, kE), 160e6, 1e-3);
  // Negative rate sensitivity at some strain: above the highest rate the stress keeps the
  // highest rate's value there (never falls with rate), and rises elsewhere.
  const FlowCurve mixed = FlowCurve::tabulated({{250.0, 0.01, 0.0, 100e6},
                                                {250.0, 0.01, 0.5, 200e6},
                                                {250.0, 1.0, 0.0, 120e6},
                                                {250.0, 1.0, 0.5, 190e6}});
  EXPECT_DOUBLE_EQ(mixed.flow_stress_Pa(0.5, 100.0, 250.0, kE), 190e6);
  EXPECT_NEAR(mixed.flow_stress_Pa(0.0, 100.0, 250.0, kE), 140e6, 1e-3);
  // Monotone in strain, rate and temperature over and beyond a table of rising curves.
  const FlowCurve table = FlowCurve::tabulated({{200.0, 1e-3, 0.0, 150e6},
                                                {200.0, 1e-3, 0.1, 180e6},
                                                {200.0, 1e-1, 0.0, 170e6},
                                                {200.0, 1e-1, 0.1, 205e6},
                                                {300.0, 1e-3, 0.0, 60e6},
                                                {300.0, 1e-3, 0.1, 65e6},
                                                {300.0, 1e-1, 0.0, 80e6},
                                                {300.0, 1e-1, 0.1, 90e6}});
  for (const double t : {150.0, 200.0, 260.0, 300.0, 350.0}) {
    double previous_rate_stress = 0.0;
    for (const double rate : {1e-6, 1e-3, 1e-2, 1e-1, 1.0, 1e2}) {
      double previous = 0.0;
      for (const double eps : {0.0, 0.05, 0.1, 0.2, 0.5, 1.0}) {
        const double stress = table.flow_stress_Pa(eps, rate, t, kE);
        EXPECT_GE(stress, previous) << t << " " << rate << " " << eps;
        EXPECT_GE(table.hardening_modulus_Pa(eps, rate, t, kE), 0.0);
        previous = stress;
      }
      EXPECT_GE(previous, previous_rate_stress) << t << " " << rate;
      previous_rate_stress = previous;
    }
  }
  EXPECT_GT(table.flow_stress_Pa(0.3, 0.01, 250.0, kE), table.flow_stress_Pa(0.3, 0.01, 260.0, kE));
}

TEST(FlowTable, UnsortedInputIsSorted) {
  const FlowCurve curve = FlowCurve::tabulated(
      {{250.0, 0.01, 0.2, 200e6}, {250.0, 0.01, 0.0, 100e6}, {250.0, 0.01, 0.1, 160e6}});
  EXPECT_NEAR(curve.flow_stress_Pa(0.15, 0.01, 250.0, kE), 180e6, 1e-4);
}

TEST(FlowTable, UnusableTablesAreInputErrors) {
  EXPECT_THROW((void)FlowCurve::tabulated({}), InputError);
  EXPECT_THROW((void)FlowCurve::tabulated({{250.0, 0.0, 0.0, 1e8}}), InputError);
  EXPECT_THROW((void)FlowCurve::tabulated({{250.0, 0.01, -0.1, 1e8}}), InputError);
  EXPECT_THROW((void)FlowCurve::tabulated({{250.0, 0.01, 0.0, 0.0}}), InputError);
  EXPECT_THROW((void)FlowCurve::tabulated({{250.0, 0.01, 0.0, std::nan("")}}), InputError);
  EXPECT_THROW((void)FlowCurve::tabulated({{250.0, 0.01, 0.1, 1e8}, {250.0, 0.01, 0.1, 2e8}}),
               InputError);
}

// A table written from equation 1 (with its eps0 convention at each temperature and rate)
// reproduces equation 1 between its nodes to the interpolation error.
TEST(FlowTable, ReproducesEquationOneWhenTabulatedFromIt) {
  const FlowCurve law = FlowCurve::power_law(hgmf::testing::power_flow_law());
  std::vector<FlowTablePoint> points;
  const std::vector<double> temperatures = {200.0, 225.0, 250.0, 275.0, 300.0};
  const std::vector<double> rates = {1e-4, 1e-3, 1e-2, 1e-1, 1.0};
  for (const double t : temperatures) {
    for (const double rate : rates) {
      for (int i = 0; i <= 400; ++i) {
        const double eps_p = 0.5 * std::pow(i / 400.0, 2.0);  // denser near yield
        points.push_back({t, rate, eps_p, law.flow_stress_Pa(eps_p, rate, t, kE)});
      }
    }
  }
  const FlowCurve table = FlowCurve::tabulated(points);
  double worst = 0.0;
  for (const double t : {200.0, 210.0, 237.5, 250.0, 290.0}) {
    for (const double rate : {1e-4, 3e-4, 5e-3, 0.01, 0.7}) {
      for (const double eps_p : {0.0, 1e-4, 0.003, 0.02, 0.11, 0.33, 0.5}) {
        const double exact = law.flow_stress_Pa(eps_p, rate, t, kE);
        const double tabulated = table.flow_stress_Pa(eps_p, rate, t, kE);
        worst = std::max(worst, std::abs(tabulated / exact - 1.0));
      }
    }
  }
  // Interpolation error bounds: linear in T of exp(-0.0017 t) over 25 degC,
  // (0.0017*25)^2/8 = 2.3e-4; linear in log(rate) of rate^0.0208 over a decade,
  // (0.0208*ln 10)^2/8 = 2.9e-4; together (with eps0's small variation) below 1e-3.
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace hgmf::material
