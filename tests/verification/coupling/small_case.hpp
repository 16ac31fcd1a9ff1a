#pragma once
// The small coupled case of the CI tests: the conical tooling of spec section 4 with a low
// bed of coarse particles (the real diameters amplified 5x instead of 2.5x: about 2,000
// particles in the half slice) and a coarse sheet (50 elements), formed to a few mm.
#include "coupling/process_model.hpp"
#include "flc/forming_limit_curve.hpp"

namespace hgmf::coupling::test_cases {

inline CoupledSpec small_case() {
  CoupledSpec spec;
  spec.bed.height_m = 0.020;
  for (double& d : spec.bed.diameters_m) d *= 5.0 / 2.5;
  spec.sheet.n_elements = 50;
  spec.sheet.n_thickness_points = 5;
  spec.process.simulated_punch_speed_m_per_s = 0.25;
  spec.process.limits.target_forming_height_m = 2.0e-3;
  spec.process.limits.max_stroke_m = 15e-3;
  spec.coupling.record_interval_m = 0.25e-3;
  spec.coupling.stage_interval_m = 1e-3;
  spec.n_threads = 1;
  return spec;
}

/// A plausible FLC (plane strain 0.15, rising on both sides) for the tests.
inline flc::FormingLimitCurve test_flc() {
  return flc::FormingLimitCurve(250.0, {{-0.2, 0.35}, {0.0, 0.15}, {0.3, 0.3}});
}

}  // namespace hgmf::coupling::test_cases
