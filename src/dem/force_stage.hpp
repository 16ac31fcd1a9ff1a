#pragma once
// Stages 3 to 5: narrow phase and contact law over the Verlet lists, force accumulation
// and integration.  The contact model (and whether the parameters are one material's) is
// resolved once per call, so each law runs its own loop (style R4).
//
// One sweep over the particles per step, a chunk of a few dozen at a time: evaluate the
// entries (contact pairs) the chunk's particles own, from the state at the start of the
// step, SIMD-wide (simd.hpp, planar_contact_law.hpp); each entry writes its contribution
// to the owner and to the partner into their slots (PairList); then sum each particle's
// slots and integrate it.  This order is valid because an entry (i, j) has j > i: neither
// has moved when i's entries are evaluated, and all entries where p is the partner belong
// to owners before p.  The chunk's data stays in the core's cache between the two halves,
// and the slots live in a small ring that stays there too.  With T threads the particles
// are cut into T blocks; each thread first evaluates the wall contacts of its block's
// particles and the entries that reach into the next block, then, after a barrier, sweeps
// its own block: one parallel region a step.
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

// The particles' kinematic state during a step is that of PairList::bodies; a step that
// publishes also writes it to the particle store, with each particle's net force and each
// entry's force (what callers read).  A run of steps publishes at its last step only, and
// before a list rebuild (publish_particle_state), so the steps between write less.

/// Evaluates every wall contact and every pair contact at the bodies' positions (the wall
/// entries' results stored per entry), sums each particle's force (pairs + walls +
/// gravity) and integrates the particles over one step, all in one parallel region; then
/// fills each wall's force, per-segment and per-vertex results, and (every step) the
/// chunks' net forces.  With `publish`, also writes the state, particles.force_N_per_m /
/// torque_N and the entries' forces.  Returns
/// the largest squared displacement since the lists were built [m^2].
double compute_forces_and_integrate(const ContactModel& model, const ContactParameterTable& table,
                                    const IntegrationParams& integration, int n_threads,
                                    bool publish, ParticleStore& particles, PairList& pairs,
                                    std::span<Wall> walls, WallContactList& wall_contacts);

/// Writes the bodies' positions, velocities and spins to the particle store.
void publish_particle_state(const PairList& pairs, ParticleStore& particles) noexcept;

}  // namespace hgmf::dem
