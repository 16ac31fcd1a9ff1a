#pragma once
// Penalty contact with Coulomb friction between a point of the sheet's face and a rigid
// tool, as a pure function (style R1).  Normal: a linear penalty on the penetration, no
// tension.  Tangential: an elastic "stick" spring updated from the slip increment and
// capped at mu times the normal force (return to the Coulomb cone; Wriggers,
// Computational Contact Mechanics; Belytschko, Liu & Moran, chapter 10).
#include <cmath>

namespace hgmf::fe {

struct ToolContactInput {
  double gap_m = 0.0;             ///< signed gap, < 0 when penetrating
  double slip_increment_m = 0.0;  ///< tangential displacement of the face point over the step
  double previous_tangential_force_N = 0.0;  ///< friction force of the last step along the tangent
  double normal_stiffness_N_per_m = 0.0;
  double tangential_stiffness_N_per_m = 0.0;
  double friction_coefficient = 0.0;
};

struct ToolContactForce {
  double normal_force_N = 0.0;      ///< >= 0, pushing the sheet out of the tool
  double tangential_force_N = 0.0;  ///< along the tool's tangent
  bool in_contact = false;
  bool sliding = false;
};

[[nodiscard]] inline ToolContactForce tool_contact_force(const ToolContactInput& input) noexcept {
  ToolContactForce result;
  if (input.gap_m >= 0.0) return result;  // open: no force, and the stick spring resets
  result.in_contact = true;
  result.normal_force_N = -input.normal_stiffness_N_per_m * input.gap_m;
  const double trial_N = input.previous_tangential_force_N -
                         input.tangential_stiffness_N_per_m * input.slip_increment_m;
  const double limit_N = input.friction_coefficient * result.normal_force_N;
  if (std::abs(trial_N) > limit_N) {
    result.sliding = true;
    result.tangential_force_N = std::copysign(limit_N, trial_N);
  } else {
    result.tangential_force_N = trial_N;
  }
  return result;
}

}  // namespace hgmf::fe
