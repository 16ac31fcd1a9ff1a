// Speed of the sheet solver: element-integration-point updates per second for the
// 250-element blank of the default conical part (D0 = 125 mm, t0 = 1 mm, 0.25 mm elements,
// 7 Simpson points, AA7075 at 250 degC) in the die under the blank holder.  Two phases are
// timed: an elastic start under a small pressure, and a forming phase in which the pressure
// ramps up and pushes the free span into the die (the share of points that yield per step
// is printed).  One step = external loads, contact with both tools, the central-difference
// update and 250 x 7 material updates (the default yield function, or --yield hill48 |
// hosford | yld2000).  Prints figures; asserts nothing.
//
//   build/bench/bench_sheet [--steps N] [--threads T] [--yield NAME]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "fe/conical_tooling.hpp"
#include "fe/sheet_solver.hpp"
#include "support/fe_defaults.hpp"
#include "support/material_defaults.hpp"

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
  int n_threads = 1;
  hgmf::material::SheetMaterial material = hgmf::testing::sheet_material();
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--steps") == 0) n_steps = std::atol(argv[i + 1]);
    if (std::strcmp(argv[i], "--threads") == 0) n_threads = std::atoi(argv[i + 1]);
    for (const auto kind :
         {hgmf::material::YieldFunctionKind::hill48, hgmf::material::YieldFunctionKind::hosford,
          hgmf::material::YieldFunctionKind::yld2000}) {
      if (std::strcmp(argv[i], "--yield") == 0 &&
          std::strcmp(argv[i + 1], hgmf::material::yield_function_name(kind)) == 0) {
        material.yield.kind = kind;
      }
    }
  }
  const hgmf::fe::ConicalToolingParameters tooling = hgmf::testing::tooling();
  const int n_elements = 250;
  hgmf::fe::SheetSolverSettings settings = hgmf::testing::sheet_solver_settings();
  settings.time_scale = 1e4;  // the flow law sees press-like strain rates
  settings.damping_per_s = 2e4;
  settings.n_threads = n_threads;
  SheetSolver solver(hgmf::fe::flat_sheet_mesh(0.5 * tooling.blank_diameter_m, n_elements,
                                               0.5 * tooling.sheet_thickness_m),
                     material, settings);
  solver.add_tool({hgmf::fe::die_profile(tooling), tooling.friction_coefficient});
  solver.add_tool({hgmf::fe::holder_profile(tooling), tooling.friction_coefficient});
  std::vector<double> pressures(static_cast<std::size_t>(n_elements), 0.0);
  for (std::size_t e = 0; e < pressures.size(); ++e) {
    const double r_mid = 0.5 * (solver.node_position_m(static_cast<int>(e)).x +
                                solver.node_position_m(static_cast<int>(e) + 1).x);
    pressures[e] = r_mid < tooling.holder_inner_radius_m ? 8e6 : 0.0;
  }
  const double dt_s = solver.stable_time_step_s();
  const double points = static_cast<double>(n_elements) * solver.n_thickness_points();

  // Elastic phase: the first steps under a small pressure.
  std::vector<double> small(pressures);
  for (auto& p : small) p *= 0.01;
  solver.set_element_pressures(small);
  const long elastic_steps = n_steps / 4;
  const double elastic_s = seconds_for(solver, elastic_steps, dt_s);

  // Forming phase: the pressure ramps up from zero over the timed steps, so the free span
  // keeps yielding as it is pushed into the die; sample how many points yield per step.
  double forming_s = 0.0;
  long n_yielding = 0, n_sampled_steps = 0;
  std::vector<double> strain_before;
  std::vector<double> ramped(pressures.size());
  const long chunk = 100;
  for (long done = 0; done < n_steps; done += chunk) {
    const double fraction = static_cast<double>(done) / static_cast<double>(n_steps);
    for (std::size_t e = 0; e < ramped.size(); ++e) ramped[e] = 1.5 * fraction * pressures[e];
    solver.set_element_pressures(ramped);
    forming_s += seconds_for(solver, chunk - 1, dt_s);
    strain_before = solver.state().eq_plastic_strain;
    forming_s += seconds_for(solver, 1, dt_s);
    for (std::size_t k = 0; k < strain_before.size(); ++k) {
      n_yielding += solver.state().eq_plastic_strain[k] > strain_before[k] ? 1 : 0;
    }
    ++n_sampled_steps;
  }
  const double plastic_s = forming_s;
  std::printf(
      "sheet: %d elements x %d points, %d thread(s), %s, dt = %.3g s; forming phase: "
      "%.0f %% of the points yield per step, pole %.2f mm down\n",
      n_elements, solver.n_thickness_points(), n_threads,
      hgmf::material::yield_function_name(material.yield.kind), dt_s,
      100.0 * static_cast<double>(n_yielding) / (static_cast<double>(n_sampled_steps) * points),
      -1e3 * (solver.node_position_m(0).y - 0.5 * tooling.sheet_thickness_m));
  std::printf("elastic_steps_per_s %.0f\n", static_cast<double>(elastic_steps) / elastic_s);
  std::printf("elastic_point_updates_per_s %.4g\n",
              points * static_cast<double>(elastic_steps) / elastic_s);
  std::printf("forming_steps_per_s %.0f\n", static_cast<double>(n_steps) / plastic_s);
  std::printf("point_updates_per_s %.4g\n", points * static_cast<double>(n_steps) / plastic_s);
  return 0;
}
