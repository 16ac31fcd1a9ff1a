#pragma once
// The fields of the material module's parameter structs (SheetMaterial with its
// PowerFlowLaw), as validate() names them in a ParameterError (core/errors.hpp); io maps
// them to case keys.
namespace hgmf::material {

enum class SheetMaterialField {
  youngs_modulus_20C,
  youngs_modulus_300C,
  poisson_ratio,
  density,
  r_slope,
  r_intercept,
  strength_coefficient,
  hardening_exponent,
  rate_sensitivity,
  thermal_softening,
  strain_rate_floor,
  flow_table,
  yield_function,
  yield_exponent,
  biaxial_yield_ratio,
  temperature,  ///< the temperature the material is checked at (not a member)
  strain_rate,  ///< the strain rate it is checked at (not a member)
  count
};

}  // namespace hgmf::material
