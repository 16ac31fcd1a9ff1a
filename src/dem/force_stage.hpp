#pragma once
// Stages 3 to 5: narrow phase and contact law over the Verlet lists, force accumulation
// and integration.  The contact model is resolved once per call (std::visit), so each law
// runs its own loop (style R4).
//
// Determinism for any number of threads (style R6): particle p's force is always summed in
// one order, gravity, then its pair contacts as partner (from smaller indices, in entry
// order), then its own entries, then its wall entries.  With T threads the particles are
// cut into T contiguous index blocks (the particles are sorted along the cell grid, so a
// block is a slab of space).  Phase A: the few contacts whose partner lies in a later block
// are evaluated and stored.  Phase B, each thread in its own block: every particle starts
// from gravity plus the stored contributions of earlier blocks, then the block's contacts
// are evaluated once and added to both particles at once; a particle whose own entries are
// done has received everything, so it is integrated at once (no later contact in the block
// reads it).  With one thread phase A is empty.  Either way the additions happen in the
// order above, so 1 and N threads agree bit for bit.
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
