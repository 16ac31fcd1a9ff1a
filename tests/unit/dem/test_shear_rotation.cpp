// The shear spring turns with the contact (Luding 2008): a contact rolled rigidly, with no
// relative tangential motion, keeps the magnitude of its shear force and the force stays
// in the tangent line.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "dem/contact_history.hpp"
#include "dem/contact_law.hpp"

namespace hgmf::dem {
namespace {

TEST(ShearRotation, RigidlyRolledContactKeepsItsForce) {
  const LinearContactParams params{1.25e8, 5e7, 0.5, 0.0, 0.0, true};
  ContactKinematics state;
  state.overlap_m = 4e-6;            // Fn = 500 N/m, cap 250 N/m
  state.sqrt_effective_mass = 1e-2;  // m_eff = 1e-4 kg/m
  state.time_step_s = 1e-7;
  state.normal = {1.0, 0.0};
  Vec2 shear{0.0, 120.0};
  // Turn the contact a quarter turn in 1000 steps with no relative tangential motion.
  const int n_steps = 1000;
  for (int k = 1; k <= n_steps; ++k) {
    const double angle = 0.5 * pi * k / n_steps;
    state.normal = {std::cos(angle), std::sin(angle)};
    state.shear_force_N_per_m = rotate_shear_into_tangent_plane(shear, state.normal);
    shear = linear_pfc_contact(params, state).shear_force_N_per_m;
  }
  // Each step rescales exactly to the old length: only rounding accumulates (1000 steps of
  // a few ulp each: relative 1e-12 is a generous bound).
  EXPECT_NEAR(norm(shear), 120.0, 120.0 * 1e-12);
  EXPECT_NEAR(dot(shear, state.normal), 0.0, 1e-9);
  // The force turned with the contact: it now points along -x (the tangent of n = +y,
  // turned from +y as n turned from +x).
  EXPECT_NEAR(shear.x, -120.0, 1e-9);
}

TEST(ShearRotation, ProjectionKeepsMagnitude) {
  const Vec2 turned = rotate_shear_into_tangent_plane({3.0, 4.0}, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(turned.y, 0.0);
  EXPECT_DOUBLE_EQ(turned.x, 5.0);
}

}  // namespace
}  // namespace hgmf::dem
