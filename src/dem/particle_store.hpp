#pragma once
// Structure-of-arrays particle storage (style R2).  The hot block (positions, velocities,
// spins, forces) is what the contact loop and the integrator stream through; the cold block
// (ids, materials, the reference positions of the last neighbour-list build) is touched
// rarely.  Particles are addressed by index; indices change when the store is reordered for
// locality (DemSystem does that at list rebuilds), ids never change.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/constants.hpp"
#include "core/vec2.hpp"

namespace hgmf::dem {

using ParticleId = std::uint32_t;
using MaterialIndex = std::uint32_t;

/// Mass per metre of depth of a disk: rho pi r^2  [kg/m].
[[nodiscard]] constexpr double disk_mass_kg_per_m(const double density_kg_per_m3,
                                                  const double radius_m) noexcept {
  return density_kg_per_m3 * pi * radius_m * radius_m;
}
/// Moment of inertia per metre of depth of a disk: m r^2 / 2  [kg m].
[[nodiscard]] constexpr double disk_inertia_kg_m(const double mass_kg_per_m,
                                                 const double radius_m) noexcept {
  return 0.5 * mass_kg_per_m * radius_m * radius_m;
}

struct ParticleStore {
  // hot
  std::vector<Vec2> position_m;
  std::vector<Vec2> velocity_m_per_s;
  std::vector<double> spin_rad_per_s;
  std::vector<Vec2> force_N_per_m;  ///< unbalanced force of the last step (contacts + gravity)
  std::vector<double> torque_N;     ///< unbalanced torque of the last step [N m / m]
  std::vector<double> radius_m;
  std::vector<double> mass_kg_per_m;
  std::vector<double> inv_mass_m_per_kg;
  std::vector<double> inv_inertia;  ///< 1 / (m r^2 / 2)  [1/(kg m)]
  std::vector<MaterialIndex> material;
  // cold
  std::vector<ParticleId> id;
  std::vector<Vec2> position_at_build_m;   ///< positions when the neighbour lists were built
  std::vector<std::uint32_t> index_of_id;  ///< inverse of `id`

  [[nodiscard]] std::size_t size() const noexcept { return position_m.size(); }

  /// Appends a particle; returns its id (= the number of particles added before it).
  ParticleId add(Vec2 position_m, double radius_m, double density_kg_per_m3, MaterialIndex material,
                 Vec2 velocity_m_per_s, double spin_rad_per_s);

  /// Reorders every per-particle array: new index k holds the particle at old index
  /// new_to_old[k].  new_to_old must be a permutation of 0..size()-1.
  void permute(std::span<const std::uint32_t> new_to_old, int n_threads = 1);
};

}  // namespace hgmf::dem
