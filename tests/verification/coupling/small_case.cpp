#include "small_case.hpp"

#include "support/coupling_defaults.hpp"

namespace hgmf::coupling::test_cases {

CoupledSpec small_case() {
  // The tests of this case were set up on the lattice bed (seconds less per run); the
  // under-compaction default is covered by the CLI runs.
  CoupledSpec spec = hgmf::testing::coupled_spec({
      "bed.height=20 mm",
      "bed.generation=lattice",
      "bed.size_amplification=5",
      "sheet.elements=50",
      "sheet.thickness_points=5",
      "process.simulated_punch_speed=0.25 m/s",
      "process.target_forming_height=2 mm",
      "process.max_stroke=15 mm",
      "coupling.record_interval=0.25 mm",
      "coupling.stage_interval=1 mm",
      "coupling.max_settle_steps=3000",
      "coupling.max_fe_steps=40000",
  });
  spec.n_threads = 1;
  return spec;
}

}  // namespace hgmf::coupling::test_cases
