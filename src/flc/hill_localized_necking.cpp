#include "flc/hill_localized_necking.hpp"

#include <fmt/format.h>

#include <cmath>
#include <variant>

#include "core/errors.hpp"
#include "material/yield_locus.hpp"

namespace hgmf::flc {

FlcPoint hill_localized_necking_point(const material::SheetMaterial& material,
                                      const double temperature_C, const double path_ratio,
                                      const double strain_rate_per_s, const double max_eq_strain) {
  const double rho = path_ratio;
  if (!(rho >= -1.0 && rho <= 0.0)) {
    throw InputError(
        fmt::format("Hill's localized necking needs a path ratio in [-1, 0], got {}", rho));
  }
  // kappa: the equivalent plastic strain of the path (1, rho) in the sheet's own yield
  // function (work-conjugate to its equivalent stress).  At rho = -1 the sheet does not thin
  // (target 0) and no neck forms: localized = false at max_eq_strain.
  const double kappa = std::visit(
      [&](const auto& locus) {
        return locus.equivalent_strain({1.0, rho, 0.0});
      },
      material::yield_locus_at(material, temperature_C));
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
    if (rho >= -1.0 && rho <= 0.0) {
      points.push_back(hill_localized_necking_point(material, temperature_C, rho, strain_rate_per_s,
                                                    max_eq_strain));
    }
  }
  return points;
}

}  // namespace hgmf::flc
