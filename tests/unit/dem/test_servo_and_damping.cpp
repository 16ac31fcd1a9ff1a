#include <gtest/gtest.h>

#include "dem/damping.hpp"
#include "dem/servo.hpp"

namespace hgmf::dem {
namespace {

TEST(Servo, SpeedIsGainTimesErrorClamped) {
  ServoControl servo;
  servo.target_force_N_per_m = 1000.0;
  servo.gain_m_per_s_per_N_per_m = 1e-4;
  servo.max_speed_m_per_s = 0.05;
  EXPECT_DOUBLE_EQ(servo_speed_m_per_s(servo, 900.0), 0.01);    // too little force: advance
  EXPECT_DOUBLE_EQ(servo_speed_m_per_s(servo, 1100.0), -0.01);  // too much: back off
  EXPECT_DOUBLE_EQ(servo_speed_m_per_s(servo, 0.0), 0.05);      // clamped
}

TEST(Servo, GainFromStiffness) {
  // G = 0.5 / (10 * 1e8 * 1e-7) = 5e-3 m/s per N/m.
  EXPECT_NEAR(servo_gain_from_stiffness(0.5, 10.0, 1e8, 1e-7), 5e-3, 1e-15);
}

TEST(LocalDamping, OpposesVelocityWithFractionOfForce) {
  EXPECT_DOUBLE_EQ(local_damping_force(0.7, 10.0, 1.0), -7.0);
  EXPECT_DOUBLE_EQ(local_damping_force(0.7, -10.0, -1.0), 7.0);
  EXPECT_DOUBLE_EQ(local_damping_force(0.7, 10.0, 0.0), 0.0);
}

}  // namespace
}  // namespace hgmf::dem
