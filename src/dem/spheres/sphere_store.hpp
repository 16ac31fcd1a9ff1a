#pragma once
// Structure-of-arrays storage of the sphere DEM's particles (the 3D twin of
// particle_store.hpp).  The hot arrays (positions, velocities, angular velocities, forces,
// torques, radii, inverse mass and inertia) are what the force stage and the integrator
// stream through; ids, materials and the positions at the last list build are cold.
// Spheres are addressed by index, which changes when the store is reordered for locality
// (at list rebuilds); ids never change (contact history is keyed by id).
// Units: m, m/s, rad/s, N, N m, kg, kg m^2 (real 3D values, not per metre of depth).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/constants.hpp"
#include "core/vec3.hpp"
#include "dem/particle_store.hpp"

namespace hgmf::dem {

/// Mass of a sphere: (4/3) pi r^3 rho  [kg].
[[nodiscard]] constexpr double sphere_mass_kg(const double density_kg_per_m3,
                                              const double radius_m) noexcept {
  return 4.0 / 3.0 * pi * radius_m * radius_m * radius_m * density_kg_per_m3;
}
/// Moment of inertia of a solid sphere about a diameter: (2/5) m r^2  [kg m^2].
[[nodiscard]] constexpr double sphere_inertia_kg_m2(const double mass_kg,
                                                    const double radius_m) noexcept {
  return 0.4 * mass_kg * radius_m * radius_m;
}

struct SphereStore {
  // hot
  std::vector<Vec3> position_m;
  std::vector<Vec3> velocity_m_per_s;            ///< half-step velocities of the leapfrog
  std::vector<Vec3> angular_velocity_rad_per_s;  ///< half-step, like the velocities
  std::vector<Vec3> force_N;     ///< unbalanced force of the last step (contacts + gravity)
  std::vector<Vec3> torque_N_m;  ///< unbalanced torque of the last step
  std::vector<double> radius_m;
  std::vector<double> mass_kg;
  std::vector<double> inv_mass_per_kg;
  std::vector<double> inv_inertia_per_kg_m2;  ///< 1 / ((2/5) m r^2)
  std::vector<MaterialIndex> material;
  // cold
  std::vector<ParticleId> id;
  std::vector<Vec3> position_at_build_m;   ///< positions when the contact lists were built
  std::vector<std::uint32_t> index_of_id;  ///< inverse of `id`

  [[nodiscard]] std::size_t size() const noexcept { return position_m.size(); }

  /// Appends a sphere; returns its id (= the number of spheres added before it).
  ParticleId add(Vec3 position_m, double radius_m, double density_kg_per_m3, MaterialIndex material,
                 Vec3 velocity_m_per_s, Vec3 angular_velocity_rad_per_s);

  /// Reorders every per-sphere array: new index k holds the sphere at old index
  /// new_to_old[k] (a permutation of 0..size()-1).  Ids move with their spheres.
  void permute(std::span<const std::uint32_t> new_to_old);
};

}  // namespace hgmf::dem
