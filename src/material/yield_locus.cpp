#include "material/yield_locus.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "material/hosford.hpp"
#include "material/parameter_fields.hpp"
#include "material/yld2000.hpp"

namespace hgmf::material {

const char* yield_function_name(const YieldFunctionKind kind) noexcept {
  switch (kind) {
    case YieldFunctionKind::hill48:
      return "hill48";
    case YieldFunctionKind::hosford:
      return "hosford";
    case YieldFunctionKind::yld2000:
      return "yld2000";
  }
  return "?";
}

YieldLocus make_yield_locus(const YieldFunction& choice, const double r_value) {
  const char* name = choice.kind == YieldFunctionKind::hill48    ? "Hill-48"
                     : choice.kind == YieldFunctionKind::hosford ? "Hosford"
                                                                 : "Yld2000-2d";
  using Field = SheetMaterialField;
  const std::vector<Field> r_fields{Field::r_intercept, Field::r_slope, Field::yield_function};
  if (!std::isfinite(r_value)) {
    throw ParameterError<Field>(r_fields, fmt::format("{}: r is not finite", name));
  }
  if (choice.kind == YieldFunctionKind::hill48) {
    if (!(r_value > -0.5)) {
      throw ParameterError<Field>(
          r_fields,
          fmt::format("Hill-48 needs r > -0.5 (it is not convex below), got {:.4g}", r_value));
    }
    return Hill48Locus{r_value};
  }
  if (!(choice.exponent >= min_yield_exponent && choice.exponent <= max_yield_exponent)) {
    throw ParameterError<Field>(
        {Field::yield_exponent, Field::yield_function},
        fmt::format("{}: the exponent must be in [{}, {}], got {}", name, min_yield_exponent,
                    max_yield_exponent, choice.exponent));
  }
  if (!(r_value > 0.0)) {
    throw ParameterError<Field>(
        r_fields, fmt::format("{} needs r > 0 (its weights are r and 1; measured values are "
                              "> 0), got {:.4g}",
                              name, r_value));
  }
  if (choice.kind == YieldFunctionKind::hosford) return hosford_locus(r_value, choice.exponent);
  return yld2000_locus(r_value, choice.exponent, choice.biaxial_yield_ratio);
}

YieldLocus yield_locus_at(const SheetMaterial& material, const double temperature_C) {
  return make_yield_locus(material.yield, material.r_value(temperature_C));
}

PlaneStressElasticity elasticity_at(const SheetMaterial& material,
                                    const double temperature_C) noexcept {
  return {material.youngs_modulus_Pa(temperature_C), material.poisson_ratio};
}

}  // namespace hgmf::material
