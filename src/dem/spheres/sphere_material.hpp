#pragma once
// Materials of the sphere DEM.  The same quantities as dem::Material and dem::WallMaterial,
// in 3D units: a sphere contact's stiffness is a force per metre of overlap [N/m] (a disk's
// is per metre of depth too, [N/m^2]), so the two are kept as separate types and a value
// of one is never read as the other.  How the source's 2D stiffnesses map onto these is a
// calibration (docs/dem.md, "Sphere engine"), not a conversion.
#include "dem/material.hpp"

namespace hgmf::dem {

/// One sphere material.  No defaults (the caller sets every field).
struct SphereMaterial {
  double normal_stiffness_N_per_m{};  ///< body stiffness kn; a contact takes two in series
  double shear_stiffness_N_per_m{};   ///< body stiffness ks
  double friction{};                  ///< Coulomb coefficient mu [-]
  double density_kg_per_m3{};         ///< sphere mass = (4/3) pi r^3 rho
  double youngs_modulus_Pa{};         ///< E, used by the Hertz-Mindlin option only
  double poisson_ratio{};             ///< nu, used by the Hertz-Mindlin option only
};

/// A wall's own stiffness and friction for spheres: the sphere-wall contact takes the
/// sphere's and the wall's stiffness in series and the wall's friction (as in 2D).
struct SphereWallMaterial {
  double normal_stiffness_N_per_m{};
  double shear_stiffness_N_per_m{};
  double friction{};
  double youngs_modulus_Pa{};  ///< Hertz-Mindlin option
  double poisson_ratio{};      ///< Hertz-Mindlin option
};

/// Throw ParameterError<MaterialField> for a stiffness, density or modulus <= 0, a negative
/// friction or a Poisson ratio outside [0, 0.5) (the checks of the 2D materials).
void validate(const SphereMaterial& material);
void validate(const SphereWallMaterial& material);

}  // namespace hgmf::dem
