#include "dem/spheres/sphere_store.hpp"

#include "core/check.hpp"
#include "dem/permutation.hpp"

namespace hgmf::dem {

ParticleId SphereStore::add(const Vec3 position, const double radius, const double density,
                            const MaterialIndex material_index, const Vec3 velocity,
                            const Vec3 angular_velocity) {
  const auto new_id = static_cast<ParticleId>(size());
  const double mass = sphere_mass_kg(density, radius);
  position_m.push_back(position);
  velocity_m_per_s.push_back(velocity);
  angular_velocity_rad_per_s.push_back(angular_velocity);
  force_N.push_back({});
  torque_N_m.push_back({});
  radius_m.push_back(radius);
  mass_kg.push_back(mass);
  inv_mass_per_kg.push_back(1.0 / mass);
  inv_inertia_per_kg_m2.push_back(1.0 / sphere_inertia_kg_m2(mass, radius));
  material.push_back(material_index);
  id.push_back(new_id);
  position_at_build_m.push_back(position);
  index_of_id.push_back(new_id);
  return new_id;
}

void SphereStore::permute(const std::span<const std::uint32_t> new_to_old) {
  HGMF_ASSERT(new_to_old.size() == size());
  const std::vector<std::uint32_t> moved = apply_permutation_to_all(
      new_to_old, 1, position_m, velocity_m_per_s, angular_velocity_rad_per_s, force_N, torque_N_m,
      radius_m, mass_kg, inv_mass_per_kg, inv_inertia_per_kg_m2, material, id, position_at_build_m);
  for (const std::uint32_t k : moved) index_of_id[id[k]] = k;
}

}  // namespace hgmf::dem
