// The coupled run on the small case (small_case.hpp): stop rules, force balance, resume
// after an interruption, outputs of a stage.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/coupled_run.hpp"
#include "small_case.hpp"

using namespace hgmf;
using namespace hgmf::coupling;

namespace {

const RunOutcome& baseline() {
  static const RunOutcome outcome =
      run_coupled(test_cases::small_case(), test_cases::test_flc(), {});
  return outcome;
}

}  // namespace

TEST(CoupledRun, StopsAtTheTargetFormingHeight) {
  const RunOutcome& outcome = baseline();
  EXPECT_EQ(outcome.status, RunStatus::finished);
  EXPECT_EQ(outcome.record.stop_reason, "forming_height");
  const HistoryRow& last = outcome.record.history.back();
  // The check runs at every record point (0.25 mm of stroke): the run stops at the first
  // one at or past the target, so the row before it is still short of it.
  ASSERT_GE(outcome.record.history.size(), 2U);
  EXPECT_GE(last.forming_height_m, 2.0e-3);
  EXPECT_LT(outcome.record.history[outcome.record.history.size() - 2].forming_height_m, 2.0e-3);
  EXPECT_GT(outcome.n_particles, 1000U);
  EXPECT_EQ(outcome.n_elements, 50);
  // The stroke grows, the flange draws in (ratio below 1) and the punch carries load.
  EXPECT_LT(last.flange_diameter_ratio, 1.0);
  EXPECT_GT(outcome.record.punch_force_max_N, 0.0);
  EXPECT_FALSE(outcome.record.stages.empty());
  EXPECT_EQ(outcome.record.stages.back().sheet.size(), 50U);
}

// The sheet's axial balance in ring loads: the bed's load on the sheet against the die's
// and the holder's reactions.  What is left is the sheet's inertia and damping (its
// kinetic energy stays a few % of its internal energy) and the bed's step-to-step noise,
// averaged over the 0.25 mm record interval; 10 % of the punch force bounds it over the
// last millimetre, where the sheet carries load.
TEST(CoupledRun, SheetForceBalance) {
  const auto& history = baseline().record.history;
  int checked = 0;
  for (const HistoryRow& row : history) {
    if (row.stroke_m < history.back().stroke_m - 1.0e-3) continue;
    EXPECT_LT(std::abs(row.balance.sheet_error()), 0.10) << "stroke " << row.stroke_m;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

// The bed's balance in the planar slice (per metre of depth): punch = sheet + chamber +
// what the bed itself carries (its local damping and inertia).  It closes to rounding when
// every wall's force reaches the balance (none is lost between DEM and coupling): 1e-9 of
// the punch force.  The bed's own share is the quasi-static measure; the PFC local
// damping (0.7) opposes the motion of every particle of a bed flowing steadily down, so it
// takes a share that falls with the punch speed (docs/coupling.md) - here, at 0.25 m/s
// with a bed of 2,000 coarse particles, below 70 % of the punch force once the punch
// carries load (the default case: about 20 %).
TEST(CoupledRun, BedSliceBalance) {
  const auto& history = baseline().record.history;
  for (const HistoryRow& row : history) {
    if (row.stroke_m < history.back().stroke_m - 1.0e-3) continue;
    EXPECT_NEAR(row.balance.slice_closure_error(), 0.0, 1e-9) << "stroke " << row.stroke_m;
    EXPECT_GT(row.balance.slice_error(), 0.0) << "stroke " << row.stroke_m;
    EXPECT_LT(row.balance.slice_error(), 0.7) << "stroke " << row.stroke_m;
  }
}

TEST(CoupledRun, StopsAtMaxStroke) {
  CoupledSpec spec = test_cases::small_case();
  spec.process.limits.max_stroke_m = 1.0e-3;
  const RunOutcome outcome = run_coupled(spec, test_cases::test_flc(), {});
  EXPECT_EQ(outcome.record.stop_reason, "max_stroke");
  EXPECT_NEAR(outcome.record.history.back().stroke_m, 1.0e-3, 1e-6);
}

TEST(CoupledRun, StopsAtMaxPunchForceAndAtFracture) {
  {
    CoupledSpec spec = test_cases::small_case();
    spec.process.limits.max_punch_force_N = 500.0;
    const RunOutcome outcome = run_coupled(spec, test_cases::test_flc(), {});
    EXPECT_EQ(outcome.record.stop_reason, "max_punch_force");
    EXPECT_GE(outcome.record.history.back().punch_force_N, 500.0);
    EXPECT_LT(outcome.record.history.back().forming_height_m, 2.0e-3);
  }
  {
    // An FLC so low (major 1e-4 at plane strain) that the first stretched element
    // crosses it.
    std::vector<flc::StrainPoint> points(3);
    points[0] = {-1e-4, 2e-4};
    points[1] = {0.0, 1e-4};
    points[2] = {1e-4, 1.5e-4};
    const flc::FormingLimitCurve low(250.0, points);
    const CoupledSpec spec = test_cases::small_case();
    const RunOutcome outcome = run_coupled(spec, low, {});
    EXPECT_EQ(outcome.record.stop_reason, "fracture");
    EXPECT_TRUE(outcome.record.fracture.predicted);
    EXPECT_FALSE(outcome.record.fracture.zone.empty());
    EXPECT_GT(outcome.record.fracture.initial_radius_m, 0.0);
    EXPECT_LT(outcome.record.fracture.forming_height_m, 2.0e-3);
  }
}

// Interrupted at the fourth record point, resumed from the checkpoint it wrote: the same
// history, bit for bit, as the uninterrupted baseline.
TEST(CoupledRun, ResumeGivesTheSameResult) {
  const CoupledSpec spec = test_cases::small_case();
  std::string checkpoint;
  int records = 0;
  RunCallbacks callbacks;
  callbacks.on_record = [&](const RunRecord&) { ++records; };
  callbacks.interrupt_requested = [&]() { return records >= 4; };
  callbacks.on_checkpoint = [&](const std::string& bytes) { checkpoint = bytes; };
  const RunOutcome first = run_coupled(spec, test_cases::test_flc(), callbacks);
  ASSERT_EQ(first.status, RunStatus::interrupted);
  ASSERT_FALSE(checkpoint.empty());
  EXPECT_EQ(first.record.history.size(), 4U);

  const RunOutcome resumed = run_coupled(spec, test_cases::test_flc(), {}, checkpoint);
  const RunOutcome& whole = baseline();
  ASSERT_EQ(resumed.status, RunStatus::finished);
  ASSERT_EQ(resumed.record.history.size(), whole.record.history.size());
  for (std::size_t k = 0; k < whole.record.history.size(); ++k) {
    EXPECT_EQ(resumed.record.history[k].stroke_m, whole.record.history[k].stroke_m) << k;
    EXPECT_EQ(resumed.record.history[k].forming_height_m, whole.record.history[k].forming_height_m)
        << k;
    EXPECT_EQ(resumed.record.history[k].punch_force_N, whole.record.history[k].punch_force_N) << k;
  }
  EXPECT_EQ(resumed.record.stop_reason, whole.record.stop_reason);
  EXPECT_EQ(resumed.record.stages.size(), whole.record.stages.size());
}

TEST(CoupledRun, CheckpointOfAnotherCaseIsRefused) {
  // The identity is the caller's (io hashes the whole resolved case); the run stores it in
  // every checkpoint and refuses one whose fingerprint differs from the one it is given.
  CoupledSpec spec = test_cases::small_case();
  spec.process.limits.max_stroke_m = 0.25e-3;
  const CheckpointIdentity identity{0x1234, "case A"};
  std::string checkpoint;
  RunCallbacks callbacks;
  callbacks.interrupt_requested = []() { return true; };
  callbacks.on_checkpoint = [&](const std::string& bytes) { checkpoint = bytes; };
  const RunOutcome stopped = run_coupled(spec, test_cases::test_flc(), callbacks, {}, identity);
  ASSERT_EQ(stopped.status, RunStatus::interrupted);
  ASSERT_FALSE(checkpoint.empty());
  EXPECT_EQ(read_checkpoint_identity(checkpoint).description, "case A");
  EXPECT_THROW((void)run_coupled(spec, test_cases::test_flc(), {}, checkpoint,
                                 CheckpointIdentity{0x5678, "case B"}),
               InputError);
  EXPECT_THROW((void)parse_checkpoint(checkpoint.substr(0, checkpoint.size() / 2)), InputError);
}
