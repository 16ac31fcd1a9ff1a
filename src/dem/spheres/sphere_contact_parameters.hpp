#pragma once
// Mixing of sphere and wall materials into contact parameters, once per material pair (and
// per material and wall) outside the contact loop.  The rules are the 2D engine's
// (material.hpp): stiffnesses in series, the smaller particle friction, the wall's own
// friction, Hertz's E* and Mindlin's G*.  Stiffnesses in [N/m] (contact_law.hpp reads its
// N/m^2 fields as N/m for spheres).
#include <cstddef>
#include <span>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/damping.hpp"
#include "dem/spheres/sphere_material.hpp"

namespace hgmf::dem {

[[nodiscard]] LinearContactParams sphere_linear_pair_params(const SphereMaterial& a,
                                                            const SphereMaterial& b,
                                                            const DampingParams& damping) noexcept;
[[nodiscard]] LinearContactParams sphere_linear_wall_params(const SphereMaterial& sphere,
                                                            const SphereWallMaterial& wall,
                                                            const DampingParams& damping) noexcept;
/// effective_radius_m left 0: the contact sets R* = r_i r_j / (r_i + r_j).
[[nodiscard]] HertzMindlinParams sphere_hertz_pair_params(const SphereMaterial& a,
                                                          const SphereMaterial& b,
                                                          const DampingParams& damping) noexcept;
/// effective_radius_m left 0: against a plane R* is the sphere's radius.
[[nodiscard]] HertzMindlinParams sphere_hertz_wall_params(const SphereMaterial& sphere,
                                                          const SphereWallMaterial& wall,
                                                          const DampingParams& damping) noexcept;

/// The parameters of every material pair and every (material, wall), row-major.
struct SphereContactTable {
  std::size_t n_materials = 0;
  std::size_t n_walls = 0;
  std::vector<PreparedLinearContact> linear_pairs;  ///< n_materials^2
  std::vector<HertzMindlinParams> hertz_pairs;      ///< n_materials^2
  std::vector<PreparedLinearContact> linear_walls;  ///< n_materials x n_walls
  std::vector<HertzMindlinParams> hertz_walls;      ///< n_materials x n_walls
};

[[nodiscard]] SphereContactTable make_sphere_contact_table(
    std::span<const SphereMaterial> materials, std::span<const SphereWallMaterial> walls,
    const DampingParams& damping);

}  // namespace hgmf::dem
