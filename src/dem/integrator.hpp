#pragma once
// Stage 5: time integration of one particle, PFC's central difference (leapfrog) with local
// damping:
//   v(t + dt/2) = v(t - dt/2) + (F(t) + F_d(t)) / m dt,   x(t + dt) = x(t) + v(t + dt/2) dt,
// and the same for the spin with the torque and the moment of inertia.  F is the
// unbalanced force (contacts + gravity), F_d the local damping force (damping.hpp).  The
// force stage calls it for each particle as soon as that particle's force is complete.
#include "core/vec2.hpp"
#include "dem/damping.hpp"

namespace hgmf::dem {

struct IntegrationParams {
  Vec2 gravity_m_per_s2{};
  double local_damping = 0.0;
  double time_step_s = 0.0;
};

/// One particle's kinematic state, updated in place.
struct ParticleMotion {
  Vec2 position_m;
  Vec2 velocity_m_per_s;
  double spin_rad_per_s;
};

[[nodiscard]] inline ParticleMotion advance_particle(const IntegrationParams& params,
                                                     const ParticleMotion& now, const Vec2 force,
                                                     const double torque, const double inv_mass,
                                                     const double inv_inertia) noexcept {
  Vec2 driving = force;
  double driving_torque = torque;
  if (params.local_damping != 0.0) {
    driving = {
        force.x + local_damping_force(params.local_damping, force.x, now.velocity_m_per_s.x),
        force.y + local_damping_force(params.local_damping, force.y, now.velocity_m_per_s.y)};
    driving_torque = torque + local_damping_force(params.local_damping, torque, now.spin_rad_per_s);
  }
  const Vec2 velocity = now.velocity_m_per_s + (inv_mass * params.time_step_s) * driving;
  const double spin = now.spin_rad_per_s + inv_inertia * params.time_step_s * driving_torque;
  return {now.position_m + params.time_step_s * velocity, velocity, spin};
}

}  // namespace hgmf::dem
