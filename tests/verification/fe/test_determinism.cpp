// The element loop runs on several threads (OpenMP); each element writes only its own
// slots and the nodal gather runs in a fixed order, so the state after any number of steps
// must be bit-for-bit the same for 1 and 2 threads (style R6, Box2D's determinism test).
#include <gtest/gtest.h>

#include <vector>

#include "../../unit/fe/fe_test_materials.hpp"
#include "fe/conical_tooling.hpp"
#include "fe/sheet_solver.hpp"
#include "support/fe_defaults.hpp"

namespace hgmf::fe {
namespace {

SheetState run_with_threads(const int n_threads) {
  const ConicalToolingParameters tooling = hgmf::testing::tooling();
  SheetSolverSettings settings = hgmf::testing::sheet_solver_settings();
  settings.n_threads = n_threads;
  settings.time_scale = 1e4;
  SheetSolver solver(flat_sheet_mesh(0.5 * tooling.blank_diameter_m, 40, 0.5e-3),
                     testing::plastic_material(0.7), settings);
  solver.add_tool({die_profile(tooling), tooling.friction_coefficient});
  solver.add_tool({holder_profile(tooling), tooling.friction_coefficient});
  solver.set_uniform_pressure(20e6);
  const double dt_s = solver.stable_time_step_s();
  for (int step = 0; step < 100; ++step) solver.step(dt_s);
  return solver.state();
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalStates) {
  const SheetState one = run_with_threads(1);
  const SheetState two = run_with_threads(2);
  EXPECT_EQ(one.r_m, two.r_m);
  EXPECT_EQ(one.z_m, two.z_m);
  EXPECT_EQ(one.thickness_m, two.thickness_m);
  EXPECT_EQ(one.eq_plastic_strain, two.eq_plastic_strain);
  EXPECT_EQ(one.energy.internal_J, two.energy.internal_J);
  // The run did something: the sheet yielded.
  double largest = 0.0;
  for (const double strain : one.eq_plastic_strain) largest = std::max(largest, strain);
  EXPECT_GT(largest, 1e-3);
}

}  // namespace
}  // namespace hgmf::fe

namespace hgmf::fe {
namespace {

// A checkpoint is the plain SheetState: restoring it into a solver built from the same
// model and stepping on must reproduce the uninterrupted run exactly.
TEST(Checkpoint, RestoredStateContinuesIdentically) {
  const ConicalToolingParameters tooling = hgmf::testing::tooling();
  const material::SheetMaterial sheet = testing::plastic_material(0.7);
  const auto make_solver = [&] {
    SheetSolverSettings settings = hgmf::testing::sheet_solver_settings();
    settings.time_scale = 1e4;
    SheetSolver solver(flat_sheet_mesh(0.5 * tooling.blank_diameter_m, 30, 0.5e-3), sheet,
                       settings);
    solver.add_tool({die_profile(tooling), tooling.friction_coefficient});
    solver.add_tool({holder_profile(tooling), tooling.friction_coefficient});
    solver.set_uniform_pressure(20e6);
    return solver;
  };
  SheetSolver uninterrupted = make_solver();
  const double dt_s = uninterrupted.stable_time_step_s();
  for (int step = 0; step < 150; ++step) uninterrupted.step(dt_s);
  const SheetState checkpoint = uninterrupted.state();
  for (int step = 0; step < 150; ++step) uninterrupted.step(dt_s);

  SheetSolver resumed = make_solver();
  resumed.restore(checkpoint);
  for (int step = 0; step < 150; ++step) resumed.step(dt_s);
  EXPECT_EQ(resumed.state().z_m, uninterrupted.state().z_m);
  EXPECT_EQ(resumed.state().stress_hoop_Pa, uninterrupted.state().stress_hoop_Pa);
  EXPECT_EQ(resumed.state().friction_force_N, uninterrupted.state().friction_force_N);
  EXPECT_EQ(resumed.energy().friction_J, uninterrupted.energy().friction_J);
}

}  // namespace
}  // namespace hgmf::fe
