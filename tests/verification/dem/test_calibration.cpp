// Calibration recovers a known kn from a synthetic curve: the "measured" curve is our own
// simulation with kn* = 2.5e8 N/m^2 on the same seeded bed, so the rms error is zero at
// kn* and grows away from it; starting from a guess three times too small, the
// golden-section search must find kn* to the resolution its interval allows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/scenarios/calibration.hpp"
#include "support/dem_defaults.hpp"

namespace hgmf::dem {
namespace {

TEST(Calibration, RecoversKnownNormalStiffness) {
  CalibrationParams params = hgmf::testing::calibration_params();
  params.compression.box.width_m = 4e-3;
  params.compression.box.bed.n_particles = 150;
  params.compression.box.bed.n_layers = 2;
  params.compression.indenter_speed_m_per_s = 0.2;
  params.compression.n_points = 8;
  params.compression.max_axial_strain = 0.015;
  const double true_kn = 2.5e8;
  // The synthetic curve: the same bed (generated with the guess, as calibration does),
  // compressed with the true stiffness.
  Material guess = params.compression.box.material;
  guess.normal_stiffness_N_per_m2 = true_kn / 3.0;
  guess.shear_stiffness_N_per_m2 = 0.4 * guess.normal_stiffness_N_per_m2;
  params.compression.box.material = guess;
  BoxBed truth = make_box_bed(params.compression.box);
  Material true_material = guess;
  true_material.normal_stiffness_N_per_m2 = true_kn;
  true_material.shear_stiffness_N_per_m2 = 0.4 * true_kn;
  truth.system.set_material(truth.material, true_material);
  truth.system.set_time_step(
      truth.system.recommended_time_step_s(params.compression.box.dem.time_step_safety));
  double height = 0.0;
  const std::vector<CurvePoint> synthetic =
      compress_bed(std::move(truth), params.compression, height);
  std::vector<MeasuredPoint> measured;
  for (std::size_t k = 4; k < synthetic.size(); ++k) {
    measured.push_back({synthetic[k].axial_strain, synthetic[k].axial_stress_Pa});
  }
  params.fit_shear_stiffness = false;  // ks/kn held at the guess's (= the true) ratio
  params.normal_stiffness_min_N_per_m2 = 5e7;
  params.normal_stiffness_max_N_per_m2 = 1e9;
  params.n_search_steps = 12;
  params.n_rounds = 1;
  const CalibrationResult result = calibrate_stiffness(params, measured);
  std::printf("fitted kn %.4g (true %.4g), rms %.3g Pa (%.3g of the stress), %zu runs\n",
              result.normal_stiffness_N_per_m2, true_kn, result.rms_error_Pa,
              result.relative_rms_error, result.n_simulations);
  // 12 golden steps shrink the log-interval ln(20) = 3.0 to 3.0 * 0.618^12 = 0.0095:
  // kn within 1 % if the error were smooth; the time step changes with kn, so the
  // curves carry a little noise; 5 % covers it.
  EXPECT_NEAR(result.normal_stiffness_N_per_m2, true_kn, 0.05 * true_kn);
  EXPECT_LT(result.relative_rms_error, 0.05);
}

TEST(Calibration, InterpolatesCurve) {
  const std::vector<CurvePoint> curve{{0.0, 0.0, 0.2}, {0.01, 1e6, 0.19}, {0.02, 3e6, 0.18}};
  EXPECT_DOUBLE_EQ(stress_at_strain(curve, 0.015), 2e6);
  EXPECT_DOUBLE_EQ(stress_at_strain(curve, 0.03), 3e6);
}

TEST(Calibration, GoldenSectionFindsParabolaMinimum) {
  const double best =
      golden_section_minimum([](const double x) { return (x - 1.3) * (x - 1.3); }, 0.0, 4.0, 40);
  EXPECT_NEAR(best, 1.3, 1e-6);
}

}  // namespace
}  // namespace hgmf::dem
