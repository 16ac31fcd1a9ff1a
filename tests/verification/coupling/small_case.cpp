#include "small_case.hpp"

namespace hgmf::coupling::test_cases {

CoupledSpec small_case() {
  CoupledSpec spec;
  spec.bed.height_m = 0.020;
  // The tests of this case were set up on the lattice bed (seconds less per run); the
  // under-compaction default is covered by the CLI runs.
  spec.bed.generation = BedParameters::Generation::lattice;
  for (double& d : spec.bed.diameters_m) d *= 5.0 / 2.5;
  spec.bed.time_step_safety = 0.35;
  spec.sheet.n_elements = 50;
  spec.sheet.n_thickness_points = 5;
  spec.process.simulated_punch_speed_m_per_s = 0.25;
  spec.process.limits.target_forming_height_m = 2.0e-3;
  spec.process.limits.max_stroke_m = 15e-3;
  spec.coupling.record_interval_m = 0.25e-3;
  spec.coupling.stage_interval_m = 1e-3;
  spec.coupling.max_settle_steps = 3000;
  spec.coupling.max_fe_steps = 40000;
  spec.n_threads = 1;
  return spec;
}

}  // namespace hgmf::coupling::test_cases
