// The stable-step estimate dt = 2 / omega_max, omega_max^2 = c^2 (4/L^2 + 1/r_o^2)
// (shell_kinematics.hpp), should be close to the true limit: central differences are
// stable for omega_max dt <= 2 (Belytschko, Liu & Moran, chapter 6).  The estimate bounds
// the membrane modes; the coupling with transverse shear and bending lifts the true
// highest frequency a few per cent above it on some meshes (at exactly the estimate a
// 15-element annulus diverges), which is why the solver uses 0.8 of it by default.  So:
// free vibration at 0.9 of the estimate must stay bounded, and a step 20 % longer than
// the estimate must blow up (the estimate is not needlessly small).  Free, undamped vibration after
// an impulse: without instability the kinetic energy only trades with the strain energy (bounded by
// a small factor of its value after the impulse); with it, it grows exponentially.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../../unit/fe/fe_test_materials.hpp"
#include "fe/sheet_solver.hpp"
#include "support/fe_defaults.hpp"

namespace hgmf::fe {
namespace {

double kinetic_growth(const double thickness_m, const double step_multiple) {
  SheetSolverSettings settings = hgmf::testing::sheet_solver_settings();
  settings.initial_thickness_m = thickness_m;
  settings.stable_step_safety = 1.0;  // the estimate itself
  settings.temperature_C = 20.0;
  // An annulus of 1 mm elements (no axis node: every freedom free).
  SheetSolver solver(flat_sheet_mesh(0.020, 15, 0.0, 0.005), testing::elastic_isotropic_material(),
                     settings);
  const double dt_s = step_multiple * solver.stable_time_step_s();
  // An impulse that excites all modes: irregular nodal forces and moments for 5 steps.
  for (int node = 0; node < solver.n_nodes(); ++node) {
    solver.set_nodal_force(node, {10.0 * std::sin(7.0 * node), 10.0 * std::cos(3.0 * node)},
                           1e-3 * std::sin(5.0 * node));
  }
  for (int step = 0; step < 5; ++step) solver.step(dt_s);
  solver.clear_nodal_forces();
  const double kinetic_after_impulse_J = solver.energy().kinetic_J;
  double largest_J = 0.0;
  for (int step = 0; step < 20000; ++step) {
    solver.step(dt_s);
    largest_J = std::max(largest_J, solver.energy().kinetic_J);
    if (!(largest_J < 1e6 * kinetic_after_impulse_J)) break;  // diverged (or not finite)
  }
  return largest_J / kinetic_after_impulse_J;
}

TEST(StableStep, FreeVibrationAtNinetyPercentOfTheEstimateStaysBounded) {
  // Bounded: the kinetic energy never exceeds a few times its post-impulse value (the
  // rest of the impulse's energy is strain energy that comes back); 10 is generous.
  EXPECT_LT(kinetic_growth(1.0e-3, 0.9), 10.0);
  EXPECT_LT(kinetic_growth(0.1e-3, 0.9), 10.0);  // thin: rotary inertia scaling at work
}

TEST(StableStep, TwentyPercentLongerStepDiverges) {
  EXPECT_GT(kinetic_growth(1.0e-3, 1.2), 1e3);
  EXPECT_GT(kinetic_growth(0.1e-3, 1.2), 1e3);
}

}  // namespace
}  // namespace hgmf::fe
