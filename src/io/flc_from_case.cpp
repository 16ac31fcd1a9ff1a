#include "io/flc_from_case.hpp"

#include "flc/fld.hpp"
#include "io/parameter_keys.hpp"

namespace hgmf::io {

flc::MkOptions make_mk_options(const LoadedCase& loaded) {
  const FlcSpec& in = loaded.spec.flc;
  flc::MkOptions options;
  options.imperfection_f0 = in.imperfection;
  options.strain_rate_per_s = in.strain_rate_per_s;
  options.path_ratios.clear();
  const auto n = static_cast<std::size_t>(in.n_path_ratios);
  for (std::size_t i = 0; i < n; ++i)
    options.path_ratios.push_back(in.path_ratio_min + (in.path_ratio_max - in.path_ratio_min) *
                                                          static_cast<double>(i) /
                                                          static_cast<double>(n - 1));
  options.groove_angle_step_rad = in.groove_angle_step_rad;
  options.max_groove_angle_rad = in.max_groove_angle_rad;
  options.groove_angle_tolerance_rad = in.groove_angle_tolerance_rad;
  options.strain_increment = in.strain_increment;
  options.localization_ratio = in.localization_ratio;
  options.max_eq_strain = in.max_eq_strain;
  with_case_keys<flc::MkField>(loaded, [&] { flc::validate(options); });
  return options;
}

flc::FormingLimitCurveSet make_forming_limit_curves(const LoadedCase& loaded,
                                                    const material::SheetMaterial& material,
                                                    const std::vector<double>& temperatures_C) {
  if (loaded.spec.flc.method == "table") {
    if (loaded.resolved.flc_table) return *loaded.resolved.flc_table;
    return flc::read_flc_table_csv(loaded.spec.flc.table_file);
  }
  return flc::forming_limit_curves(
      flc::compute_fld(material, temperatures_C, loaded.resolved.mk_options, false));
}

}  // namespace hgmf::io
