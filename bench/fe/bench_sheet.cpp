// Speed of the sheet solver: element-integration-point updates per second for the
// 250-element blank of the default conical part (D0 = 125 mm, t0 = 1 mm, 7 Simpson points,
// AA7075 at 250 degC), in the die under the blank holder, pressed by a pressure that has
// made it plastic.  One step = external loads, contact with both tools, the central-
// difference update and 250 x 7 Hill-48 updates.  Prints figures; asserts nothing.
//
//   build/bench/bench_sheet [--steps N]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "fe/conical_tooling.hpp"
#include "fe/sheet_solver.hpp"

namespace {

using hgmf::fe::SheetSolver;

double seconds_for(SheetSolver& solver, const long n_steps, const double dt_s) {
  const auto start = std::chrono::steady_clock::now();
  for (long step = 0; step < n_steps; ++step) solver.step(dt_s);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  long n_steps = 20000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--steps") == 0) n_steps = std::atol(argv[i + 1]);
  }
  const hgmf::fe::ConicalToolingParameters tooling;
  const int n_elements = 250;
  hgmf::fe::SheetSolverSettings settings;
  settings.time_scale = 1e4;  // the flow law sees press-like strain rates
  settings.damping_per_s = 2e4;
  SheetSolver solver(hgmf::fe::flat_sheet_mesh(0.5 * tooling.blank_diameter_m, n_elements,
                                               0.5 * tooling.sheet_thickness_m),
                     hgmf::material::SheetMaterial{}, settings);
  solver.add_tool({hgmf::fe::die_profile(tooling), tooling.friction_coefficient});
  solver.add_tool({hgmf::fe::holder_profile(tooling), tooling.friction_coefficient});
  std::vector<double> pressures(static_cast<std::size_t>(n_elements), 0.0);
  for (std::size_t e = 0; e < pressures.size(); ++e) {
    const double r_mid = 0.5 * (solver.node_position_m(static_cast<int>(e)).x +
                                solver.node_position_m(static_cast<int>(e) + 1).x);
    pressures[e] = r_mid < tooling.holder_inner_radius_m ? 8e6 : 0.0;
  }
  const double dt_s = solver.stable_time_step_s();

  // Elastic phase: the first steps under a small pressure.
  std::vector<double> small(pressures);
  for (auto& p : small) p *= 0.01;
  solver.set_element_pressures(small);
  const long elastic_steps = n_steps / 4;
  const double elastic_s = seconds_for(solver, elastic_steps, dt_s);

  // Plastic phase: full pressure; warm up until the free span yields, then time it.
  solver.set_element_pressures(pressures);
  (void)seconds_for(solver, n_steps / 2, dt_s);
  const double plastic_s = seconds_for(solver, n_steps, dt_s);
  int n_plastic = 0;
  for (const auto& element : solver.element_results()) n_plastic += element.eq_plastic_strain > 0.0;

  const double points = static_cast<double>(n_elements) * solver.n_thickness_points();
  std::printf("sheet: %d elements x %d points, dt = %.3g s, %d elements plastic at the end\n",
              n_elements, solver.n_thickness_points(), dt_s, n_plastic);
  std::printf("elastic_steps_per_s %.0f\n", static_cast<double>(elastic_steps) / elastic_s);
  std::printf("elastic_point_updates_per_s %.4g\n",
              points * static_cast<double>(elastic_steps) / elastic_s);
  std::printf("steps_per_s %.0f\n", static_cast<double>(n_steps) / plastic_s);
  std::printf("point_updates_per_s %.4g\n", points * static_cast<double>(n_steps) / plastic_s);
  return 0;
}
