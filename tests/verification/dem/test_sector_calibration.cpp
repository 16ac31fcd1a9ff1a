// Calibration in the round recovers a known sphere kn from a synthetic curve, as the
// slice's test does: the "measured" curve is our own compression of a quadrant of spheres
// with kn* = 1e5 N/m on the bed the calibration generates (with the guess), so the rms
// error is zero at kn* and grows away from it; from a guess three times too small the
// golden-section search must find kn* to the resolution of its interval.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "core/constants.hpp"
#include "dem/scenarios/sector_compression.hpp"
#include "support/dem_defaults.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

TEST(SectorCalibration, RecoversKnownSphereNormalStiffness) {
  const double true_kn = 1e5;
  SectorCompressionParams params;
  params.bed.material = sphere_testing::sphere_material();
  params.bed.material.normal_stiffness_N_per_m = true_kn / 3.0;
  params.bed.material.shear_stiffness_N_per_m = 0.4 * true_kn / 3.0;
  params.bed.wall = sphere_testing::sphere_wall_material(0.15);
  params.bed.settings = sphere_testing::quiet_settings();
  params.bed.settings.gravity_m_per_s2 = {0.0, -9.81, 0.0};
  params.bed.settings.damping = {0.7, 0.0, 0.0, true};
  params.bed.bed = hgmf::testing::bed_generation_params();
  params.bed.bed.n_particles = 200;
  params.bed.bed.n_layers = 2;
  params.bed.bed.target_porosity = 0.36;
  params.bed.radius_m = 2.2e-3;
  params.bed.sector_angle_rad = 0.5 * pi;
  params.bed.axis = SectorAxis::mirror;
  params.indenter_speed_m_per_s = 0.02;
  params.max_axial_strain = 0.015;
  params.max_axial_stress_Pa = 1e12;
  params.n_points = 8;
  // The synthetic curve: the calibration's bed compressed with the true stiffness.
  SectorBed truth = make_sector_bed(params.bed);
  SphereMaterial true_material = params.bed.material;
  true_material.normal_stiffness_N_per_m = true_kn;
  true_material.shear_stiffness_N_per_m = 0.4 * true_kn;
  truth.system.set_material(truth.material, true_material);
  truth.system.set_time_step(
      truth.system.recommended_time_step_s(params.bed.settings.time_step_safety));
  double height = 0.0;
  const std::vector<CurvePoint> synthetic = compress_sector_bed(std::move(truth), params, height);
  std::vector<MeasuredPoint> measured;
  for (std::size_t k = 4; k < synthetic.size(); ++k) {
    measured.push_back({synthetic[k].axial_strain, synthetic[k].axial_stress_Pa});
  }
  // ks/kn held at the guess's (= the true) ratio; 12 golden steps shrink ln(20) = 3.0 to
  // 3.0 x 0.618^12 = 0.0095: kn within 1 % for a smooth error; the time step changes with
  // kn, so the curves carry a little noise: 5 %, as for the slice.
  const StiffnessSearch search{true_kn / 4.0, 5.0 * true_kn, false, 0.1, 1.0, 12, 1};
  const CalibrationResult result = calibrate_sector_stiffness(params, search, measured);
  std::printf("fitted kn %.4g N/m (true %.4g), rms %.3g Pa (%.3g of the stress), %zu runs\n",
              result.normal_stiffness_N_per_m2, true_kn, result.rms_error_Pa,
              result.relative_rms_error, result.n_simulations);
  EXPECT_NEAR(result.normal_stiffness_N_per_m2, true_kn, 0.05 * true_kn);
  EXPECT_LT(result.relative_rms_error, 0.05);
}

}  // namespace
}  // namespace hgmf::dem
