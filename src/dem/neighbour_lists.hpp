#pragma once
// Stage 2: Verlet lists with a skin, built from the cell grid, and the contact history they
// own.  A pair (i, j), i < j by index, is listed when the gap between the disks is below the
// skin; the lists stay valid until some particle has moved half a skin (or a wall has moved
// enough, see DemSystem).  Each list entry carries the contact's shear spring (its history)
// and the contact force of the last step, so the force stage writes each contact once and
// the integrator gathers, per particle, in a fixed order: the result does not depend on the
// number of threads (style R6).  On a rebuild the springs are carried over by particle id,
// so reordering the particles does not lose history.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "dem/cell_list.hpp"
#include "dem/particle_store.hpp"
#include "dem/wall.hpp"

namespace hgmf::dem {

/// Particles per chunk of the force stage's sweep, and of its net-force sums.
inline constexpr std::size_t net_force_chunk = 64;

/// A contribution to a particle's force as the force stage writes and sums it: one 32-byte
/// record (force x, force y [N/m], torque [N m/m], and a lane not summed).
struct alignas(32) PairForce {
  double lane[4] = {0.0, 0.0, 0.0, 0.0};
};

/// The kinematic state of a particle as the force stage gathers it for a pair, in one cache
/// line: x, y [m], vx, vy [m/s], spin [rad/s], radius [m], 1/m, 1/I.  A copy of the particle
/// store's, made at each list build and kept up to date by the integration.
struct alignas(64) BodyState {
  double lane[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
};

/// Half Verlet list of particle pairs in compressed rows (CSR), with what the force stage
/// needs to sum each particle's force in a fixed order (force_stage.hpp).
struct PairList {
  std::vector<std::uint32_t> offset;   ///< n_particles + 1; entries of i: offset[i]..offset[i+1]
  std::vector<std::uint32_t> owner;    ///< i of each entry (the row it sits in)
  std::vector<std::uint32_t> partner;  ///< j > i
  std::vector<double> sqrt_effective_mass;  ///< sqrt(m_i m_j / (m_i + m_j)), fixed per pair
  /// History: the shear spring force on i as a component along the contact's tangent
  /// t = perp(n), n from i to j.  Kept in the contact's own frame it turns with the contact
  /// exactly (in 2D this is Luding's rotation, with no rounding drift), and it is the same
  /// number seen from either particle (swapping i and j flips both the force and t).
  std::vector<double> shear_N_per_m;
  std::vector<Vec2> force_N_per_m;           ///< last total contact force on i (j gets minus this)
  std::vector<double> normal_force_N_per_m;  ///< last normal force (0: not touching)

  // The force stage's layout (neighbour_lists.cpp builds it, force_stage.cpp uses it).
  /// The largest partner - owner index difference (0 when empty): how far a particle's
  /// entries reach in index space, which bounds the entries that cross a block boundary.
  std::uint32_t max_index_reach = 0;
  /// Every particle sums its contributions from slots_per_particle slots (the largest
  /// number of entries of one particle): first one per entry where it is the partner (in
  /// entry order), then one per entry it owns (in entry order), then padding that adds
  /// nothing (-0.0, the exact identity of floating-point addition).  Summing the slots in
  /// order is then the order of force_stage.hpp, in a loop of fixed length.  The slots live
  /// in a ring of ring_particles particles (a power of two, more than max_index_reach plus
  /// a sweep chunk): particle p uses the ring's row p mod ring_particles, which it frees when
  /// it is integrated, so the records stay in the core's cache.
  std::uint32_t slots_per_particle = 1;
  std::uint32_t ring_particles = 1;
  std::vector<std::uint32_t> own_slot;      ///< per entry: its owner's slot of it in the ring
  std::vector<std::uint32_t> partner_slot;  ///< per entry: its partner's slot of it
  std::vector<BodyState> bodies;            ///< per particle, see BodyState
  /// Workspace of the force stage: a ring per thread, and per thread the records of the
  /// entries it evaluates before the others (kept until its sweep reaches them).
  std::vector<std::vector<PairForce>> rings;
  /// Per chunk of net_force_chunk particles (by index), the sum of their net forces [N/m]
  /// at the last step (force_stage.hpp), in index order within the chunk.
  std::vector<Vec2> chunk_net_force_N_per_m;
  std::vector<std::vector<PairForce>> early_records;

  [[nodiscard]] std::size_t n_entries() const noexcept { return partner.size(); }
};

/// Copies a particle's state into its BodyState.
void copy_body_state(const ParticleStore& particles, std::size_t p, BodyState& body) noexcept;

/// Particle-wall candidates, one entry per (particle, wall, segment), sorted by particle.
struct WallContactList {
  std::vector<std::uint32_t> offset;  ///< n_particles + 1
  std::vector<std::uint32_t> particle;
  std::vector<std::uint32_t> wall;
  std::vector<std::uint32_t> segment;
  std::vector<Vec2> shear_N_per_m;  ///< history
  std::vector<Vec2> force_N_per_m;  ///< last force on the particle
  std::vector<double> normal_force_N_per_m;
  std::vector<double> torque_N;
  std::vector<Vec2> contact_point_m;  ///< closest wall point of the last step
  std::vector<double> parameter;      ///< its position along the segment (0..1)

  [[nodiscard]] std::size_t n_entries() const noexcept { return particle.size(); }
};

/// Builds the pair list (topology only; springs zero).  The grid must bin the current
/// positions with cells at least 2 r_max + skin wide.  The list is the same for any
/// `n_threads`.
void build_pair_list(const ParticleStore& particles, const CellGrid& grid, double skin_m,
                     PairList& list, int n_threads = 1);

/// Builds the wall list (topology only).
void build_wall_list(const ParticleStore& particles, const CellGrid& grid,
                     std::span<const Wall> walls, double skin_m, WallContactList& list);

/// Copies the springs of `old_list` into `new_list` for the pairs present in both.
/// old_ids: particle id of each old index (before any reordering); the new list is indexed
/// by `particles` (after reordering).
void transfer_pair_history(const PairList& old_list, std::span<const ParticleId> old_ids,
                           const ParticleStore& particles, PairList& new_list, int n_threads = 1);
void transfer_wall_history(const WallContactList& old_list, std::span<const ParticleId> old_ids,
                           const ParticleStore& particles, WallContactList& new_list);

}  // namespace hgmf::dem
