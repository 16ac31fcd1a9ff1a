#pragma once
// Calibration of the contact stiffnesses kn and ks to a measured confined-compression
// curve (docs/dem.md; `hgmf calibrate --measured FILE`).  One bed is generated and
// reused for every trial; each trial compresses a copy of it with trial stiffnesses to the
// largest measured strain, and the error is the root mean square of the stress
// differences at the measured strains (simulated stress interpolated linearly).  kn is
// found by golden-section search in log kn with ks/kn fixed, then ks/kn by golden-section
// search with kn fixed; the two searches alternate for a few rounds.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "core/golden_section.hpp"
#include "dem/progress.hpp"
#include "dem/scenarios/confined_compression.hpp"

namespace hgmf::dem {

struct MeasuredPoint {
  double axial_strain = 0.0;
  double axial_stress_Pa = 0.0;
};

/// No defaults (compression.calibration_*, io/bed_from_case.hpp).
struct CalibrationParams {
  ConfinedCompressionParams compression{};  ///< the initial guess is compression.box.material
  double normal_stiffness_min_N_per_m2{};   ///< search range of the body kn
  double normal_stiffness_max_N_per_m2{};
  bool fit_shear_stiffness{};  ///< false: ks/kn stays at the initial guess's ratio
  double shear_ratio_min{};    ///< search range of ks/kn
  double shear_ratio_max{};
  std::size_t n_search_steps{};  ///< golden-section steps per search
  std::size_t n_rounds{};        ///< kn then ks/kn, repeated
};

/// The fields of CalibrationParams as validate() names them (ParameterError).
enum class CalibrationField {
  normal_stiffness_min,
  normal_stiffness_max,
  shear_ratio_min,
  shear_ratio_max,
  n_search_steps,
  n_rounds,
  count
};

/// Throws ParameterError<CalibrationField> for an empty or reversed search range, or no
/// search step or round.
void validate(const CalibrationParams& params);

struct CalibrationResult {
  double normal_stiffness_N_per_m2 = 0.0;  ///< fitted body kn
  double shear_stiffness_N_per_m2 = 0.0;   ///< fitted body ks
  double rms_error_Pa = 0.0;
  double relative_rms_error = 0.0;  ///< rms error / rms measured stress
  std::vector<CurvePoint> fitted_curve;
  std::size_t n_simulations = 0;
};

[[nodiscard]] CalibrationResult calibrate_stiffness(const CalibrationParams& params,
                                                    std::span<const MeasuredPoint> measured,
                                                    const ProgressCallback& progress = {});

/// Linear interpolation of a curve's stress at a strain (clamped to the curve's ends).
[[nodiscard]] double stress_at_strain(std::span<const CurvePoint> curve, double axial_strain);

/// The search of calibrate_stiffness, for any bed: kn by golden-section search in log kn
/// over [kn_min, kn_max] with ks/kn fixed, then ks/kn over [ratio_min, ratio_max] with kn
/// fixed, for n_rounds.  `simulate(kn, ks)` returns the curve of one trial.  The stiffness
/// unit is the bed's (N/m^2 for disks, N/m for spheres); the result's fields say N/m^2.
struct StiffnessSearch {
  double kn_min{};
  double kn_max{};
  bool fit_ratio{};
  double ratio_min{};
  double ratio_max{};
  std::size_t n_steps{};
  std::size_t n_rounds{};
};
template <class Simulate>
[[nodiscard]] CalibrationResult fit_stiffness(const Simulate& simulate,
                                              const std::span<const MeasuredPoint> measured,
                                              const double initial_kn, const double initial_ratio,
                                              const StiffnessSearch& search) {
  double measured_square = 0.0;
  for (const MeasuredPoint& point : measured) {
    measured_square += point.axial_stress_Pa * point.axial_stress_Pa;
  }
  const double measured_rms = std::sqrt(measured_square / static_cast<double>(measured.size()));
  const auto rms_error = [&](const std::vector<CurvePoint>& curve) {
    double sum = 0.0;
    for (const MeasuredPoint& point : measured) {
      const double difference = stress_at_strain(curve, point.axial_strain) - point.axial_stress_Pa;
      sum += difference * difference;
    }
    return std::sqrt(sum / static_cast<double>(measured.size()));
  };
  CalibrationResult result;
  double kn = initial_kn;
  double ratio = initial_ratio;
  for (std::size_t round = 0; round < search.n_rounds; ++round) {
    const double log_kn = golden_section_minimum(
        [&](const double value) {
          const double trial_kn = std::exp(value);
          return rms_error(simulate(trial_kn, ratio * trial_kn));
        },
        std::log(search.kn_min), std::log(search.kn_max), search.n_steps);
    kn = std::exp(log_kn);
    if (!search.fit_ratio) break;
    ratio = golden_section_minimum(
        [&](const double value) { return rms_error(simulate(kn, value * kn)); }, search.ratio_min,
        search.ratio_max, search.n_steps);
  }
  result.normal_stiffness_N_per_m2 = kn;
  result.shear_stiffness_N_per_m2 = ratio * kn;
  result.fitted_curve = simulate(kn, ratio * kn);
  result.rms_error_Pa = rms_error(result.fitted_curve);
  result.relative_rms_error = measured_rms > 0.0 ? result.rms_error_Pa / measured_rms : 0.0;
  return result;
}

/// The largest measured strain, which the trials compress to.  Throws InputError for an
/// empty curve or one without a positive strain.
[[nodiscard]] double max_measured_strain(std::span<const MeasuredPoint> measured);

/// fit_stiffness with a trial count and progress, the driver the slice's and the sector's
/// calibrations share: run_trial(kn, ks) compresses a copy of one prepared bed with the
/// trial stiffnesses and returns its curve.
template <class RunTrial>
[[nodiscard]] CalibrationResult calibrate_by_trials(const RunTrial& run_trial,
                                                    const std::span<const MeasuredPoint> measured,
                                                    const double initial_kn,
                                                    const double initial_ks,
                                                    const StiffnessSearch& search,
                                                    const ProgressCallback& progress) {
  std::size_t simulations = 0;
  const std::size_t n_total = search.n_rounds * (search.n_steps + 2) * (search.fit_ratio ? 2 : 1);
  const auto simulate = [&](const double kn, const double ks) {
    ++simulations;
    report_progress(progress,
                    std::min(1.0, static_cast<double>(simulations) / static_cast<double>(n_total)),
                    "calibration: compression trial");
    return run_trial(kn, ks);
  };
  CalibrationResult result =
      fit_stiffness(simulate, measured, initial_kn, initial_ks / initial_kn, search);
  result.n_simulations = simulations;
  report_progress(progress, 1.0, "calibration: done");
  return result;
}

/// Golden-section minimisation of f on [low, high] in n_steps steps; returns the best
/// abscissa found (core/golden_section.hpp).
template <class Function>
[[nodiscard]] double golden_section_minimum(Function&& f, const double low, const double high,
                                            const std::size_t n_steps) {
  return hgmf::golden_section_minimum(
             f, [](const double a, const double b) { return a < b; }, low, high, 0.0, n_steps)
      .x;
}

}  // namespace hgmf::dem
