#pragma once
// Mixing of body parameters into contact parameters, done once per material pair (or per
// particle-wall contact) outside the contact loop.  The rules are those of docs/dem.md:
// stiffnesses in series, the smaller particle friction, the wall's own friction.
#include <cstddef>
#include <span>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/damping.hpp"
#include "dem/material.hpp"

namespace hgmf::dem {

struct ContactParameterTable {
  std::size_t n_materials = 0;
  std::vector<Material> materials;
  DampingParams damping{};
  std::vector<PreparedLinearContact> linear;  ///< n_materials^2, row-major
  std::vector<HertzMindlinParams> hertz;      ///< n_materials^2, effective radius left 0

  [[nodiscard]] const PreparedLinearContact& linear_pair(const std::size_t a,
                                                         const std::size_t b) const noexcept {
    return linear[a * n_materials + b];
  }
  [[nodiscard]] const HertzMindlinParams& hertz_pair(const std::size_t a,
                                                     const std::size_t b) const noexcept {
    return hertz[a * n_materials + b];
  }
};

/// The mixing rules on the two bodies' numbers, for disks (stiffnesses per metre of depth,
/// N/m^2) and spheres (N/m) alike: the 2D and 3D parameter functions below and in
/// spheres/sphere_contact_parameters.hpp only pick the numbers out of their materials.
struct BodyStiffness {
  double normal = 0.0;
  double shear = 0.0;
};
struct BodyElasticity {
  double youngs_modulus_Pa = 0.0;
  double poisson_ratio = 0.0;
};
[[nodiscard]] inline LinearContactParams mix_linear_contact(const BodyStiffness a,
                                                            const BodyStiffness b,
                                                            const double friction,
                                                            const DampingParams& damping) noexcept {
  return {series_stiffness(a.normal, b.normal),
          series_stiffness(a.shear, b.shear),
          friction,
          damping.normal_damping_ratio,
          damping.shear_damping_ratio,
          damping.dashpot_tension_cutoff};
}
/// effective_radius_m: R* (0 where the contact sets it from the two radii).
[[nodiscard]] inline HertzMindlinParams mix_hertz_contact(const BodyElasticity a,
                                                          const BodyElasticity b,
                                                          const double effective_radius_m,
                                                          const double friction,
                                                          const DampingParams& damping) noexcept {
  return {hertz_effective_modulus(a.youngs_modulus_Pa, a.poisson_ratio, b.youngs_modulus_Pa,
                                  b.poisson_ratio),
          mindlin_effective_shear_modulus(a.youngs_modulus_Pa, a.poisson_ratio, b.youngs_modulus_Pa,
                                          b.poisson_ratio),
          effective_radius_m,
          friction,
          damping.normal_damping_ratio,
          damping.shear_damping_ratio,
          damping.dashpot_tension_cutoff};
}

[[nodiscard]] ContactParameterTable make_contact_parameter_table(
    std::span<const Material> materials, const DampingParams& damping);

[[nodiscard]] LinearContactParams linear_pair_params(const Material& a, const Material& b,
                                                     const DampingParams& damping) noexcept;
[[nodiscard]] LinearContactParams linear_wall_params(const Material& particle,
                                                     const WallMaterial& wall,
                                                     const DampingParams& damping) noexcept;
[[nodiscard]] HertzMindlinParams hertz_pair_params(const Material& a, const Material& b,
                                                   const DampingParams& damping) noexcept;
/// Particle against a flat wall: R* = particle radius.
[[nodiscard]] HertzMindlinParams hertz_wall_params(const Material& particle,
                                                   const WallMaterial& wall,
                                                   double particle_radius_m,
                                                   const DampingParams& damping) noexcept;

}  // namespace hgmf::dem
