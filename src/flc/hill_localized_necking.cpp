#include "flc/hill_localized_necking.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"
#include "material/hill48.hpp"

namespace hgmf::flc {

FlcPoint hill_localized_necking_point(const material::SheetMaterial& material,
                                      const double temperature_C, const double path_ratio,
                                      const double strain_rate_per_s, const double max_eq_strain) {
  const double rho = path_ratio;
  if (!(rho > -1.0 && rho <= 0.0)) {
    throw InputError(
        fmt::format("Hill's localized necking needs a path ratio in (-1, 0], got {}", rho));
  }
  const double r = material.r_value(temperature_C);
  const double kappa = material::hill48_equivalent_strain({1.0, rho, 0.0}, r);
  const double target = (1.0 + rho) / kappa;
  const material::FlowCurveSlice flow = material.flow_at(strain_rate_per_s, temperature_C);
  // h(eps) = slope/stress - target: positive while the neck force still rises.
  const auto h = [&](const double eps) {
    const material::FlowValue value = flow.evaluate(eps);
    return value.slope_Pa / value.stress_Pa - target;
  };
  const double angle = std::atan(std::sqrt(std::abs(rho)));
  if (h(0.0) <= 0.0) return {rho, 0.0, 0.0, angle, true};
  if (h(max_eq_strain) > 0.0) {
    return {rho, rho * max_eq_strain / kappa, max_eq_strain / kappa, angle, false};
  }
  double low = 0.0;
  double high = max_eq_strain;
  for (int i = 0; i < 100 && high - low > 1e-12; ++i) {
    const double mid = 0.5 * (low + high);
    if (h(mid) > 0.0) {
      low = mid;
    } else {
      high = mid;
    }
  }
  const double eps = 0.5 * (low + high);
  return {rho, rho * eps / kappa, eps / kappa, angle, true};
}

std::vector<FlcPoint> hill_localized_necking(const material::SheetMaterial& material,
                                             const double temperature_C,
                                             const std::vector<double>& path_ratios,
                                             const double strain_rate_per_s,
                                             const double max_eq_strain) {
  std::vector<FlcPoint> points;
  for (const double rho : path_ratios) {
    if (rho > -1.0 && rho <= 0.0) {
      points.push_back(hill_localized_necking_point(material, temperature_C, rho, strain_rate_per_s,
                                                    max_eq_strain));
    }
  }
  return points;
}

}  // namespace hgmf::flc
