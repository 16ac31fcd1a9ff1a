#include "dem/spheres/sphere_material.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"

namespace hgmf::dem {

namespace {

// The stiffnesses are checked here, where their unit is known; the other fields by the 2D
// materials' own checks (material.cpp), which do not depend on the dimension.
void check_stiffnesses(const double normal_N_per_m, const double shear_N_per_m) {
  const auto positive = [](const double value) { return std::isfinite(value) && value > 0.0; };
  if (!positive(normal_N_per_m)) {
    throw ParameterError<MaterialField>(
        MaterialField::normal_stiffness,
        fmt::format("the normal stiffness must be > 0 N/m, got {}", normal_N_per_m));
  }
  if (!positive(shear_N_per_m)) {
    throw ParameterError<MaterialField>(
        MaterialField::shear_stiffness,
        fmt::format("the shear stiffness must be > 0 N/m, got {}", shear_N_per_m));
  }
}

}  // namespace

void validate(const SphereMaterial& material) {
  check_stiffnesses(material.normal_stiffness_N_per_m, material.shear_stiffness_N_per_m);
  validate(Material{material.normal_stiffness_N_per_m, material.shear_stiffness_N_per_m,
                    material.friction, material.density_kg_per_m3, material.youngs_modulus_Pa,
                    material.poisson_ratio});
}

void validate(const SphereWallMaterial& material) {
  check_stiffnesses(material.normal_stiffness_N_per_m, material.shear_stiffness_N_per_m);
  validate(WallMaterial{material.normal_stiffness_N_per_m, material.shear_stiffness_N_per_m,
                        material.friction, material.youngs_modulus_Pa, material.poisson_ratio});
}

}  // namespace hgmf::dem
