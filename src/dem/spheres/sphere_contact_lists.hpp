#pragma once
// Verlet lists with a skin for spheres, built from the cell grid, and the contact history
// they own (the 3D twin of neighbour_lists.hpp).  A pair (i, j), i < j by index, is listed
// when the gap between the spheres is below the skin; a sphere and a plane wall when the gap
// between them is.  The lists stay valid until a sphere has moved half a skin (or a wall,
// with the spheres, a skin; SphereSystem checks).  Each entry keeps the contact's shear
// spring as a vector [N] (turned with the contact frame by contact_history.hpp) and what the
// force stage wrote for it in the last step.  The particles then gather their entries in a
// fixed order (sphere_force_stage.hpp), so the result does not depend on the thread count.
// On a rebuild the springs are carried over by particle id (and wall and segment index).
// In a periodic sector (periodic_sector.hpp) an entry may pair a sphere with an image of its
// partner: it records the turns s, and its spring is kept in the owner's frame.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "dem/particle_store.hpp"
#include "dem/spheres/periodic_sector.hpp"
#include "dem/spheres/plane_wall.hpp"
#include "dem/spheres/revolved_wall.hpp"
#include "dem/spheres/sphere_cell_grid.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem {

/// Half Verlet list of sphere pairs in compressed rows (CSR), rows in index order, each row's
/// partners in increasing index order (then by turns).
struct SpherePairList {
  std::vector<std::uint32_t> offset;        ///< n_spheres + 1; entries of i: offset[i]..offset[i+1]
  std::vector<std::uint32_t> owner;         ///< i of each entry
  std::vector<std::uint32_t> partner;       ///< j > i
  std::vector<double> sqrt_effective_mass;  ///< sqrt(m_i m_j / (m_i + m_j)) [sqrt(kg)]
  /// The owner sees the partner at R(s Theta) x_partner (0 without a periodic sector).  The
  /// entry's spring, force and owner torque are in the owner's frame; its partner torque in
  /// the partner's.
  std::vector<std::int8_t> turns;
  /// The transposed rows: for each sphere, the entries where it is the partner, in entry
  /// order (partner_entries[partner_offset[j]..partner_offset[j+1]]).
  std::vector<std::uint32_t> partner_offset;
  std::vector<std::uint32_t> partner_entries;
  std::vector<std::uint32_t> partner_slot;  ///< each entry's place in partner_entries
  // History and results, per entry.
  std::vector<Vec3> shear_N;  ///< shear spring force on the owner (history)
  std::vector<Vec3> force_N;  ///< last total contact force on the owner (the partner: minus)
  std::vector<double> normal_force_N;  ///< last normal force (0: not touching)
  std::vector<Vec3> owner_torque_N_m;  ///< last torque of the contact force on the owner
  /// What an entry's partner gathers, kept in the partner rows' order (partner_share[t] for
  /// the entry partner_entries[t]) so that the partner reads its shares in one sweep instead
  /// of entries scattered over the list.
  struct PartnerShare {
    Vec3 force_on_owner_N;  ///< force_N turned into the partner's frame (it takes minus this)
    Vec3 torque_N_m;        ///< torque of the contact force on the partner, in its frame
  };
  std::vector<PartnerShare> partner_share;

  [[nodiscard]] std::size_t n_entries() const noexcept { return partner.size(); }
};

/// Sphere-wall candidates, one entry per (sphere, wall, segment), sorted by sphere, wall and
/// segment (a plane has one segment, 0).  One list for the planes, one for the revolved walls.
struct SphereWallList {
  std::vector<std::uint32_t> offset;  ///< n_spheres + 1
  std::vector<std::uint32_t> sphere;
  std::vector<std::uint32_t> wall;
  std::vector<std::uint32_t> segment;
  std::vector<double> parameter;  ///< the contact's place along its segment, last step (0..1)
  std::vector<Vec3> shear_N;      ///< history
  std::vector<Vec3> force_N;      ///< last force on the sphere
  std::vector<double> normal_force_N;
  std::vector<Vec3> torque_N_m;

  [[nodiscard]] std::size_t n_entries() const noexcept { return sphere.size(); }
};

/// Builds the pair list (topology, effective masses; springs zero).  The grid must bin the
/// current positions with cells at least 2 r_max + skin wide: the spheres' alone, or, in a
/// periodic sector, images->position_m (the spheres and their images).  A pair met through
/// an image is listed once, under its lower index.  Throws RunError where a sphere is within
/// reach of its own image (the sector is narrower than a bead there).
void build_sphere_pair_list(const SphereStore& spheres, const SphereCellGrid& grid, double skin_m,
                            SpherePairList& list, const PeriodicSector* sector = nullptr,
                            const SectorImages* images = nullptr);

/// Builds the plane-wall list (topology; springs zero).
void build_sphere_wall_list(const SphereStore& spheres, std::span<const PlaneWall> walls,
                            double skin_m, SphereWallList& list);
/// Builds the revolved-wall list: the 2D broad phase (wall_candidates.hpp) on the spheres'
/// meridian points.
void build_sphere_revolved_wall_list(const SphereStore& spheres,
                                     std::span<const RevolvedWall> walls, double skin_m,
                                     SphereWallList& list);

/// Copies the springs of `old_list` into `new_list` for the pairs present in both.
/// old_ids: sphere id of each old index; the new list is indexed by `spheres`.  A pair whose
/// owner and partner swapped gets the spring with its sign turned (it is the force on the
/// owner).  Through an image the new owner's frame is the old partner's: the spring becomes
/// -R(-s Theta) of the old one and the turns -s.
void transfer_sphere_pair_history(const SpherePairList& old_list,
                                  std::span<const ParticleId> old_ids, const SphereStore& spheres,
                                  SpherePairList& new_list, const PeriodicSector* sector = nullptr);
void transfer_sphere_wall_history(const SphereWallList& old_list,
                                  std::span<const ParticleId> old_ids, const SphereStore& spheres,
                                  SphereWallList& new_list);

/// The spheres at old index p were turned by R(wraps[p] Theta) back into the sector: the old
/// lists' entries are rewritten to match before their springs are carried over.  An entry
/// (i, k, s) becomes (i, k, s + w_i - w_k) with its spring turned by R(w_i Theta) (it is in
/// i's frame); a wall entry's spring turns with its sphere.
void turn_history_with_wraps(const PeriodicSector& sector, std::span<const std::int8_t> wraps,
                             SpherePairList& pairs, std::span<SphereWallList* const> wall_lists);

}  // namespace hgmf::dem
