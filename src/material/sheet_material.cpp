#include "material/sheet_material.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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

bool initial_yield_is_usable(const SheetMaterial& material, const double strain_rate_per_s,
                             const double temperature_C) noexcept {
  if (material.flow.kind() != FlowCurve::Kind::power_law) return true;
  const double eps0 = material.flow.initial_yield_strain(strain_rate_per_s, temperature_C,
                                                         material.youngs_modulus_Pa(temperature_C));
  if (!(eps0 > 0.0 && eps0 <= 1.0)) return false;
  const FlowValue first = material.flow_at(strain_rate_per_s, temperature_C).evaluate(0.0);
  return first.stress_Pa > 0.0 && std::isfinite(first.stress_Pa) && std::isfinite(first.slope_Pa);
}

void validate(const SheetMaterial& material, const std::span<const double> temperatures_C,
              const double strain_rate_per_s) {
  using Field = SheetMaterialField;
  const auto require = [](const bool ok, std::vector<Field> fields, const std::string& what) {
    if (!ok) throw ParameterError<Field>(std::move(fields), what);
  };
  const auto positive = [](const double value) { return std::isfinite(value) && value > 0.0; };
  require(positive(material.youngs_modulus_20C_Pa), {Field::youngs_modulus_20C},
          fmt::format("Young's modulus at 20 degC must be > 0 Pa, got {}",
                      material.youngs_modulus_20C_Pa));
  require(positive(material.youngs_modulus_300C_Pa), {Field::youngs_modulus_300C},
          fmt::format("Young's modulus at 300 degC must be > 0 Pa, got {}",
                      material.youngs_modulus_300C_Pa));
  require(material.poisson_ratio > -1.0 && material.poisson_ratio < 0.5, {Field::poisson_ratio},
          fmt::format("Poisson's ratio must be in (-1, 0.5), got {}", material.poisson_ratio));
  require(positive(material.density_kg_per_m3), {Field::density},
          fmt::format("the density must be > 0 kg/m^3, got {}", material.density_kg_per_m3));
  require(std::isfinite(material.r_slope_per_C), {Field::r_slope},
          fmt::format("the r slope must be finite, got {}", material.r_slope_per_C));
  require(std::isfinite(material.r_intercept), {Field::r_intercept},
          fmt::format("the r intercept must be finite, got {}", material.r_intercept));
  if (material.yield.kind != YieldFunctionKind::hill48) {
    require(material.yield.exponent >= min_yield_exponent &&
                material.yield.exponent <= max_yield_exponent,
            {Field::yield_exponent, Field::yield_function},
            fmt::format("the yield function's exponent must be in [{}, {}], got {}",
                        min_yield_exponent, max_yield_exponent, material.yield.exponent));
  }
  if (material.yield.kind == YieldFunctionKind::yld2000) {
    require(positive(material.yield.biaxial_yield_ratio),
            {Field::biaxial_yield_ratio, Field::yield_function},
            fmt::format("the biaxial yield ratio must be > 0, got {}",
                        material.yield.biaxial_yield_ratio));
  }
  const bool power_law = material.flow.kind() == FlowCurve::Kind::power_law;
  const double floor =
      power_law ? material.flow.power_law_parameters().strain_rate_floor_per_s : 0.0;
  for (const double t : temperatures_C) {
    require(std::isfinite(t), {Field::temperature}, "the temperature is not finite");
    const double youngs_modulus = material.youngs_modulus_Pa(t);
    require(youngs_modulus > 0.0 && std::isfinite(youngs_modulus),
            {Field::youngs_modulus_300C, Field::youngs_modulus_20C, Field::temperature},
            fmt::format("E is linear through its 20 and 300 degC values and is {:.4g} Pa at {} "
                        "degC; it must be > 0",
                        youngs_modulus, t));
    const double r = material.r_value(t);
    try {
      // The yield function must exist at this temperature's r: convex (Hill-48), positive
      // weights (Hosford, Yld2000-2d), and for Yld2000-2d constants it can meet.
      (void)make_yield_locus(material.yield, r);
    } catch (const ParameterError<Field>& error) {
      std::vector<Field> fields = error.fields();
      fields.push_back(Field::temperature);
      const bool r_at_fault = fields.front() == Field::r_intercept;
      require(false, std::move(fields),
              r_at_fault ? fmt::format("r = r_slope * t + r_intercept is {:.4g} at {} degC; {}", r,
                                       t, error.detail())
                         : fmt::format("at {} degC: {}", t, error.detail()));
    }
    if (!power_law) continue;
    // eps0 grows with the rate (m >= 0): the floor gives the smallest, the given rate (or
    // the floor, if higher) a typical one.
    for (const double rate : {floor, std::max(strain_rate_per_s, floor)}) {
      require(initial_yield_is_usable(material, rate, t),
              {Field::strength_coefficient, Field::hardening_exponent, Field::thermal_softening,
               Field::rate_sensitivity, Field::strain_rate_floor, Field::youngs_modulus_20C,
               Field::youngs_modulus_300C, Field::temperature, Field::strain_rate},
              fmt::format("the flow law's initial yield strain eps0 (E eps0 = sigma(eps0)) is "
                          "{:.4g} at {} degC and {:.3g} 1/s: no usable first yield (eps0 must be "
                          "in (0, 1] with a finite hardening slope n sigma / eps0)",
                          material.flow.initial_yield_strain(rate, t, youngs_modulus), t, rate));
    }
  }
}

}  // namespace hgmf::material
