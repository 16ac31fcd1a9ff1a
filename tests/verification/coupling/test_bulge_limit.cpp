// The frictionless fine-bed limit against the uniform pressure of `hgmf bulge` in the same
// tooling (fe::run_bulge, conical_tooling), formed to the same height (3 mm).  A bed
// without friction (between beads, on the chamber wall and on the sheet) should carry
// pressure more like a fluid as its beads get finer.  What this asserts is the part of that
// trend the small case shows robustly: the bead pressure on the sheet inside the chamber
// gets more uniform (its coefficient of variation over the sheet-wall segments falls from
// about 1.3 with 10x amplified beads, ~500 particles, to about 0.9 with 5x, ~2,000).
// What it does not show (measured and printed, not asserted): the mean pressure and the
// sheet's shape do not approach the bulge's as the bed gets finer in this 20 mm bed - the
// mean pressure is 10-35 % above the bulge pressure and rises with finer beads, the shape
// difference grows from 0.1 % to 5-9 % of H (docs/coupling.md, "what is weak").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/coupled_run.hpp"
#include "fe/scenarios/bulge.hpp"
#include "small_case.hpp"
#include "support/fe_defaults.hpp"

using namespace hgmf;
using namespace hgmf::coupling;

namespace {

constexpr double target_height_m = 3.0e-3;

/// z of a meridian (nodes sorted by r) at radius r, linear between nodes.
double z_at(const std::vector<Vec2>& nodes, const double r_m) {
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    if (nodes[k + 1].x >= r_m) {
      const double t = (r_m - nodes[k].x) / (nodes[k + 1].x - nodes[k].x);
      return nodes[k].y + t * (nodes[k + 1].y - nodes[k].y);
    }
  }
  return nodes.back().y;
}

struct CoupledResult {
  std::vector<Vec2> nodes;
  double mean_pressure_Pa;  ///< bed load on the sheet over the chamber's area
  double pressure_spread;   ///< coefficient of variation of the segment pressures
};

CoupledResult coupled_shape(const double amplification_over_source) {
  CoupledSpec spec = test_cases::small_case();
  spec.bed.bed_generation.size_amplification = 2.5 * amplification_over_source;
  spec.bed.particle.friction = 0.0;
  spec.bed.sheet_friction = 0.0;
  spec.bed.chamber_wall.friction = 0.0;
  spec.process.limits.target_forming_height_m = target_height_m;
  const RunOutcome outcome = run_coupled(spec, test_cases::test_flc(), {});
  EXPECT_EQ(outcome.record.stop_reason, "forming_height");
  CoupledResult result;
  for (const SheetRow& row : outcome.record.stages.back().sheet)
    result.nodes.push_back({row.r_m, row.z_m});
  result.mean_pressure_Pa =
      outcome.record.history.back().balance.bed_on_sheet_N / (3.141592653589793 * 0.045 * 0.045);
  double sum = 0.0, sum2 = 0.0;
  const auto& points = outcome.record.stages.back().pressure;
  for (const auto& p : points) {
    sum += p.pressure_Pa;
    sum2 += p.pressure_Pa * p.pressure_Pa;
  }
  const double mean = sum / static_cast<double>(points.size());
  result.pressure_spread =
      std::sqrt(std::max(0.0, sum2 / static_cast<double>(points.size()) - mean * mean)) / mean;
  std::printf("amplification %.1f: %zu particles, H = %.3f mm, mean p %.3f MPa, spread %.3f\n",
              2.5 * amplification_over_source, outcome.n_particles,
              outcome.record.history.back().forming_height_m * 1e3, result.mean_pressure_Pa * 1e-6,
              result.pressure_spread);
  return result;
}

}  // namespace

TEST(BulgeLimit, FrictionlessFinerBedIsCloserToUniformPressure) {
  fe::BulgeParameters bulge = hgmf::testing::bulge_params();
  bulge.setup = fe::BulgeSetup::conical_tooling;
  bulge.element_size_m = 62.5e-3 / 50.0;
  bulge.n_thickness_points = 5;
  bulge.max_pole_height_m = target_height_m;
  const fe::BulgeResult fluid = fe::run_bulge(bulge);
  std::vector<Vec2> fluid_nodes;
  for (std::size_t e = 0; e < fluid.sheet.size(); ++e) {
    fluid_nodes.push_back({fluid.sheet[e].r_m, fluid.sheet[e].z_m});
  }
  const auto rms_difference = [&](const std::vector<Vec2>& nodes) {
    // Both shapes shifted to their lowest point, compared inside the die opening.
    const double low_a = z_at(nodes, 0.0);
    const double low_b = z_at(fluid_nodes, 0.0);
    double sum = 0.0;
    constexpr int n = 40;
    for (int k = 0; k < n; ++k) {
      const double r = 0.040 * (k + 0.5) / n;
      const double d = (z_at(nodes, r) - low_a) - (z_at(fluid_nodes, r) - low_b);
      sum += d * d;
    }
    return std::sqrt(sum / n) / target_height_m;
  };
  std::printf("bulge: p = %.3f MPa at pole height %.3f mm\n",
              fluid.history.back().pressure_Pa * 1e-6, fluid.history.back().pole_height_m * 1e3);
  const CoupledResult coarse_run = coupled_shape(4.0);
  const CoupledResult fine_run = coupled_shape(2.0);
  const double coarse = rms_difference(coarse_run.nodes);
  const double fine = rms_difference(fine_run.nodes);
  std::printf("RMS shape difference over H: coarse %.4f, fine %.4f\n", coarse, fine);
  EXPECT_LT(fine_run.pressure_spread, coarse_run.pressure_spread);
}
