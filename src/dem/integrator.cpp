#include "dem/integrator.hpp"

#include <algorithm>

#include "dem/damping.hpp"

namespace hgmf::dem {

double integrate_particles(ParticleStore& particles, const PairList& pairs,
                           const WallContactList& wall_contacts, const Vec2 gravity_m_per_s2,
                           const double local_damping, const double time_step_s,
                           const int n_threads) {
  const std::size_t n = particles.size();
  Vec2* const position = particles.position_m.data();
  Vec2* const velocity = particles.velocity_m_per_s.data();
  double* const spin = particles.spin_rad_per_s.data();
  Vec2* const net_force = particles.force_N_per_m.data();
  double* const net_torque = particles.torque_N.data();
  const double* const mass = particles.mass_kg_per_m.data();
  const double* const inv_mass = particles.inv_mass_m_per_kg.data();
  const double* const inv_inertia = particles.inv_inertia.data();
  const Vec2* const at_build = particles.position_at_build_m.data();
  const std::uint32_t* const offset = pairs.offset.data();
  const std::uint32_t* const reverse_offset = pairs.reverse_offset.data();
  const std::uint32_t* const reverse_entry = pairs.reverse_entry.data();
  const Vec2* const pair_force = pairs.force_N_per_m.data();
  const double* const torque_i = pairs.torque_i_N.data();
  const double* const torque_j = pairs.torque_j_N.data();
  const std::uint32_t* const wall_offset = wall_contacts.offset.data();
  const Vec2* const wall_force = wall_contacts.force_N_per_m.data();
  const double* const wall_torque = wall_contacts.torque_N.data();
  double max_displacement2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(n_threads) reduction(max : max_displacement2)
  for (std::size_t p = 0; p < n; ++p) {
    Vec2 force = mass[p] * gravity_m_per_s2;
    double torque = 0.0;
    for (std::uint32_t k = reverse_offset[p]; k < reverse_offset[p + 1]; ++k) {
      const std::uint32_t e = reverse_entry[k];
      force -= pair_force[e];
      torque += torque_j[e];
    }
    for (std::uint32_t e = offset[p]; e < offset[p + 1]; ++e) {
      force += pair_force[e];
      torque += torque_i[e];
    }
    for (std::uint32_t e = wall_offset[p]; e < wall_offset[p + 1]; ++e) {
      force += wall_force[e];
      torque += wall_torque[e];
    }
    net_force[p] = force;
    net_torque[p] = torque;
    Vec2 v = velocity[p];
    double w = spin[p];
    const Vec2 damped{force.x + local_damping_force(local_damping, force.x, v.x),
                      force.y + local_damping_force(local_damping, force.y, v.y)};
    const double damped_torque = torque + local_damping_force(local_damping, torque, w);
    v += (inv_mass[p] * time_step_s) * damped;
    w += inv_inertia[p] * time_step_s * damped_torque;
    velocity[p] = v;
    spin[p] = w;
    const Vec2 x = position[p] + time_step_s * v;
    position[p] = x;
    max_displacement2 = std::max(max_displacement2, norm2(x - at_build[p]));
  }
  return max_displacement2;
}

}  // namespace hgmf::dem
