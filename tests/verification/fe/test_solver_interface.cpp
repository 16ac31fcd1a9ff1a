// What the coupling relies on, checked on small free sheets:
//  - Newton's second law for the whole sheet: nodal forces F_i = a m_i (ring forces set
//    from outside) translate a free annulus rigidly with acceleration a, and the lumped
//    masses add up to the physical mass rho t 2 pi r L of the annulus;
//  - the face polyline is the mid-surface offset by half the thickness along the director;
//  - mass scaling to a target step reaches it and reports the added mass;
//  - per-element results of the undeformed sheet are its initial geometry with zero strain.
#include <gtest/gtest.h>

#include <cmath>

#include "../../unit/fe/fe_test_materials.hpp"
#include "core/constants.hpp"
#include "fe/sheet_solver.hpp"

namespace hgmf::fe {
namespace {

constexpr double thickness_m = 1.0e-3;

SheetSolver annulus(const SheetSolverSettings& settings) {
  // An annulus from 10 to 30 mm: no node on the axis, so every freedom is free.
  return SheetSolver(flat_sheet_mesh(0.030, 20, 0.0, 0.010), testing::elastic_isotropic_material(),
                     settings);
}

TEST(SolverInterface, LumpedMassIsThePhysicalMass) {
  SheetSolverSettings settings;
  settings.initial_thickness_m = thickness_m;
  const SheetSolver solver = annulus(settings);
  const double expected_kg = 2810.0 * thickness_m * pi * (0.030 * 0.030 - 0.010 * 0.010);
  EXPECT_NEAR(solver.total_mass_kg() / expected_kg, 1.0, 1e-12);
  EXPECT_NEAR(solver.physical_mass_kg() / expected_kg, 1.0, 1e-12);
}

TEST(SolverInterface, NodalForcesTranslateAFreeSheetRigidly) {
  SheetSolverSettings settings;
  settings.initial_thickness_m = thickness_m;
  SheetSolver solver = annulus(settings);
  // Forces proportional to the nodal masses (tributary ring areas of node_area_shares).
  const double acceleration = 50.0;  // [m/s^2] along z
  double total_force_N = 0.0;
  for (int node = 0; node < solver.n_nodes(); ++node) {
    const double r = solver.node_position_m(node).x;
    const double length_m = 0.001;
    double area_m2 = 0.0;
    if (node > 0) area_m2 += pi * length_m * (r - length_m + 3.0 * r) / 4.0;
    if (node < solver.n_nodes() - 1) area_m2 += pi * length_m * (3.0 * r + r + length_m) / 4.0;
    const double force_N = acceleration * 2810.0 * thickness_m * area_m2;
    solver.set_nodal_force(node, {0.0, force_N});
    total_force_N += force_N;
  }
  EXPECT_NEAR(total_force_N / (acceleration * solver.total_mass_kg()), 1.0, 1e-12);
  const double duration_s = 1e-4;
  solver.advance_to(duration_s);
  // Central differences integrate constant acceleration exactly: z = a t^2 / 2 (to the
  // half-step start-up offset a dt t / 2, below 1e-3 relative here).
  for (int node = 0; node < solver.n_nodes(); node += 5) {
    EXPECT_NEAR(solver.node_position_m(node).y / (0.5 * acceleration * duration_s * duration_s),
                1.0, 2e-3);
    EXPECT_NEAR(solver.node_position_m(node).x, 0.010 + 0.001 * node, 1e-12);  // no strain
  }
  for (const ElementResult& element : solver.element_results()) {
    EXPECT_NEAR(element.meridional_strain, 0.0, 1e-12);
    EXPECT_NEAR(element.hoop_strain, 0.0, 1e-12);
  }
  // All the external work went into kinetic energy.
  EXPECT_NEAR(solver.energy().kinetic_J / solver.energy().external_J, 1.0, 1e-3);
}

TEST(SolverInterface, FacePolylineIsOffsetByHalfTheThickness) {
  SheetSolverSettings settings;
  settings.initial_thickness_m = thickness_m;
  const SheetSolver solver = annulus(settings);
  FacePolyline upper, lower;
  solver.face_polyline(+1, upper);
  solver.face_polyline(-1, lower);
  ASSERT_EQ(upper.position_m.size(), static_cast<std::size_t>(solver.n_nodes()));
  for (int node = 0; node < solver.n_nodes(); ++node) {
    const auto i = static_cast<std::size_t>(node);
    EXPECT_NEAR(upper.position_m[i].y, 0.5 * thickness_m, 1e-15);
    EXPECT_NEAR(lower.position_m[i].y, -0.5 * thickness_m, 1e-15);
    EXPECT_NEAR(upper.position_m[i].x, solver.node_position_m(node).x, 1e-15);
    EXPECT_EQ(upper.velocity_m_per_s[i].y, 0.0);
  }
}

TEST(SolverInterface, MassScalingReachesTheTargetStep) {
  SheetSolverSettings settings;
  settings.initial_thickness_m = thickness_m;
  const SheetSolver unscaled = annulus(settings);
  const double target_s = 4.0 * unscaled.stable_time_step_s();
  settings.mass_scaling_target_step_s = target_s;
  const SheetSolver scaled = annulus(settings);
  EXPECT_NEAR(scaled.stable_time_step_s() / target_s, 1.0, 1e-9);
  // Every element was scaled by 16 (all had nearly the same step): 16 times the mass.
  EXPECT_NEAR(scaled.total_mass_kg() / scaled.physical_mass_kg(), 16.0, 0.5);
}

TEST(SolverInterface, UndeformedSheetResults) {
  SheetSolverSettings settings;
  settings.initial_thickness_m = thickness_m;
  const SheetSolver solver = annulus(settings);
  const std::vector<ElementResult> results = solver.element_results();
  ASSERT_EQ(results.size(), 20u);
  EXPECT_NEAR(results[0].initial_radius_m, 0.0105, 1e-15);
  EXPECT_NEAR(results[0].arc_length_m, 0.0005, 1e-15);
  EXPECT_NEAR(results[19].arc_length_m, 0.0195, 1e-14);
  EXPECT_EQ(results[3].thickness_m, thickness_m);
  EXPECT_EQ(results[3].major_strain, 0.0);
  EXPECT_EQ(results[3].eq_plastic_strain, 0.0);
}

}  // namespace
}  // namespace hgmf::fe
