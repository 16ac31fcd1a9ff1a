#include "io/sheet_from_case.hpp"

#include "core/errors.hpp"
#include "io/csv.hpp"
#include "io/parameter_keys.hpp"

namespace hgmf::io {

material::FlowCurve read_flow_table(const std::string& file) {
  const CsvColumns table =
      read_csv_table(file, {"temperature_C", "strain_rate_per_s", "plastic_strain", "stress_MPa"});
  std::vector<material::FlowTablePoint> points(table.n_rows);
  const auto& temperature = table.column("temperature_C");
  const auto& rate = table.column("strain_rate_per_s");
  const auto& strain = table.column("plastic_strain");
  const auto& stress = table.column("stress_MPa");
  for (std::size_t i = 0; i < table.n_rows; ++i)
    points[i] = {temperature[i], rate[i], strain[i], stress[i] * 1e6};
  try {
    return material::FlowCurve::tabulated(std::move(points));
  } catch (const InputError& error) {
    throw InputError(file, 0, "sheet.flow_table", error.detail());
  }
}

material::YieldFunction make_yield_function(const SheetSpec& sheet) noexcept {
  material::YieldFunction yield;
  // The schema allows only these three names.
  yield.kind = sheet.yield_function == "hill48"    ? material::YieldFunctionKind::hill48
               : sheet.yield_function == "yld2000" ? material::YieldFunctionKind::yld2000
                                                   : material::YieldFunctionKind::hosford;
  yield.exponent = sheet.yield_exponent;
  yield.biaxial_yield_ratio = sheet.biaxial_yield_ratio;
  return yield;
}

material::SheetMaterial make_sheet_material(const LoadedCase& loaded,
                                            const std::span<const double> temperatures_C) {
  const SheetSpec& sheet = loaded.spec.sheet;
  material::SheetMaterial material;
  if (sheet.flow_model == "table") {
    material.flow = read_flow_table(sheet.flow_table_file);
  } else {
    material::PowerFlowLaw law;
    law.strength_coefficient_Pa = sheet.strength_coefficient_Pa;
    law.hardening_exponent = sheet.hardening_exponent;
    law.rate_sensitivity = sheet.rate_sensitivity;
    law.thermal_softening_per_C = sheet.thermal_softening_per_C;
    law.strain_rate_floor_per_s = sheet.strain_rate_floor_per_s;
    material.flow = material::FlowCurve::power_law(law);
  }
  material.youngs_modulus_20C_Pa = sheet.youngs_modulus_20C_Pa;
  material.youngs_modulus_300C_Pa = sheet.youngs_modulus_300C_Pa;
  material.poisson_ratio = sheet.poisson_ratio;
  material.density_kg_per_m3 = sheet.density_kg_per_m3;
  material.r_slope_per_C = sheet.r_slope_per_C;
  material.r_intercept = sheet.r_intercept;
  material.yield = make_yield_function(sheet);
  with_case_keys<material::SheetMaterialField>(loaded, [&] {
    material::validate(material, temperatures_C, loaded.spec.flc.strain_rate_per_s);
  });
  return material;
}

material::SheetMaterial make_sheet_material(const LoadedCase& loaded) {
  const double temperature_C = loaded.spec.process.temperature_C;
  return make_sheet_material(loaded, std::span<const double>(&temperature_C, 1));
}

}  // namespace hgmf::io
