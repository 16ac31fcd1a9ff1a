#include "material/sheet_material.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"
#include "material/yield_locus.hpp"

namespace hgmf::material {

double SheetMaterial::youngs_modulus_Pa(const double temperature_C) const noexcept {
  constexpr double t_low = 20.0;
  constexpr double t_high = 300.0;
  const double slope = (youngs_modulus_300C_Pa - youngs_modulus_20C_Pa) / (t_high - t_low);
  return youngs_modulus_20C_Pa + slope * (temperature_C - t_low);
}

double SheetMaterial::r_value(const double temperature_C) const noexcept {
  return r_slope_per_C * temperature_C + r_intercept;
}

double SheetMaterial::flow_stress_Pa(const double eq_plastic_strain, const double strain_rate_per_s,
                                     const double temperature_C) const {
  return flow.flow_stress_Pa(eq_plastic_strain, strain_rate_per_s, temperature_C,
                             youngs_modulus_Pa(temperature_C));
}

double SheetMaterial::hardening_modulus_Pa(const double eq_plastic_strain,
                                           const double strain_rate_per_s,
                                           const double temperature_C) const {
  return flow.hardening_modulus_Pa(eq_plastic_strain, strain_rate_per_s, temperature_C,
                                   youngs_modulus_Pa(temperature_C));
}

FlowCurveSlice SheetMaterial::flow_at(const double strain_rate_per_s,
                                      const double temperature_C) const noexcept {
  return flow.at(strain_rate_per_s, temperature_C, youngs_modulus_Pa(temperature_C));
}

void validate(const SheetMaterial& material) {
  const auto require = [](const bool ok, const char* what, const double value) {
    if (!ok) throw InputError(fmt::format("sheet material: {}, got {}", what, value));
  };
  require(std::isfinite(material.youngs_modulus_20C_Pa) && material.youngs_modulus_20C_Pa > 0.0,
          "Young's modulus at 20 degC must be > 0 Pa", material.youngs_modulus_20C_Pa);
  require(std::isfinite(material.youngs_modulus_300C_Pa) && material.youngs_modulus_300C_Pa > 0.0,
          "Young's modulus at 300 degC must be > 0 Pa", material.youngs_modulus_300C_Pa);
  require(material.poisson_ratio > -1.0 && material.poisson_ratio < 0.5,
          "Poisson's ratio must be in (-1, 0.5)", material.poisson_ratio);
  require(std::isfinite(material.density_kg_per_m3) && material.density_kg_per_m3 > 0.0,
          "density must be > 0 kg/m^3", material.density_kg_per_m3);
  require(std::isfinite(material.r_slope_per_C), "the r slope must be finite",
          material.r_slope_per_C);
  require(std::isfinite(material.r_intercept), "the r intercept must be finite",
          material.r_intercept);
  require(material.yield.exponent >= min_yield_exponent &&
              material.yield.exponent <= max_yield_exponent,
          "the yield function's exponent must be in [2, 16]", material.yield.exponent);
  require(
      material.yield.biaxial_yield_ratio > 0.0 && std::isfinite(material.yield.biaxial_yield_ratio),
      "the biaxial yield ratio must be > 0", material.yield.biaxial_yield_ratio);
}

bool initial_yield_is_usable(const SheetMaterial& material, const double strain_rate_per_s,
                             const double temperature_C) noexcept {
  if (material.flow.kind() != FlowCurve::Kind::power_law) return true;
  const double eps0 = material.flow.initial_yield_strain(strain_rate_per_s, temperature_C,
                                                         material.youngs_modulus_Pa(temperature_C));
  if (!(eps0 > 0.0 && eps0 <= 1.0)) return false;
  const FlowValue first = material.flow_at(strain_rate_per_s, temperature_C).evaluate(0.0);
  return first.stress_Pa > 0.0 && std::isfinite(first.stress_Pa) && std::isfinite(first.slope_Pa);
}

void check_at_temperature(const SheetMaterial& material, const double temperature_C) {
  const double r = material.r_value(temperature_C);
  try {
    (void)make_yield_locus(material.yield, r);
  } catch (const InputError& error) {
    throw InputError(
        fmt::format("sheet material: r = r_slope * t + r_intercept = {} at {} degC; {}", r,
                    temperature_C, error.detail()));
  }
  const double youngs_modulus = material.youngs_modulus_Pa(temperature_C);
  if (!(youngs_modulus > 0.0)) {
    throw InputError(fmt::format(
        "sheet material: Young's modulus {} Pa at {} degC (linear through the 20 and 300 degC "
        "values) must be > 0",
        youngs_modulus, temperature_C));
  }
  if (material.flow.kind() == FlowCurve::Kind::power_law) {
    const double floor = material.flow.power_law_parameters().strain_rate_floor_per_s;
    if (!initial_yield_is_usable(material, floor, temperature_C)) {
      throw InputError(fmt::format(
          "sheet material: the flow law's initial yield strain eps0 (E eps0 = sigma(eps0)) is {} "
          "at {} degC: no usable first yield (eps0 must be in (0, 1]); check K, n and E",
          material.flow.initial_yield_strain(floor, temperature_C, youngs_modulus), temperature_C));
    }
  }
}

}  // namespace hgmf::material
