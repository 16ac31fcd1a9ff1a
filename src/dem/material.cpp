#include "dem/material.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace hgmf::dem {

namespace {

void require(const bool ok, const MaterialField field, const std::string& what) {
  if (!ok) throw ParameterError<MaterialField>(field, what);
}

bool positive(const double value) { return std::isfinite(value) && value > 0.0; }

/// The checks that particles and walls share.
void check_contact_values(const double normal_stiffness, const double shear_stiffness,
                          const double friction, const double youngs_modulus,
                          const double poisson_ratio) {
  require(positive(normal_stiffness), MaterialField::normal_stiffness,
          fmt::format("the normal stiffness must be > 0 N/m^2, got {}", normal_stiffness));
  require(positive(shear_stiffness), MaterialField::shear_stiffness,
          fmt::format("the shear stiffness must be > 0 N/m^2, got {}", shear_stiffness));
  require(std::isfinite(friction) && friction >= 0.0, MaterialField::friction,
          fmt::format("the friction must be >= 0, got {}", friction));
  require(positive(youngs_modulus), MaterialField::youngs_modulus,
          fmt::format("Young's modulus must be > 0 Pa, got {}", youngs_modulus));
  require(poisson_ratio >= 0.0 && poisson_ratio < 0.5, MaterialField::poisson_ratio,
          fmt::format("Poisson's ratio must be in [0, 0.5), got {}", poisson_ratio));
}

}  // namespace

void validate(const Material& material) {
  check_contact_values(material.normal_stiffness_N_per_m2, material.shear_stiffness_N_per_m2,
                       material.friction, material.youngs_modulus_Pa, material.poisson_ratio);
  require(positive(material.density_kg_per_m3), MaterialField::density,
          fmt::format("the density must be > 0 kg/m^3, got {}", material.density_kg_per_m3));
}

void validate(const WallMaterial& material) {
  check_contact_values(material.normal_stiffness_N_per_m2, material.shear_stiffness_N_per_m2,
                       material.friction, material.youngs_modulus_Pa, material.poisson_ratio);
}

}  // namespace hgmf::dem
