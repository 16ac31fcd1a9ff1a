#include "dem/particle_store.hpp"

#include "core/check.hpp"
#include "dem/permutation.hpp"

namespace hgmf::dem {

ParticleId ParticleStore::add(const Vec2 position, const double radius,
                              const double density_kg_per_m3, const MaterialIndex material_index,
                              const Vec2 velocity, const double spin) {
  const auto new_id = static_cast<ParticleId>(size());
  const double mass = disk_mass_kg_per_m(density_kg_per_m3, radius);
  position_m.push_back(position);
  velocity_m_per_s.push_back(velocity);
  spin_rad_per_s.push_back(spin);
  force_N_per_m.push_back({});
  torque_N.push_back(0.0);
  radius_m.push_back(radius);
  mass_kg_per_m.push_back(mass);
  inv_mass_m_per_kg.push_back(1.0 / mass);
  inv_inertia.push_back(1.0 / disk_inertia_kg_m(mass, radius));
  material.push_back(material_index);
  id.push_back(new_id);
  position_at_build_m.push_back(position);
  index_of_id.push_back(new_id);
  return new_id;
}

void ParticleStore::permute(const std::span<const std::uint32_t> new_to_old, const int n_threads) {
  HGMF_ASSERT(new_to_old.size() == size());
  const std::vector<std::uint32_t> moved = apply_permutation_to_all(
      new_to_old, n_threads, position_m, velocity_m_per_s, spin_rad_per_s, force_N_per_m, torque_N,
      radius_m, mass_kg_per_m, inv_mass_m_per_kg, inv_inertia, material, id, position_at_build_m);
  for (const std::uint32_t k : moved) index_of_id[id[k]] = k;
}

}  // namespace hgmf::dem
