// Contact of the sheet with rigid tools: Coulomb friction on a sliding tube, and the force
// balance of a sheet pressed into the conical die under the blank holder.
//
// Sliding tube.  A cylindrical tube of radius R (meridian parallel to the axis) is pressed
// by an internal pressure p against a rigid cylindrical wall touching its outer face, and
// pulled along the axis by nodal forces proportional to each node's mass, F_i = beta m_i.
// Every node then sees the same normal force per unit mass, p A_i / m_i = p / (rho t), so
// the tube moves as a rigid body without straining.  Coulomb's law gives
//   beta <= mu p / (rho t):  it sticks (only the stick spring's elastic creep);
//   beta >  mu p / (rho t):  it slides with acceleration a = beta - mu p / (rho t),
// so after a time T its displacement is a T^2 / 2 and the friction work is
// -mu (p 2 pi R H) (a T^2 / 2).
//
// Force balance.  Under a fixed pressure, at static equilibrium the axial resultant of the
// pressure on the sheet equals the axial forces on the die and the holder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../../unit/fe/fe_test_materials.hpp"
#include "core/constants.hpp"
#include "fe/conical_tooling.hpp"
#include "fe/sheet_solver.hpp"
#include "support/fe_defaults.hpp"

namespace hgmf::fe {
namespace {

constexpr double tube_radius_m = 0.050;
constexpr double tube_length_m = 0.010;
constexpr double thickness_m = 1.0e-3;
constexpr double pressure_Pa = 1.0e6;
constexpr double friction = 0.08;

struct SlideRun {
  double displacement_m = 0.0;
  double expected_m = 0.0;
  double friction_work_J = 0.0;
  double expected_friction_work_J = 0.0;
  EnergyAccount energy;
};

SlideRun slide(const double pull_over_friction) {
  const material::SheetMaterial sheet = testing::elastic_isotropic_material();
  SheetSolverSettings settings = hgmf::testing::sheet_solver_settings();
  settings.initial_thickness_m = thickness_m;
  // The meridian runs up the tube: t = +z, so the +n face (where pressure acts) faces the
  // axis and the pressure pushes the tube outwards onto the wall.
  SheetSolver solver(straight_meridian_mesh(tube_radius_m, 0.0, tube_radius_m, tube_length_m, 10),
                     sheet, settings);
  // The wall's material lies at r > R + t/2: walked downwards, it is on the left.
  RigidProfile wall;
  wall.name = "wall";
  const double wall_radius_m = tube_radius_m + 0.5 * thickness_m;
  wall.pieces.push_back(line_piece({wall_radius_m, 1.0}, {wall_radius_m, -1.0}));
  const int tool = solver.add_tool(RigidTool{wall, friction});
  solver.set_uniform_pressure(pressure_Pa);
  RelaxationSettings relaxation;
  relaxation.residual_tolerance = 1e-8;
  const RelaxationResult settled = solver.relax_to_equilibrium(relaxation);
  EXPECT_TRUE(settled.converged);
  EXPECT_NEAR(
      solver.tool_reaction_N(tool).x / (pressure_Pa * 2.0 * pi * tube_radius_m * tube_length_m),
      1.0, 0.01);  // the wall carries the pressure (hoop stiffness adds < 1e-3)

  const double density = sheet.density_kg_per_m3;
  const double friction_acceleration = friction * pressure_Pa / (density * thickness_m);
  const double beta = pull_over_friction * friction_acceleration;
  // Node masses from the tributary areas 2 pi R L/2 (end nodes) and 2 pi R L (inner nodes).
  const double element_length_m = tube_length_m / 10.0;
  for (int node = 0; node < solver.n_nodes(); ++node) {
    const double share = (node == 0 || node == solver.n_nodes() - 1) ? 0.5 : 1.0;
    const double mass_kg =
        density * thickness_m * 2.0 * pi * tube_radius_m * element_length_m * share;
    solver.set_nodal_force(node, {0.0, beta * mass_kg});
  }
  const EnergyAccount before = solver.energy();
  const double start_z_m = solver.node_position_m(5).y;
  const double duration_s = 2e-4;
  solver.advance_to(solver.time_s() + duration_s);
  SlideRun run;
  run.displacement_m = solver.node_position_m(5).y - start_z_m;
  const double acceleration = std::max(0.0, beta - friction_acceleration);
  run.expected_m = 0.5 * acceleration * duration_s * duration_s;
  run.friction_work_J = solver.energy().friction_J - before.friction_J;
  run.expected_friction_work_J =
      -friction * pressure_Pa * 2.0 * pi * tube_radius_m * tube_length_m * run.expected_m;
  run.energy = solver.energy();
  return run;
}

TEST(SlidingTube, SticksBelowTheFrictionLimit) {
  const SlideRun run = slide(0.5);
  // Sticking: only the stick spring stretches, F / k_t with k_t = 0.1 m / dt^2, i.e.
  // 10 beta dt^2 ~ 1e-9 m; compare with the 0.6 mm it would slide without friction.
  EXPECT_LT(std::abs(run.displacement_m), 1e-7);
}

TEST(SlidingTube, SlidesWithCoulombAcceleration) {
  const SlideRun run = slide(2.0);
  // 1 %: the radial penalty contact still oscillates slightly after relaxation, which
  // modulates the normal force; the mean is exact.
  EXPECT_NEAR(run.displacement_m / run.expected_m, 1.0, 0.01);
  EXPECT_NEAR(run.friction_work_J / run.expected_friction_work_J, 1.0, 0.01);
  // The account closes with contact and friction work (round-off only, see energy_account.hpp).
  EXPECT_LT(std::abs(run.energy.residual_J()), 1e-9 * std::abs(run.energy.external_J));
}

TEST(ConicalTooling, ToolReactionsBalanceThePressureAtEquilibrium) {
  ConicalToolingParameters tooling = hgmf::testing::tooling();
  const material::SheetMaterial sheet = testing::plastic_material(1.0);
  SheetSolverSettings settings = hgmf::testing::sheet_solver_settings();
  settings.initial_thickness_m = tooling.sheet_thickness_m;
  SheetSolver solver(
      flat_sheet_mesh(0.5 * tooling.blank_diameter_m, 32, 0.5 * tooling.sheet_thickness_m), sheet,
      settings);
  const int die = solver.add_tool(RigidTool{die_profile(tooling), tooling.friction_coefficient});
  const int holder =
      solver.add_tool(RigidTool{holder_profile(tooling), tooling.friction_coefficient});
  // Pressure inside the chamber wall only (r < 45 mm), as the fluid-medium bulge applies it.
  std::vector<double> pressures(static_cast<std::size_t>(solver.n_elements()), 0.0);
  double pressure_force_N = 0.0;
  for (int e = 0; e < solver.n_elements(); ++e) {
    const double r_a = solver.node_position_m(e).x, r_b = solver.node_position_m(e + 1).x;
    if (0.5 * (r_a + r_b) < tooling.holder_inner_radius_m) {
      pressures[static_cast<std::size_t>(e)] = 2.0e6;
    }
  }
  solver.set_element_pressures(pressures);
  RelaxationSettings relaxation;
  relaxation.residual_tolerance = 1e-5;
  relaxation.max_steps = 300000;
  const RelaxationResult result = solver.relax_to_equilibrium(relaxation);
  ASSERT_TRUE(result.converged) << "residual " << result.residual;
  for (int e = 0; e < solver.n_elements(); ++e) {
    const double r_a = solver.node_position_m(e).x, r_b = solver.node_position_m(e + 1).x;
    pressure_force_N -= pressures[static_cast<std::size_t>(e)] * pi * (r_b * r_b - r_a * r_a);
  }
  const double reactions_N = solver.tool_reaction_N(die).y + solver.tool_reaction_N(holder).y;
  // At an out-of-balance force of 1e-5 of the loads the balance holds to well under 1 %.
  EXPECT_NEAR(reactions_N / pressure_force_N, 1.0, 0.01);
  // Penalty contact lets the faces sink in by F / k, k = 0.1 m / dt0^2 ~ 1 / L and the node
  // force ~ L, so the depth scales with L^2: about 1 % of t on this 2 mm mesh where the
  // membrane wraps the die fillet (0.9 % measured), 1/64 of that on the 0.25 mm default.
  FacePolyline upper, lower;
  solver.face_polyline(+1, upper);
  solver.face_polyline(-1, lower);
  double deepest_m = 0.0;
  for (const RigidProfile& profile : {die_profile(tooling), holder_profile(tooling)}) {
    for (std::size_t i = 0; i < upper.position_m.size(); ++i) {
      deepest_m = std::min({deepest_m, distance_to_profile(profile, upper.position_m[i]).gap_m,
                            distance_to_profile(profile, lower.position_m[i]).gap_m});
    }
  }
  EXPECT_GT(deepest_m, -0.02 * tooling.sheet_thickness_m);
  // The sheet went into the die and is held on the face: the pole moved down, the flange
  // edge stays between die and holder.
  EXPECT_LT(solver.node_position_m(0).y, -1e-3);
  const Vec2 edge = solver.node_position_m(solver.n_nodes() - 1);
  EXPECT_GT(edge.y, 0.0);
  EXPECT_LT(edge.y, tooling.holder_gap_m);
}

}  // namespace
}  // namespace hgmf::fe
