#include "flc/fld.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "flc/hill_localized_necking.hpp"

namespace hgmf::flc {

std::vector<FldCurve> compute_fld(const material::SheetMaterial& material,
                                  const std::vector<double>& temperatures_C,
                                  const MkOptions& options, const bool with_hill_line) {
  if (temperatures_C.empty()) throw InputError("forming-limit diagram: no temperature given");
  const std::size_t n_ratios = options.path_ratios.size();
  const std::size_t n_temperatures = temperatures_C.size();
  std::vector<FlcPoint> mk(n_ratios * n_temperatures);
  const auto n_jobs = static_cast<std::ptrdiff_t>(mk.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t job = 0; job < n_jobs; ++job) {
    const auto index = static_cast<std::size_t>(job);
    mk[index] = marciniak_kuczynski_limit(material, temperatures_C[index / n_ratios],
                                          options.path_ratios[index % n_ratios], options);
  }
  std::vector<FldCurve> curves;
  for (std::size_t t = 0; t < n_temperatures; ++t) {
    FldCurve curve{temperatures_C[t], "mk", {}};
    curve.points.assign(mk.begin() + static_cast<std::ptrdiff_t>(t * n_ratios),
                        mk.begin() + static_cast<std::ptrdiff_t>((t + 1) * n_ratios));
    curves.push_back(std::move(curve));
    if (with_hill_line) {
      curves.push_back({temperatures_C[t], "hill",
                        hill_localized_necking(material, temperatures_C[t], options.path_ratios,
                                               options.strain_rate_per_s, options.max_eq_strain)});
    }
  }
  return curves;
}

std::vector<FldCurve> fld_curves_from_table(const FormingLimitCurveSet& table) {
  std::vector<FldCurve> curves;
  for (const FormingLimitCurve& curve : table.curves()) {
    FldCurve fld{curve.temperature_C(), "table", {}};
    for (const StrainPoint& p : curve.points()) {
      fld.points.push_back({p.minor_strain / p.major_strain, p.minor_strain, p.major_strain,
                            std::numeric_limits<double>::quiet_NaN(), true});
    }
    curves.push_back(std::move(fld));
  }
  return curves;
}

FormingLimitCurveSet forming_limit_curves(const std::vector<FldCurve>& curves,
                                          const std::string& method) {
  std::vector<FormingLimitCurve> selected;
  for (const FldCurve& curve : curves) {
    if (curve.method == method) {
      selected.push_back(FormingLimitCurve::from_flc_points(curve.temperature_C, curve.points));
    }
  }
  return FormingLimitCurveSet(std::move(selected));
}

}  // namespace hgmf::flc
