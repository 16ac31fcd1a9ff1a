// The contact laws on Vec3 (spheres): the same text as on Vec2 (disks), so a contact lying in
// the x-y plane gives the 2D law's numbers bit for bit; Hertz's force in newtons; the
// Coulomb cap and the shear spring's turn in 3D.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/contact_history.hpp"
#include "dem/contact_law.hpp"

namespace hgmf::dem {
namespace {

Vec3 lift(const Vec2 v) { return {v.x, v.y, 0.0}; }

std::vector<ContactKinematics> planar_states() {
  std::vector<ContactKinematics> states;
  const Vec2 normal = Vec2{0.6, 0.8};
  for (const double overlap : {1e-9, 2e-6, 5e-6}) {
    for (const double approach : {-0.05, 0.0, 0.2}) {
      for (const double tangential : {0.0, 0.03, -2.0}) {
        for (const double shear : {0.0, 1.5, -40.0}) {
          ContactKinematics state;
          state.overlap_m = overlap;
          state.normal = normal;
          state.approach_speed_m_per_s = approach;
          state.tangential_velocity_m_per_s = tangential * perp(normal);
          state.sqrt_effective_mass = 1e-2;
          state.shear_force_N_per_m = shear * perp(normal);
          state.time_step_s = 1e-7;
          states.push_back(state);
        }
      }
    }
  }
  return states;
}

SphereContactKinematics lifted(const ContactKinematics& s) {
  return {s.overlap_m,
          lift(s.normal),
          s.approach_speed_m_per_s,
          lift(s.tangential_velocity_m_per_s),
          s.sqrt_effective_mass,
          lift(s.shear_force_N_per_m),
          s.time_step_s};
}

void expect_same_bits(const ContactResult& planar, const SphereContactResult& spatial) {
  EXPECT_EQ(lift(planar.force_on_i_N_per_m), spatial.force_on_i_N_per_m);
  EXPECT_EQ(lift(planar.shear_force_N_per_m), spatial.shear_force_N_per_m);
  EXPECT_EQ(planar.normal_force_N_per_m, spatial.normal_force_N_per_m);
  EXPECT_EQ(planar.sliding, spatial.sliding);
}

TEST(SphereContactLaw, InPlaneContactGivesThePlanarBits) {
  // Stiffness, friction and damping chosen so that some states slide, some stick, some
  // have the dashpot cut off.
  for (const bool cutoff : {true, false}) {
    const LinearContactParams linear{1.25e8, 5e7, 0.3, 0.2, 0.1, cutoff};
    const HertzMindlinParams hertz{2.7e10, 1.1e10, 7.5e-5, 0.3, 0.2, 0.1, cutoff};
    for (const ContactKinematics& state : planar_states()) {
      expect_same_bits(linear_pfc_contact(linear, state),
                       linear_pfc_contact(linear, lifted(state)));
      expect_same_bits(hertz_mindlin_contact(hertz, state),
                       hertz_mindlin_contact(hertz, lifted(state)));
    }
  }
}

TEST(SphereContactLaw, HertzForceIsInNewtons) {
  // Fn = 4/3 E* sqrt(R*) delta^1.5 = 4/3 E* sqrt(R* delta) delta: E* = 1e9 Pa, R* = 1 mm,
  // delta = 1 um give 4/3 1e9 3.162e-5 1e-6 = 0.04216 N (a sphere's force, not per metre).
  const HertzMindlinParams params{1e9, 4e8, 1e-3, 0.5, 0.0, 0.0, true};
  SphereContactKinematics state;
  state.overlap_m = 1e-6;
  state.normal = Vec3{0.0, 0.0, 1.0};
  state.sqrt_effective_mass = 1e-3;
  state.time_step_s = 1e-7;
  const SphereContactResult result = hertz_mindlin_contact(params, state);
  const double expected = 4.0 / 3.0 * 1e9 * std::sqrt(1e-3 * 1e-6) * 1e-6;
  EXPECT_NEAR(result.normal_force_N_per_m, expected, 1e-12 * expected);
  EXPECT_NEAR(result.force_on_i_N_per_m.z, -expected, 1e-12 * expected);
}

TEST(SphereContactLaw, CoulombCapKeepsTheShearDirection) {
  // |(3, -4, 12)| = 13; capped at 6.5 it halves, in the same direction.
  const CappedShearOf<Vec3> capped = coulomb_cap(Vec3{3.0, -4.0, 12.0}, 6.5);
  EXPECT_TRUE(capped.sliding);
  EXPECT_DOUBLE_EQ(capped.force_N_per_m.x, 1.5);
  EXPECT_DOUBLE_EQ(capped.force_N_per_m.y, -2.0);
  EXPECT_DOUBLE_EQ(capped.force_N_per_m.z, 6.0);
  EXPECT_FALSE(coulomb_cap(Vec3{3.0, -4.0, 12.0}, 13.5).sliding);
}

TEST(SphereContactLaw, ShearTurnsIntoTheNewTangentPlaneKeepingItsLength) {
  const Vec3 shear{0.0, 3.0, 4.0};  // tangent to n = x
  // A large turn (the square-root branch) and a small one (the series branch).
  for (const double angle : {0.7, 3e-3}) {
    const Vec3 normal{std::cos(angle), std::sin(angle) * 0.6, std::sin(angle) * 0.8};
    const Vec3 turned = rotate_shear_into_tangent_plane(shear, normal);
    EXPECT_NEAR(norm(turned), 5.0, 1e-14 * 5.0) << angle;
    EXPECT_NEAR(dot(turned, normal), 0.0, 1e-14) << angle;
  }
  // A spring already in the tangent plane is left as it is.
  EXPECT_EQ(rotate_shear_into_tangent_plane(shear, Vec3{1.0, 0.0, 0.0}), shear);
}

}  // namespace
}  // namespace hgmf::dem
