#include "material/flow_law.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "core/errors.hpp"

namespace hgmf::material {

namespace detail {

FlowValue TableCurve::evaluate(const double eq_plastic_strain) const noexcept {
  const std::size_t n_points = plastic_strain.size();
  if (n_points == 1 || !(eq_plastic_strain > plastic_strain.front())) {
    return {stress_Pa.front(), 0.0};
  }
  if (eq_plastic_strain >= plastic_strain.back()) {
    if (tail_exponent > 0.0) {
      const double stress =
          stress_Pa.back() * std::pow(eq_plastic_strain / plastic_strain.back(), tail_exponent);
      return {stress, tail_exponent * stress / eq_plastic_strain};
    }
    return {stress_Pa.back() + tail_slope_Pa * (eq_plastic_strain - plastic_strain.back()),
            tail_slope_Pa};
  }
  // First point strictly above eps_p; it exists and is not the first point.
  const auto upper =
      std::upper_bound(plastic_strain.begin(), plastic_strain.end(), eq_plastic_strain);
  const auto i = static_cast<std::size_t>(upper - plastic_strain.begin());
  const double strain_span = plastic_strain[i] - plastic_strain[i - 1];
  const double slope = (stress_Pa[i] - stress_Pa[i - 1]) / strain_span;
  return {stress_Pa[i - 1] + slope * (eq_plastic_strain - plastic_strain[i - 1]), slope};
}

}  // namespace detail

FlowValue FlowCurveSlice::evaluate(const double eq_plastic_strain) const noexcept {
  if (is_power_law_) {
    const double strain = initial_strain_ + std::max(eq_plastic_strain, 0.0);
    const double stress = coefficient_Pa_ * std::pow(strain, exponent_);
    return {stress, exponent_ * stress / strain};
  }
  FlowValue value{0.0, 0.0};
  for (int k = 0; k < n_slots_; ++k) {
    const IsothermSlot& slot = slots_[static_cast<std::size_t>(k)];
    FlowValue at_rate = slot.low->evaluate(eq_plastic_strain);
    if (slot.high != nullptr) {
      const FlowValue high = slot.high->evaluate(eq_plastic_strain);
      const double w = slot.rate_weight;
      if (w > 1.0 && high.stress_Pa < at_rate.stress_Pa) {
        at_rate = high;  // no extrapolation of a falling stress
      } else {
        at_rate.stress_Pa += w * (high.stress_Pa - at_rate.stress_Pa);
        at_rate.slope_Pa += w * (high.slope_Pa - at_rate.slope_Pa);
      }
    }
    value.stress_Pa += slot.temperature_weight * at_rate.stress_Pa;
    value.slope_Pa += slot.temperature_weight * at_rate.slope_Pa;
  }
  return value;
}

namespace {

void require_finite(const double value, const char* what) {
  if (!std::isfinite(value)) {
    throw InputError(fmt::format("flow law: {} must be a finite number, got {}", what, value));
  }
}

/// The rate of equation 1: raised to the floor, which also takes NaN and negative rates
/// (std::max(NaN, floor) would return the NaN).
double floored_rate(const double strain_rate_per_s, const double floor_per_s) noexcept {
  return strain_rate_per_s >= floor_per_s ? strain_rate_per_s : floor_per_s;
}

/// Index i and weight w such that x lies between keys[i] and keys[i + 1] with value
/// (1 - w) * f[i] + w * f[i + 1]; clamped to the ends (w = 0 at i = 0 or i = last).
template <typename Key>
std::pair<std::size_t, double> bracket(const std::size_t size, const Key& key, const double x) {
  if (size == 1 || !(x > key(0))) return {0, 0.0};
  if (x >= key(size - 1)) return {size - 1, 0.0};
  std::size_t low = 0;
  std::size_t high = size - 1;
  while (high - low > 1) {
    const std::size_t mid = (low + high) / 2;
    if (key(mid) <= x) {
      low = mid;
    } else {
      high = mid;
    }
  }
  // Distinct rates can share a logarithm (neighbouring doubles): no NaN weight then.
  const double span = key(high) - key(low);
  return {low, span > 0.0 ? (x - key(low)) / span : 0.0};
}

}  // namespace

FlowCurve FlowCurve::power_law(const PowerFlowLaw& law) {
  require_finite(law.strength_coefficient_Pa, "the strength coefficient K");
  require_finite(law.hardening_exponent, "the hardening exponent n");
  require_finite(law.rate_sensitivity, "the rate sensitivity m");
  require_finite(law.thermal_softening_per_C, "the thermal softening coefficient");
  require_finite(law.strain_rate_floor_per_s, "the strain-rate floor");
  if (!(law.strength_coefficient_Pa > 0.0)) {
    throw InputError(fmt::format("flow law: the strength coefficient K must be > 0 Pa, got {}",
                                 law.strength_coefficient_Pa));
  }
  if (!(law.hardening_exponent >= 0.0 && law.hardening_exponent < 1.0)) {
    throw InputError(fmt::format("flow law: the hardening exponent n must be in [0, 1), got {}",
                                 law.hardening_exponent));
  }
  if (!(law.rate_sensitivity >= 0.0)) {
    throw InputError(
        fmt::format("flow law: the rate sensitivity m must be >= 0, got {}", law.rate_sensitivity));
  }
  if (!(law.strain_rate_floor_per_s > 0.0)) {
    throw InputError(fmt::format("flow law: the strain-rate floor must be > 0 1/s, got {}",
                                 law.strain_rate_floor_per_s));
  }
  FlowCurve curve;
  curve.kind_ = Kind::power_law;
  curve.law_ = law;
  return curve;
}

FlowCurve FlowCurve::tabulated(std::vector<FlowTablePoint> points) {
  if (points.empty()) throw InputError("flow table: no points");
  for (const FlowTablePoint& point : points) {
    require_finite(point.temperature_C, "a table temperature");
    require_finite(point.strain_rate_per_s, "a table strain rate");
    require_finite(point.plastic_strain, "a table plastic strain");
    require_finite(point.stress_Pa, "a table stress");
    if (!(point.strain_rate_per_s > 0.0)) {
      throw InputError(fmt::format("flow table: strain rate must be > 0 1/s, got {} at {} degC",
                                   point.strain_rate_per_s, point.temperature_C));
    }
    if (point.plastic_strain < 0.0) {
      throw InputError(fmt::format("flow table: plastic strain must be >= 0, got {} at {} degC",
                                   point.plastic_strain, point.temperature_C));
    }
    if (!(point.stress_Pa > 0.0)) {
      throw InputError(
          fmt::format("flow table: stress must be > 0 Pa, got {} at {} degC, plastic strain {}",
                      point.stress_Pa, point.temperature_C, point.plastic_strain));
    }
  }
  std::sort(points.begin(), points.end(), [](const FlowTablePoint& a, const FlowTablePoint& b) {
    if (a.temperature_C != b.temperature_C) return a.temperature_C < b.temperature_C;
    if (a.strain_rate_per_s != b.strain_rate_per_s) {
      return a.strain_rate_per_s < b.strain_rate_per_s;
    }
    return a.plastic_strain < b.plastic_strain;
  });

  FlowCurve curve;
  curve.kind_ = Kind::tabulated;
  for (const FlowTablePoint& point : points) {
    if (curve.isotherms_.empty() || curve.isotherms_.back().temperature_C != point.temperature_C) {
      curve.isotherms_.push_back({point.temperature_C, {}});
    }
    auto& curves = curve.isotherms_.back().curves;
    if (curves.empty() || curves.back().strain_rate_per_s != point.strain_rate_per_s) {
      curves.push_back({point.strain_rate_per_s, std::log(point.strain_rate_per_s), {}, {}});
    }
    detail::TableCurve& table = curves.back();
    if (!table.plastic_strain.empty() && table.plastic_strain.back() == point.plastic_strain) {
      throw InputError(
          fmt::format("flow table: two points at {} degC, {} 1/s and plastic strain {}",
                      point.temperature_C, point.strain_rate_per_s, point.plastic_strain));
    }
    table.plastic_strain.push_back(point.plastic_strain);
    table.stress_Pa.push_back(point.stress_Pa);
  }
  // The tail beyond each curve's last point: its last segment's hardening.
  for (detail::TableIsotherm& isotherm : curve.isotherms_) {
    for (detail::TableCurve& table : isotherm.curves) {
      const std::size_t n = table.plastic_strain.size();
      if (n < 2) continue;
      const double eps_a = table.plastic_strain[n - 2];
      const double eps_b = table.plastic_strain[n - 1];
      const double sigma_a = table.stress_Pa[n - 2];
      const double sigma_b = table.stress_Pa[n - 1];
      if (!(sigma_b > sigma_a)) continue;
      if (eps_a > 0.0) {
        table.tail_exponent = std::log(sigma_b / sigma_a) / std::log(eps_b / eps_a);
      } else {
        table.tail_slope_Pa = (sigma_b - sigma_a) / (eps_b - eps_a);
      }
    }
  }
  return curve;
}

double FlowCurve::initial_yield_strain(const double strain_rate_per_s, const double temperature_C,
                                       const double youngs_modulus_Pa) const noexcept {
  if (kind_ != Kind::power_law) return 0.0;
  const double rate = floored_rate(strain_rate_per_s, law_.strain_rate_floor_per_s);
  const double coefficient = law_.strength_coefficient_Pa * std::pow(rate, law_.rate_sensitivity) *
                             std::exp(-law_.thermal_softening_per_C * temperature_C);
  return std::pow(coefficient / youngs_modulus_Pa, 1.0 / (1.0 - law_.hardening_exponent));
}

FlowCurveSlice FlowCurve::at(const double strain_rate_per_s, const double temperature_C,
                             const double youngs_modulus_Pa) const noexcept {
  FlowCurveSlice slice;
  if (kind_ == Kind::power_law) {
    const double rate = floored_rate(strain_rate_per_s, law_.strain_rate_floor_per_s);
    slice.is_power_law_ = true;
    slice.exponent_ = law_.hardening_exponent;
    slice.coefficient_Pa_ = law_.strength_coefficient_Pa * std::pow(rate, law_.rate_sensitivity) *
                            std::exp(-law_.thermal_softening_per_C * temperature_C);
    slice.initial_strain_ =
        std::pow(slice.coefficient_Pa_ / youngs_modulus_Pa, 1.0 / (1.0 - slice.exponent_));
    return slice;
  }
  slice.is_power_law_ = false;
  const auto [i_temperature, w_temperature] = bracket(
      isotherms_.size(), [&](std::size_t i) { return isotherms_[i].temperature_C; }, temperature_C);
  const std::size_t n_temperatures = w_temperature > 0.0 ? 2 : 1;
  for (std::size_t t = 0; t < n_temperatures; ++t) {
    const auto& curves = isotherms_[i_temperature + t].curves;
    FlowCurveSlice::IsothermSlot& slot = slice.slots_[t];
    slot.temperature_weight = t == 0 ? 1.0 - w_temperature : w_temperature;
    // Rates are positive; a non-positive or NaN rate takes the lowest tabulated one.
    const double log_rate =
        strain_rate_per_s > 0.0 ? std::log(strain_rate_per_s) : curves.front().log_strain_rate;
    const std::size_t n_rates = curves.size();
    if (n_rates >= 2 && log_rate > curves.back().log_strain_rate) {
      // Above the highest rate: on along the line through the two highest (weight > 1).
      const detail::TableCurve& below = curves[n_rates - 2];
      const detail::TableCurve& top = curves[n_rates - 1];
      const double span = top.log_strain_rate - below.log_strain_rate;
      slot.low = &below;
      slot.high = &top;
      slot.rate_weight = span > 0.0 ? (log_rate - below.log_strain_rate) / span : 1.0;
    } else {
      const auto [i_rate, w_rate] = bracket(
          n_rates, [&](std::size_t i) { return curves[i].log_strain_rate; }, log_rate);
      slot.low = &curves[i_rate];
      slot.high = w_rate > 0.0 ? &curves[i_rate + 1] : nullptr;
      slot.rate_weight = w_rate;
    }
    ++slice.n_slots_;
  }
  return slice;
}

double FlowCurve::flow_stress_Pa(const double eq_plastic_strain, const double strain_rate_per_s,
                                 const double temperature_C, const double youngs_modulus_Pa) const {
  return at(strain_rate_per_s, temperature_C, youngs_modulus_Pa)
      .evaluate(eq_plastic_strain)
      .stress_Pa;
}

double FlowCurve::hardening_modulus_Pa(const double eq_plastic_strain,
                                       const double strain_rate_per_s, const double temperature_C,
                                       const double youngs_modulus_Pa) const {
  return at(strain_rate_per_s, temperature_C, youngs_modulus_Pa)
      .evaluate(eq_plastic_strain)
      .slope_Pa;
}

}  // namespace hgmf::material
