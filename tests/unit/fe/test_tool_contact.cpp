#include "fe/tool_contact.hpp"

#include <gtest/gtest.h>

namespace hgmf::fe {
namespace {

ToolContactInput penetrating(const double slip_m, const double previous_N) {
  ToolContactInput input;
  input.gap_m = -1e-6;
  input.slip_increment_m = slip_m;
  input.previous_tangential_force_N = previous_N;
  input.normal_stiffness_N_per_m = 1e8;
  input.tangential_stiffness_N_per_m = 1e8;
  input.friction_coefficient = 0.08;
  return input;
}

TEST(ToolContact, OpenGapGivesNoForce) {
  ToolContactInput input = penetrating(1e-6, 5.0);
  input.gap_m = 1e-9;
  const ToolContactForce force = tool_contact_force(input);
  EXPECT_FALSE(force.in_contact);
  EXPECT_EQ(force.normal_force_N, 0.0);
  EXPECT_EQ(force.tangential_force_N, 0.0);
}

TEST(ToolContact, PenaltyNormalForce) {
  const ToolContactForce force = tool_contact_force(penetrating(0.0, 0.0));
  EXPECT_DOUBLE_EQ(force.normal_force_N, 100.0);  // 1e8 N/m * 1 um
}

TEST(ToolContact, SticksInsideTheCoulombCone) {
  // Trial force -k_t slip = -5 N, inside mu N = 8 N.
  const ToolContactForce force = tool_contact_force(penetrating(5e-8, 0.0));
  EXPECT_FALSE(force.sliding);
  EXPECT_DOUBLE_EQ(force.tangential_force_N, -5.0);
}

TEST(ToolContact, SlidesOnTheCoulombCone) {
  const ToolContactForce force = tool_contact_force(penetrating(-2e-7, 3.0));
  EXPECT_TRUE(force.sliding);
  EXPECT_DOUBLE_EQ(force.tangential_force_N, 8.0);  // capped at mu N, opposing the slip
}

}  // namespace
}  // namespace hgmf::fe
