// The pressure-transfer test on a small bed: force balance and Janssen's trend.
//
// Force balance (vertical, the bed at rest): indenter force + weight = bottom force +
// upward friction of the side walls.
//
// Janssen (1895) for a 2D slot of width D between two walls with friction mu_w and
// lateral pressure ratio K = sigma_h / sigma_v: a slice dz deep carries
//   D d(sigma_v) = -2 mu_w K sigma_v dz   (gravity is negligible against MPa loads),
// so sigma_v(z) = sigma_top exp(-2 mu_w K z / D) with z the depth below the indenter, and
// the wall pressure sigma_h = K sigma_v falls the same way.  The bottom then carries
// exp(-2 mu_w K H / D) of the indenter's load.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/scenarios/pressure_transfer.hpp"
#include "support/dem_defaults.hpp"

namespace hgmf::dem {
namespace {

TEST(PressureTransfer, ForceBalanceAndJanssenTrend) {
  PressureTransferParams params = hgmf::testing::pressure_test_params();
  params.box.width_m = 5e-3;
  params.box.bed.n_particles = 500;
  params.box.bed.n_layers = 3;
  params.loads_Pa = {5e6, 10e6};
  params.n_radial_sensors = 6;
  params.n_axial_sensors = 3;
  params.servo_max_speed_m_per_s = 0.2;
  params.max_steps_per_load = 60000;
  const PressureTransferResult result = run_pressure_transfer(params);
  ASSERT_EQ(result.stages.size(), 2U);
  const double width = params.box.width_m;
  const double mu_w = params.box.wall.friction;
  for (const LoadStage& stage : result.stages) {
    const double balance = stage.indenter_force_N_per_m + stage.bed_weight_N_per_m -
                           stage.bottom_force_N_per_m - stage.side_wall_support_N_per_m;
    std::printf(
        "load %.0f MPa: indenter %.1f, bottom %.1f, walls %.1f, weight %.3g N/m, "
        "imbalance %.3g N/m, settling ratio %.3g, %zu steps\n",
        1e-6 * stage.load_Pa, stage.indenter_force_N_per_m, stage.bottom_force_N_per_m,
        stage.side_wall_support_N_per_m, stage.bed_weight_N_per_m, balance, stage.settling_ratio,
        stage.n_steps);
    // The bed is quasi-static (settling ratio below 5e-3): the residual is the bed's
    // unbalanced force, under 1 % of the load.
    EXPECT_LT(std::abs(balance), 0.01 * stage.indenter_force_N_per_m);
    EXPECT_NEAR(stage.indenter_pressure_Pa, stage.load_Pa, 0.03 * stage.load_Pa);
    // Janssen: the walls carry part of the load, so the bottom gets less than the top.
    EXPECT_GT(stage.side_wall_support_N_per_m, 0.0);
    EXPECT_LT(stage.bottom_force_N_per_m, stage.indenter_force_N_per_m);
    // K from the measured wall pressure and the mean vertical stress, then the Janssen
    // fraction reaching the bottom.
    double wall_pressure = 0.0;
    for (const PressureSensorReading& s : result.sensors) {
      if (s.load_Pa == stage.load_Pa && s.kind == SensorKind::radial) {
        wall_pressure += s.pressure_Pa / static_cast<double>(params.n_radial_sensors);
      }
    }
    const double top = stage.indenter_force_N_per_m / width;
    const double bottom = stage.bottom_force_N_per_m / width;
    const double lateral_ratio = wall_pressure / (0.5 * (top + bottom));
    const double janssen = std::exp(-2.0 * mu_w * lateral_ratio * result.bed_height_m / width);
    std::printf("  K %.3f, bottom/top %.4f, Janssen %.4f\n", lateral_ratio, bottom / top, janssen);
    // The wall friction is not fully mobilised everywhere and K varies over the height,
    // so Janssen's fully-mobilised fraction is a lower bound (0.02 allows for K measured
    // from a few sensors) ...
    EXPECT_GT(bottom / top, janssen - 0.02);
    // ... and the walls do carry a real share: at least half of Janssen's loss.
    EXPECT_LT(bottom / top, 1.0 - 0.5 * (1.0 - janssen));
  }
  // The per-sensor wall profile of so small a bed (16 particles across, a few contacts per
  // window) is too noisy to test sensor by sensor; it is printed for inspection.
  for (const PressureSensorReading& s : result.sensors) {
    std::printf("  %s %zu at %.2f mm: %.2f MPa (load %.0f MPa)\n",
                s.kind == SensorKind::radial ? "radial" : "axial", s.sensor, 1e3 * s.position_m,
                1e-6 * s.pressure_Pa, 1e-6 * s.load_Pa);
  }
}

}  // namespace
}  // namespace hgmf::dem
