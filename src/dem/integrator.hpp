#pragma once
// Stage 5: time integration of one particle, PFC's central difference (leapfrog) with local
// damping:
//   v(t + dt/2) = v(t - dt/2) + (F(t) + F_d(t)) / m dt,   x(t + dt) = x(t) + v(t + dt/2) dt,
// and the same for the spin with the torque and the moment of inertia.  F is the
// unbalanced force (contacts + gravity), F_d the local damping force (damping.hpp), applied
// to each degree of freedom on its own.  The force stage calls it for each particle as soon
// as that particle's force is complete.
//
// One text for disks and spheres: Vec is the position's vector type and Spin the angular
// velocity's (disks: Vec2 and a scalar spin about the out-of-plane axis; spheres: Vec3 and
// Vec3).  A sphere's inertia is isotropic, so its angular velocity obeys I dw/dt = T with
// no gyroscopic term, the same update as the disk's spin.
#include "core/vec2.hpp"
#include "core/vec3.hpp"
#include "dem/damping.hpp"

namespace hgmf::dem {

template <class Vec>
struct IntegrationParamsOf {
  Vec gravity_m_per_s2{};
  double local_damping = 0.0;
  double time_step_s = 0.0;
};
using IntegrationParams = IntegrationParamsOf<Vec2>;

/// One particle's kinematic state, updated in place.
template <class Vec, class Spin>
struct ParticleMotionOf {
  Vec position_m;
  Vec velocity_m_per_s;
  Spin spin_rad_per_s;
};
using ParticleMotion = ParticleMotionOf<Vec2, double>;

/// A force (or torque) plus its local damping force, degree of freedom by degree of freedom.
[[nodiscard]] inline double locally_damped(const double local_damping, const double force,
                                           const double velocity) noexcept {
  return force + local_damping_force(local_damping, force, velocity);
}
[[nodiscard]] inline Vec2 locally_damped(const double local_damping, const Vec2 force,
                                         const Vec2 velocity) noexcept {
  return {locally_damped(local_damping, force.x, velocity.x),
          locally_damped(local_damping, force.y, velocity.y)};
}
[[nodiscard]] inline Vec3 locally_damped(const double local_damping, const Vec3 force,
                                         const Vec3 velocity) noexcept {
  return {locally_damped(local_damping, force.x, velocity.x),
          locally_damped(local_damping, force.y, velocity.y),
          locally_damped(local_damping, force.z, velocity.z)};
}

template <class Vec, class Spin>
[[nodiscard]] inline ParticleMotionOf<Vec, Spin> advance_particle(
    const IntegrationParamsOf<Vec>& params, const ParticleMotionOf<Vec, Spin>& now, const Vec force,
    const Spin torque, const double inv_mass, const double inv_inertia) noexcept {
  Vec driving = force;
  Spin driving_torque = torque;
  if (params.local_damping != 0.0) {
    driving = locally_damped(params.local_damping, force, now.velocity_m_per_s);
    driving_torque = locally_damped(params.local_damping, torque, now.spin_rad_per_s);
  }
  const Vec velocity = now.velocity_m_per_s + (inv_mass * params.time_step_s) * driving;
  const Spin spin = now.spin_rad_per_s + inv_inertia * params.time_step_s * driving_torque;
  return {now.position_m + params.time_step_s * velocity, velocity, spin};
}

}  // namespace hgmf::dem
