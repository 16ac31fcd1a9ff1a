#pragma once
// Wall servo control like PFC's (Itasca, "servo-controlled walls"): each step the wall
// speed is set proportional to the error between the target and the measured force,
//   v = G (F_target - F_measured),  |v| <= v_max,
// along the direction that pushes into the bed.  A suitable gain follows from the contact
// stiffness: a wall step v dt changes the force by about n_c kn v dt, so
//   G = relaxation / (n_c kn dt)
// removes the fraction `relaxation` (0 < relaxation <= 1, 0.5 in PFC) of the error per step.
#include <algorithm>

#include "core/vec2.hpp"

namespace hgmf::dem {

struct ServoControl {
  double target_force_N_per_m = 0.0;      ///< compressive force the bed should exert on the wall
  double gain_m_per_s_per_N_per_m = 0.0;  ///< G [m/s per N/m]
  double max_speed_m_per_s = 0.0;         ///< v_max
  Vec2 direction{0.0, -1.0};              ///< unit direction of motion into the bed
};

/// Servo speed (along ServoControl::direction) for the measured compressive force [N/m].
[[nodiscard]] inline double servo_speed_m_per_s(const ServoControl& servo,
                                                const double measured_force_N_per_m) noexcept {
  const double speed =
      servo.gain_m_per_s_per_N_per_m * (servo.target_force_N_per_m - measured_force_N_per_m);
  return std::clamp(speed, -servo.max_speed_m_per_s, servo.max_speed_m_per_s);
}

/// PFC's gain rule G = relaxation / (n_contacts kn dt), with n_contacts >= 1.
[[nodiscard]] inline double servo_gain_from_stiffness(const double relaxation,
                                                      const double n_contacts,
                                                      const double contact_stiffness_N_per_m2,
                                                      const double time_step_s) noexcept {
  return relaxation / (std::max(n_contacts, 1.0) * contact_stiffness_N_per_m2 * time_step_s);
}

}  // namespace hgmf::dem
