#include "dem/scenarios/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace hgmf::dem {

double stress_at_strain(const std::span<const CurvePoint> curve, const double axial_strain) {
  if (curve.empty()) return 0.0;
  if (axial_strain <= curve.front().axial_strain) return curve.front().axial_stress_Pa;
  for (std::size_t k = 1; k < curve.size(); ++k) {
    if (axial_strain <= curve[k].axial_strain) {
      const CurvePoint& a = curve[k - 1];
      const CurvePoint& b = curve[k];
      const double t = (axial_strain - a.axial_strain) / (b.axial_strain - a.axial_strain);
      return a.axial_stress_Pa + t * (b.axial_stress_Pa - a.axial_stress_Pa);
    }
  }
  return curve.back().axial_stress_Pa;
}

void validate(const CalibrationParams& params) {
  using Field = CalibrationField;
  if (!(params.normal_stiffness_min_N_per_m2 > 0.0 &&
        params.normal_stiffness_min_N_per_m2 < params.normal_stiffness_max_N_per_m2))
    throw ParameterError<Field>(
        {Field::normal_stiffness_min, Field::normal_stiffness_max},
        fmt::format("the kn search range [{:.4g}, {:.4g}] N/m^2 must be positive and not empty",
                    params.normal_stiffness_min_N_per_m2, params.normal_stiffness_max_N_per_m2));
  if (!(params.shear_ratio_min > 0.0 && params.shear_ratio_min < params.shear_ratio_max))
    throw ParameterError<Field>(
        {Field::shear_ratio_min, Field::shear_ratio_max},
        fmt::format("the ks/kn search range [{}, {}] must be positive and not empty",
                    params.shear_ratio_min, params.shear_ratio_max));
  if (params.n_search_steps < 1)
    throw ParameterError<Field>(Field::n_search_steps, "at least one search step is needed");
  if (params.n_rounds < 1)
    throw ParameterError<Field>(Field::n_rounds, "at least one round is needed");
}

double max_measured_strain(const std::span<const MeasuredPoint> measured) {
  if (measured.empty()) throw InputError("calibration: the measured curve has no points");
  double max_strain = 0.0;
  for (const MeasuredPoint& point : measured) max_strain = std::max(max_strain, point.axial_strain);
  if (!(max_strain > 0.0)) throw InputError("calibration: the measured strains must be positive");
  return max_strain;
}

CalibrationResult calibrate_stiffness(const CalibrationParams& params,
                                      const std::span<const MeasuredPoint> measured,
                                      const ProgressCallback& progress) {
  ConfinedCompressionParams compression = params.compression;
  compression.max_axial_strain = max_measured_strain(measured);
  compression.max_axial_stress_Pa = std::numeric_limits<double>::infinity();
  report_progress(progress, 0.0, "calibration: generating the bed");
  const BoxBed prepared = make_box_bed(compression.box);
  const Material initial = compression.box.material;
  const auto run_trial = [&](const double kn, const double ks) {
    BoxBed trial = prepared;
    Material material = initial;
    material.normal_stiffness_N_per_m2 = kn;
    material.shear_stiffness_N_per_m2 = ks;
    trial.system.set_material(trial.material, material);
    // The stiffest contact sets the stable step: rescale it with the trial stiffness.
    trial.system.set_time_step(
        trial.system.recommended_time_step_s(compression.box.dem.time_step_safety));
    double height = 0.0;
    return compress_bed(std::move(trial), compression, height);
  };
  const StiffnessSearch search{params.normal_stiffness_min_N_per_m2,
                               params.normal_stiffness_max_N_per_m2,
                               params.fit_shear_stiffness,
                               params.shear_ratio_min,
                               params.shear_ratio_max,
                               params.n_search_steps,
                               params.n_rounds};
  return calibrate_by_trials(run_trial, measured, initial.normal_stiffness_N_per_m2,
                             initial.shear_stiffness_N_per_m2, search, progress);
}

}  // namespace hgmf::dem
