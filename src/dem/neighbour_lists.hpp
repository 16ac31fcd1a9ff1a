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

/// Half Verlet list of particle pairs in compressed rows (CSR).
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
  std::vector<Vec2> force_N_per_m;            ///< last total contact force on i (j gets minus this)
  std::vector<double> normal_force_N_per_m;   ///< last normal force (0: not touching)
  std::vector<double> torque_i_N;             ///< last torque on i [N m/m]
  std::vector<double> torque_j_N;             ///< last torque on j
  std::vector<std::uint32_t> reverse_offset;  ///< n_particles + 1; entries where p is the partner
  std::vector<std::uint32_t> reverse_entry;   ///< entry indices, increasing

  [[nodiscard]] std::size_t n_entries() const noexcept { return partner.size(); }
};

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
/// positions with cells at least 2 r_max + skin wide.
void build_pair_list(const ParticleStore& particles, const CellGrid& grid, double skin_m,
                     PairList& list);

/// Builds the wall list (topology only).
void build_wall_list(const ParticleStore& particles, const CellGrid& grid,
                     std::span<const Wall> walls, double skin_m, WallContactList& list);

/// Copies the springs of `old_list` into `new_list` for the pairs present in both.
/// old_ids: particle id of each old index (before any reordering); the new list is indexed
/// by `particles` (after reordering).
void transfer_pair_history(const PairList& old_list, std::span<const ParticleId> old_ids,
                           const ParticleStore& particles, PairList& new_list);
void transfer_wall_history(const WallContactList& old_list, std::span<const ParticleId> old_ids,
                           const ParticleStore& particles, WallContactList& new_list);

}  // namespace hgmf::dem
