#include "dem/contact_parameters.hpp"

namespace hgmf::dem {

LinearContactParams linear_pair_params(const Material& a, const Material& b,
                                       const DampingParams& damping) noexcept {
  return mix_linear_contact({a.normal_stiffness_N_per_m2, a.shear_stiffness_N_per_m2},
                            {b.normal_stiffness_N_per_m2, b.shear_stiffness_N_per_m2},
                            contact_friction(a.friction, b.friction), damping);
}

LinearContactParams linear_wall_params(const Material& particle, const WallMaterial& wall,
                                       const DampingParams& damping) noexcept {
  return mix_linear_contact({particle.normal_stiffness_N_per_m2, particle.shear_stiffness_N_per_m2},
                            {wall.normal_stiffness_N_per_m2, wall.shear_stiffness_N_per_m2},
                            wall.friction, damping);
}

HertzMindlinParams hertz_pair_params(const Material& a, const Material& b,
                                     const DampingParams& damping) noexcept {
  return mix_hertz_contact({a.youngs_modulus_Pa, a.poisson_ratio},
                           {b.youngs_modulus_Pa, b.poisson_ratio}, 0.0,
                           contact_friction(a.friction, b.friction), damping);
}

HertzMindlinParams hertz_wall_params(const Material& particle, const WallMaterial& wall,
                                     const double particle_radius_m,
                                     const DampingParams& damping) noexcept {
  return mix_hertz_contact({particle.youngs_modulus_Pa, particle.poisson_ratio},
                           {wall.youngs_modulus_Pa, wall.poisson_ratio}, particle_radius_m,
                           wall.friction, damping);
}

ContactParameterTable make_contact_parameter_table(const std::span<const Material> materials,
                                                   const DampingParams& damping) {
  ContactParameterTable table;
  table.n_materials = materials.size();
  table.materials.assign(materials.begin(), materials.end());
  table.damping = damping;
  for (const Material& a : materials) {
    for (const Material& b : materials) {
      table.linear.push_back(prepare_linear_contact(linear_pair_params(a, b, damping)));
      table.hertz.push_back(hertz_pair_params(a, b, damping));
    }
  }
  return table;
}

}  // namespace hgmf::dem
