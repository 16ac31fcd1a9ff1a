// The drawing restraint of SheetSolver::set_restraint_caps (the wrinkled flange's, fe/
// wrinkle_restraint.hpp) is a Coulomb-like stick-slip force along the generatrix.  Checked on
// a short elastic tube (generatrix along z, so an axial pull translates it rigidly):
//  - pulled harder than the caps allow, it slides and the restraint force is the cap sum, so
//    the acceleration is (F - C) / m;
//  - pulled less, it sticks: after the pull has been taken up the restraint balances it and
//    the tube stops;
//  - a restored state continues bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "../../unit/fe/fe_test_materials.hpp"
#include "fe/sheet_solver.hpp"
#include "support/fe_defaults.hpp"

namespace hgmf::fe {
namespace {

SheetSolver tube(const double damping_per_s) {
  SheetSolverSettings settings = hgmf::testing::sheet_solver_settings();
  settings.initial_thickness_m = 1e-3;
  settings.damping_per_s = damping_per_s;
  return SheetSolver(straight_meridian_mesh(0.05, 0.0, 0.05, 0.01, 10),
                     testing::elastic_isotropic_material(), settings);
}

// Forces proportional to the nodal masses give every node the same acceleration.
void pull(SheetSolver& solver, const double total_N, const std::vector<double>& share) {
  for (int node = 0; node < solver.n_nodes(); ++node)
    solver.set_nodal_force(node, {0.0, total_N * share[static_cast<std::size_t>(node)]});
}

std::vector<double> mass_shares(const SheetSolver& solver) {
  // Equal elements on a cylinder: end nodes carry half the mass of inner ones.
  const auto n_nodes = static_cast<std::size_t>(solver.n_nodes());
  std::vector<double> share;
  for (std::size_t i = 0; i < n_nodes; ++i) share.push_back(i == 0 || i + 1 == n_nodes ? 0.5 : 1.0);
  const double sum = std::accumulate(share.begin(), share.end(), 0.0);
  for (double& s : share) s /= sum;
  return share;
}

TEST(Restraint, SlidesAtTheCap) {
  SheetSolver solver = tube(0.0);
  const std::vector<double> share = mass_shares(solver);
  const double cap_total_N = 2.0;
  std::vector<double> caps(share.size());
  for (std::size_t i = 0; i < share.size(); ++i) caps[i] = cap_total_N * share[i];
  solver.set_restraint_caps(caps);
  const double pull_N = 5.0;
  pull(solver, pull_N, share);
  const double start_z_m = solver.node_position_m(5).y;
  const double duration_s = 2e-4;
  solver.advance_to(duration_s);
  const double acceleration = (pull_N - cap_total_N) / solver.total_mass_kg();
  // The stick spring takes a few steps to reach the cap (it starts at zero): a start-up
  // offset below 1 % of the displacement here.
  EXPECT_NEAR(
      (solver.node_position_m(5).y - start_z_m) / (0.5 * acceleration * duration_s * duration_s),
      1.0, 1e-2);
  double restraint_N = 0.0;
  for (const double f : solver.restraint_forces_N()) restraint_N += f;
  EXPECT_NEAR(restraint_N, -cap_total_N, 1e-9);
}

TEST(Restraint, SticksBelowTheCap) {
  SheetSolver solver = tube(2e4);
  const std::vector<double> share = mass_shares(solver);
  std::vector<double> caps(share.size());
  for (std::size_t i = 0; i < share.size(); ++i) caps[i] = 10.0 * share[i];
  solver.set_restraint_caps(caps);
  pull(solver, 4.0, share);
  solver.advance_to(5e-3);
  double restraint_N = 0.0;
  for (const double f : solver.restraint_forces_N()) restraint_N += f;
  EXPECT_NEAR(restraint_N, -4.0, 1e-6);
  EXPECT_LT(std::abs(solver.state().velocity_z_m_per_s[5]), 1e-6);
}

TEST(Restraint, RestoredStateContinuesBitForBit) {
  SheetSolver first = tube(0.0);
  const std::vector<double> share = mass_shares(first);
  std::vector<double> caps(share.size(), 0.3);
  first.set_restraint_caps(caps);
  pull(first, 5.0, share);
  first.advance_to(5e-5);
  SheetSolver second = tube(0.0);
  second.set_restraint_caps(caps);
  pull(second, 5.0, share);
  second.restore(first.state());
  first.advance_to(1e-4);
  second.advance_to(1e-4);
  for (int node = 0; node < first.n_nodes(); ++node)
    EXPECT_EQ(first.node_position_m(node).y, second.node_position_m(node).y);
}

}  // namespace
}  // namespace hgmf::fe
