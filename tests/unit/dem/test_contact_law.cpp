// The contact laws as pure functions, against their formulas (docs/dem.md).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/contact_law.hpp"

namespace hgmf::dem {
namespace {

LinearContactParams linear_params() { return {1.25e8, 5e7, 0.15, 0.0, 0.0, true}; }

ContactKinematics touching(const double overlap) {
  ContactKinematics state;
  state.overlap_m = overlap;
  state.normal = {1.0, 0.0};
  state.sqrt_effective_mass = 1e-2;  // m_eff = 1e-4 kg/m
  state.time_step_s = 1e-7;
  return state;
}

TEST(LinearPfcContact, NormalForceIsStiffnessTimesOverlapAndPushesIAway) {
  const ContactResult result = linear_pfc_contact(linear_params(), touching(2e-6));
  // Fn = kn delta = 1.25e8 * 2e-6 = 250 N/m, on i along -n.  Exact arithmetic up to rounding.
  EXPECT_NEAR(result.normal_force_N_per_m, 250.0, 1e-9);
  EXPECT_NEAR(result.force_on_i_N_per_m.x, -250.0, 1e-9);
  EXPECT_DOUBLE_EQ(result.force_on_i_N_per_m.y, 0.0);
  EXPECT_FALSE(result.sliding);
}

TEST(LinearPfcContact, ShearSpringGrowsByMinusKsTimesTangentialDisplacement) {
  ContactKinematics state = touching(2e-6);
  state.tangential_velocity_m_per_s = {0.0, 0.1};  // du_s = 1e-8 m this step
  const ContactResult result = linear_pfc_contact(linear_params(), state);
  // dFs = -ks du_s = -5e7 * 1e-8 = -0.5 N/m (below the cap mu Fn = 37.5 N/m).
  EXPECT_NEAR(result.shear_force_N_per_m.y, -0.5, 1e-12);
  EXPECT_NEAR(result.force_on_i_N_per_m.y, -0.5, 1e-12);
}

TEST(LinearPfcContact, ShearIsCappedAtCoulombLimit) {
  ContactKinematics state = touching(2e-6);
  state.shear_force_N_per_m = {0.0, 100.0};  // above mu Fn = 0.15 * 250 = 37.5 N/m
  const ContactResult result = linear_pfc_contact(linear_params(), state);
  EXPECT_TRUE(result.sliding);
  EXPECT_NEAR(result.shear_force_N_per_m.y, 37.5, 1e-9);
}

TEST(LinearPfcContact, DashpotNeverMakesTheContactPullWithCutoff) {
  ContactKinematics state = touching(1e-9);
  state.approach_speed_m_per_s = -10.0;  // opening fast: the dashpot would pull
  LinearContactParams params = linear_params();
  params.normal_damping_ratio = 0.5;
  const ContactResult cut = linear_pfc_contact(params, state);
  EXPECT_EQ(cut.normal_force_N_per_m, 0.0);
  EXPECT_LE(cut.force_on_i_N_per_m.x, 0.0);  // on i along -n or zero: never towards j
  params.dashpot_tension_cutoff = false;
  const ContactResult full = linear_pfc_contact(params, state);
  EXPECT_GT(full.force_on_i_N_per_m.x, 0.0);  // mode 0: the dashpot pulls
}

TEST(LinearPfcContact, DashpotForceIsTwoZetaSqrtMkTimesSpeed) {
  ContactKinematics state = touching(1e-6);
  state.approach_speed_m_per_s = 0.5;
  LinearContactParams params = linear_params();
  params.normal_damping_ratio = 0.2;
  const ContactResult result = linear_pfc_contact(params, state);
  const double expected = 1.25e8 * 1e-6 + 2.0 * 0.2 * std::sqrt(1e-4 * 1.25e8) * 0.5;
  EXPECT_NEAR(result.normal_force_N_per_m, expected, 1e-9 * expected);
}

TEST(HertzMindlinContact, NormalForceFollowsHertz) {
  HertzMindlinParams params{30e9, 12e9, 1e-4, 0.15, 0.0, 0.0, true};
  const double overlap = 1e-7;
  const ContactResult result = hertz_mindlin_contact(params, touching(overlap));
  // Fn = 4/3 E* sqrt(R*) delta^(3/2).
  const double expected = 4.0 / 3.0 * 30e9 * std::sqrt(1e-4) * std::pow(overlap, 1.5);
  EXPECT_NEAR(result.normal_force_N_per_m, expected, 1e-12 * expected);
}

TEST(HertzMindlinContact, TangentialStiffnessIsMindlin) {
  HertzMindlinParams params{30e9, 12e9, 1e-4, 0.5, 0.0, 0.0, true};
  ContactKinematics state = touching(1e-7);
  state.tangential_velocity_m_per_s = {0.0, 1e-3};
  const ContactResult result = hertz_mindlin_contact(params, state);
  // kt = 8 G* sqrt(R* delta); dFs = -kt v dt.
  const double kt = 8.0 * 12e9 * std::sqrt(1e-4 * 1e-7);
  EXPECT_NEAR(result.shear_force_N_per_m.y, -kt * 1e-3 * 1e-7, 1e-12 * kt * 1e-10);
}

}  // namespace
}  // namespace hgmf::dem
