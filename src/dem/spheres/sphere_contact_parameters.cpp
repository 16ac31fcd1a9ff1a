#include "dem/spheres/sphere_contact_parameters.hpp"

#include "dem/contact_parameters.hpp"

namespace hgmf::dem {

LinearContactParams sphere_linear_pair_params(const SphereMaterial& a, const SphereMaterial& b,
                                              const DampingParams& damping) noexcept {
  return mix_linear_contact({a.normal_stiffness_N_per_m, a.shear_stiffness_N_per_m},
                            {b.normal_stiffness_N_per_m, b.shear_stiffness_N_per_m},
                            contact_friction(a.friction, b.friction), damping);
}

LinearContactParams sphere_linear_wall_params(const SphereMaterial& sphere,
                                              const SphereWallMaterial& wall,
                                              const DampingParams& damping) noexcept {
  return mix_linear_contact({sphere.normal_stiffness_N_per_m, sphere.shear_stiffness_N_per_m},
                            {wall.normal_stiffness_N_per_m, wall.shear_stiffness_N_per_m},
                            wall.friction, damping);
}

HertzMindlinParams sphere_hertz_pair_params(const SphereMaterial& a, const SphereMaterial& b,
                                            const DampingParams& damping) noexcept {
  return mix_hertz_contact({a.youngs_modulus_Pa, a.poisson_ratio},
                           {b.youngs_modulus_Pa, b.poisson_ratio}, 0.0,
                           contact_friction(a.friction, b.friction), damping);
}

HertzMindlinParams sphere_hertz_wall_params(const SphereMaterial& sphere,
                                            const SphereWallMaterial& wall,
                                            const DampingParams& damping) noexcept {
  return mix_hertz_contact({sphere.youngs_modulus_Pa, sphere.poisson_ratio},
                           {wall.youngs_modulus_Pa, wall.poisson_ratio}, 0.0, wall.friction,
                           damping);
}

SphereContactTable make_sphere_contact_table(const std::span<const SphereMaterial> materials,
                                             const std::span<const SphereWallMaterial> walls,
                                             const DampingParams& damping) {
  SphereContactTable table;
  table.n_materials = materials.size();
  table.n_walls = walls.size();
  for (const SphereMaterial& a : materials) {
    for (const SphereMaterial& b : materials) {
      table.linear_pairs.push_back(
          prepare_linear_contact(sphere_linear_pair_params(a, b, damping)));
      table.hertz_pairs.push_back(sphere_hertz_pair_params(a, b, damping));
    }
    for (const SphereWallMaterial& w : walls) {
      table.linear_walls.push_back(
          prepare_linear_contact(sphere_linear_wall_params(a, w, damping)));
      table.hertz_walls.push_back(sphere_hertz_wall_params(a, w, damping));
    }
  }
  return table;
}

}  // namespace hgmf::dem
