// The pressure-transfer test in the round chamber (a mirror quadrant of spheres): the force
// balance of the ring, and Janssen's decay in a cylinder.
//
// Force balance (vertical, the bed at rest), the ring's forces (the sector's times
// 2 pi / Theta): indenter + weight = floor + upward friction of the chamber wall.
//
// Janssen (1895) for a cylinder of diameter D with wall friction mu_w and lateral pressure
// ratio K = sigma_h / sigma_v: a slice dz deep of area pi D^2 / 4 meets the wall over
// pi D dz, so
//   (pi D^2 / 4) d(sigma_v) = -mu_w K sigma_v pi D dz   (gravity negligible against MPa),
// sigma_v(z) = sigma_top exp(-4 mu_w K z / D), z the depth below the indenter; the wall
// pressure K sigma_v falls the same way, and the floor carries exp(-4 mu_w K H / D) of the
// indenter's load.  (The slice's slot of width D has exp(-2 mu_w K z / D):
// test_pressure_transfer.cpp.)  K is measured from the bed itself, as the slice's test does:
// the mean wall pressure over the mean vertical stress (top + bottom) / 2.
//
// Tolerances: three standard deviations of the mean of the seeds the test runs, the
// standard deviations measured seed to seed over 8 seeds of this bed (in the test below;
// docs/dem.md, "The round pressure test").  Nothing is fitted to pass: the bed, the load
// and the friction are the default case's beads and chamber wall, the sphere stiffness the
// sphere tests' own.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/constants.hpp"
#include "dem/scenarios/sector_pressure_transfer.hpp"
#include "support/dem_defaults.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

/// A small quadrant: 600 spheres (beads 2.5 times their size, about 0.33 mm) in a cylinder
/// of 4 mm, about 1.4 diameters high; one load of 2 MPa.  Wall friction: the default case's
/// chamber wall (bed.chamber_wall_friction).
SectorPressureTransferParams small_quadrant(const std::uint64_t seed, const double wall_friction) {
  SectorPressureTransferParams params;
  params.bed.material = sphere_testing::sphere_material();
  params.bed.wall = sphere_testing::sphere_wall_material(wall_friction);
  params.bed.settings = sphere_testing::quiet_settings();
  params.bed.settings.gravity_m_per_s2 = {0.0, -9.81, 0.0};
  params.bed.settings.damping = {0.7, 0.0, 0.0, true};
  params.bed.bed = hgmf::testing::bed_generation_params();
  params.bed.bed.n_particles = 600;
  params.bed.bed.n_layers = 3;
  params.bed.bed.target_porosity = 0.36;
  params.bed.bed.seed = seed;
  params.bed.radius_m = 2e-3;
  params.bed.sector_angle_rad = 0.5 * pi;
  params.bed.axis = SectorAxis::mirror;
  params.loads_Pa = {2e6};
  params.n_radial_sensors = 6;
  params.n_axial_sensors = 4;
  params.servo_max_speed_m_per_s = 0.2;
  params.max_steps_per_load = 60000;
  return params;
}

struct JanssenReading {
  double lateral_ratio = 0.0;    ///< K, measured
  double bottom_over_top = 0.0;  ///< floor force over indenter force
  double height_over_diameter = 0.0;
  double wall_decay_per_m = 0.0;  ///< slope of ln(wall pressure) against height
};

JanssenReading run_and_read(const std::uint64_t seed, const double wall_friction) {
  const SectorPressureTransferParams params = small_quadrant(seed, wall_friction);
  const SectorPressureTransferResult result = run_sector_pressure_transfer(params);
  EXPECT_EQ(result.stages.size(), 1U);
  EXPECT_EQ(result.n_particles, 600U);
  const SectorLoadStage& stage = result.stages.front();
  const double balance =
      stage.indenter_force_N + stage.bed_weight_N - stage.bottom_force_N - stage.wall_support_N;
  const double diameter = 2.0 * params.bed.radius_m;
  const double annulus = pi * params.bed.radius_m * params.bed.radius_m;
  const double top = stage.indenter_force_N / annulus;
  const double bottom = stage.bottom_force_N / annulus;
  // K and the trend of the wall pressure: ln p = a + b h (least squares over the bands).
  double wall_pressure = 0.0;
  std::vector<double> h;
  std::vector<double> ln_p;
  for (const PressureSensorReading& s : result.sensors) {
    if (s.kind != SensorKind::radial) continue;
    wall_pressure += s.pressure_Pa / static_cast<double>(params.n_radial_sensors);
    if (s.pressure_Pa > 0.0) {
      h.push_back(s.position_m);
      ln_p.push_back(std::log(s.pressure_Pa));
    }
  }
  double mean_h = 0.0;
  double mean_ln = 0.0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    mean_h += h[k] / static_cast<double>(h.size());
    mean_ln += ln_p[k] / static_cast<double>(h.size());
  }
  double sxy = 0.0;
  double sxx = 0.0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    sxy += (h[k] - mean_h) * (ln_p[k] - mean_ln);
    sxx += (h[k] - mean_h) * (h[k] - mean_h);
  }
  JanssenReading reading;
  reading.lateral_ratio = wall_pressure / (0.5 * (top + bottom));
  reading.bottom_over_top = bottom / top;
  reading.height_over_diameter = stage.bed_height_m / diameter;
  reading.wall_decay_per_m = sxx > 0.0 ? sxy / sxx : 0.0;
  std::printf(
      "seed %llu, mu_w %.2f: indenter %.3f N (%.3f MPa), floor %.3f N, wall %.3f N, weight "
      "%.2e N, imbalance %.2e N, settling %.2e, %zu steps; H/D %.3f, K %.3f, floor/top %.4f, "
      "wall slope %.1f /m\n",
      static_cast<unsigned long long>(seed), wall_friction, stage.indenter_force_N,
      1e-6 * stage.indenter_pressure_Pa, stage.bottom_force_N, stage.wall_support_N,
      stage.bed_weight_N, balance, stage.settling_ratio, stage.n_steps,
      reading.height_over_diameter, reading.lateral_ratio, reading.bottom_over_top,
      reading.wall_decay_per_m);
  // The bed is quasi-static (settling ratio below 5e-3): the residual is its unbalanced
  // force, under 1 % of the load.
  EXPECT_LT(std::abs(balance), 0.01 * stage.indenter_force_N);
  EXPECT_NEAR(stage.indenter_pressure_Pa, params.loads_Pa.front(), 0.03 * params.loads_Pa.front());
  return reading;
}

TEST(SectorPressureTransfer, RoundJanssenDecayWithinItsScatter) {
  const double mu_w = hgmf::testing::chamber_wall_material().friction;
  constexpr std::uint64_t kSeeds[] = {1, 2};
  const double n = static_cast<double>(std::size(kSeeds));
  // Seed-to-seed standard deviations of one bed, measured over seeds 1-8 (docs/dem.md):
  // floor share minus Janssen's exp(-4 mu_w K H / D) 0.0117 (mean +0.047), the fitted
  // coefficient c of exp(-c mu_w K H / D) 0.135 (mean 3.44), the wall pressure's
  // logarithmic slope 30 /m (mean 80 /m; Janssen's 4 mu_w K / D: 104 /m).  The tolerances
  // are three standard deviations of the mean of n seeds.
  const double spread = 3.0 / std::sqrt(n);
  const double floor_tolerance = spread * 0.0117;
  const double coefficient_tolerance = spread * 0.135;
  const double slope_tolerance_per_m = spread * 30.0;
  double floor_minus_round = 0.0;
  double coefficient = 0.0;
  double wall_slope = 0.0;
  double janssen_slope = 0.0;
  for (const std::uint64_t seed : kSeeds) {
    const JanssenReading r = run_and_read(seed, mu_w);
    const double mu_k_h_over_d = mu_w * r.lateral_ratio * r.height_over_diameter;
    floor_minus_round += (r.bottom_over_top - std::exp(-4.0 * mu_k_h_over_d)) / n;
    coefficient += -std::log(r.bottom_over_top) / mu_k_h_over_d / n;
    wall_slope += r.wall_decay_per_m / n;
    janssen_slope +=
        4.0 * mu_w * r.lateral_ratio / (2.0 * small_quadrant(seed, mu_w).bed.radius_m) / n;
  }
  std::printf(
      "floor share minus Janssen's (round) %+.4f (tolerance %.4f); fitted coefficient %.3f "
      "(round 4, slot 2; tolerance %.3f); wall slope %.1f /m, Janssen %.1f /m (tolerance "
      "%.1f)\n",
      floor_minus_round, floor_tolerance, coefficient, coefficient_tolerance, wall_slope,
      janssen_slope, slope_tolerance_per_m);
  // Janssen's fully mobilised wall friction is the least the floor can carry (friction
  // short of its limit anywhere leaves the floor more); measured: +0.047, the friction is
  // not mobilised everywhere.
  EXPECT_GT(floor_minus_round, -floor_tolerance);
  // The decay is the cylinder's: the fitted coefficient is nearer the round's 4 than the
  // slot's 2 beyond its scatter, and not above Janssen's limit 4.
  EXPECT_GT(coefficient - coefficient_tolerance, 3.0);
  EXPECT_LT(coefficient, 4.0 + coefficient_tolerance);
  // The wall pressure falls from the indenter down at Janssen's rate.
  EXPECT_NEAR(wall_slope, janssen_slope, slope_tolerance_per_m);
}

}  // namespace
}  // namespace hgmf::dem
