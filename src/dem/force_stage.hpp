#pragma once
// Stages 3 to 5: narrow phase and contact law over the Verlet lists, force accumulation
// and integration.  The contact model (and whether the parameters are one material's) is
// resolved once per call, so each law runs its own loop (style R4).
//
// Two passes over the pair list per step.  Pass 1 evaluates every entry (contact pair)
// from the state at the start of the step and stores in the entry its new shear spring,
// its force and the torques on both particles; the entries are independent, so they are
// evaluated SIMD-wide (simd.hpp, planar_contact_law.hpp) and the threads share them out
// evenly.  Pass 2 gives each particle its force and integrates it; the threads share out
// the particles.
//
// Determinism for any number of threads (style R6): particle p's force is always summed in
// one order, gravity, then the entries where p is the partner (in entry order), then its
// own entries, then its wall entries; and an entry's numbers do not depend on whether it
// was evaluated in a SIMD lane or alone.  So 1 and N threads agree bit for bit.
#include <span>

#include "dem/contact_law.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/integrator.hpp"
#include "dem/neighbour_lists.hpp"
#include "dem/particle_store.hpp"
#include "dem/wall.hpp"

namespace hgmf::dem {

/// Evaluates every wall contact at the current positions (stored per entry) and fills each
/// wall's force, per-segment and per-vertex results.  Call before the pair stage.
void compute_wall_forces(const ContactModel& model, const ContactParameterTable& table,
                         const ParticleStore& particles, double time_step_s, int n_threads,
                         std::span<Wall> walls, WallContactList& list);

/// Evaluates every pair contact, sums each particle's force (pairs + the wall forces of
/// `wall_contacts` + gravity) into particles.force_N_per_m / torque_N and integrates the
/// particles over one step.  Returns the largest squared displacement since the lists were
/// built [m^2].
double compute_pair_forces_and_integrate(const ContactModel& model,
                                         const ContactParameterTable& table,
                                         const IntegrationParams& integration, int n_threads,
                                         ParticleStore& particles, PairList& pairs,
                                         const WallContactList& wall_contacts);

}  // namespace hgmf::dem
