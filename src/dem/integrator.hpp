#pragma once
// Stage 5: force gather and time integration.  Each particle sums its own contact forces in
// a fixed order (the entries where it is the partner, then its own entries, then its wall
// entries), so the sums, and hence the whole run, are bit-identical for any number of
// threads.  The update is PFC's central difference (leapfrog) with local damping:
//   v(t + dt/2) = v(t - dt/2) + (F(t) + F_d(t)) / m dt,   x(t + dt) = x(t) + v(t + dt/2) dt,
// and the same for the spin with the torque and the moment of inertia.
#include "core/vec2.hpp"
#include "dem/neighbour_lists.hpp"
#include "dem/particle_store.hpp"

namespace hgmf::dem {

/// Integrates all particles over one step; writes each particle's unbalanced force and
/// torque into the store.  Returns the largest squared displacement since the lists were
/// built [m^2].
double integrate_particles(ParticleStore& particles, const PairList& pairs,
                           const WallContactList& wall_contacts, Vec2 gravity_m_per_s2,
                           double local_damping, double time_step_s, int n_threads);

}  // namespace hgmf::dem
