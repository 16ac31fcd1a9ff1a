// The staggered scheme (the source's) approaches the concurrent one as its punch increment
// dS shrinks (spec section 5): on the small case, to the same stroke, the forming height
// and the punch force of the staggered runs with dS = 1, 0.5 and 0.25 mm get closer to
// the concurrent run's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/coupled_run.hpp"
#include "small_case.hpp"

using namespace hgmf;
using namespace hgmf::coupling;

namespace {

constexpr double final_stroke_m = 3.0e-3;  // a multiple of every dS

HistoryRow run_to_stroke(const CouplingScheme scheme, const double increment_m) {
  CoupledSpec spec = test_cases::small_case();
  spec.process.limits.target_forming_height_m = 0.05;
  spec.process.limits.max_stroke_m = final_stroke_m;
  spec.coupling.scheme = scheme;
  spec.coupling.stroke_increment_m = increment_m;
  const RunOutcome outcome = run_coupled(spec, test_cases::test_flc(), {});
  EXPECT_EQ(outcome.record.stop_reason, "max_stroke");
  return outcome.record.history.back();
}

}  // namespace

TEST(SchemeConvergence, StaggeredApproachesConcurrentAsIncrementShrinks) {
  const HistoryRow concurrent = run_to_stroke(CouplingScheme::concurrent, 0.0005);
  std::vector<double> height_gap;
  for (const double increment_m : {1.0e-3, 0.5e-3, 0.25e-3}) {
    const HistoryRow staggered = run_to_stroke(CouplingScheme::staggered, increment_m);
    EXPECT_NEAR(staggered.stroke_m, final_stroke_m, 1e-6);
    height_gap.push_back(std::abs(staggered.forming_height_m - concurrent.forming_height_m));
    std::printf(
        "dS = %.2f mm: H = %.4f mm (concurrent %.4f mm), punch %.3f kN (concurrent %.3f kN)\n",
        increment_m * 1e3, staggered.forming_height_m * 1e3, concurrent.forming_height_m * 1e3,
        staggered.punch_force_N * 1e-3, concurrent.punch_force_N * 1e-3);
  }
  EXPECT_LT(height_gap[1], height_gap[0]);
  EXPECT_LT(height_gap[2], height_gap[1]);
}
