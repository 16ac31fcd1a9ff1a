#pragma once
// Stages 3 and 4: narrow phase and contact law over the Verlet lists.  Each list entry gets
// its contact force written once (pairs in parallel over i, walls in parallel over
// entries); the per-wall sums are then made serially in entry order.  The contact model is
// resolved once per call (std::visit), so each law runs its own loop (style R4).
#include <span>

#include "dem/contact_law.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/neighbour_lists.hpp"
#include "dem/particle_store.hpp"
#include "dem/wall.hpp"

namespace hgmf::dem {

void compute_pair_forces(const ContactModel& model, const ContactParameterTable& table,
                         const ParticleStore& particles, double time_step_s, int n_threads,
                         PairList& list);

/// Also fills each wall's force, per-segment and per-vertex results.
void compute_wall_forces(const ContactModel& model, const ContactParameterTable& table,
                         const ParticleStore& particles, double time_step_s, int n_threads,
                         std::span<Wall> walls, WallContactList& list);

}  // namespace hgmf::dem
