#pragma once
// The pressure-transfer test in the round chamber (docs/dem.md, "The round pressure test";
// `hgmf pressure-test` with bed.geometry = "sector"): a sector 0 <= phi < Theta of the
// cylinder filled with spheres by the under-compaction generation (make_sector_bed), loaded
// by a servo-controlled indenter (a plane normal to the axis) to each pressure in turn, as
// the slice (pressure_loading.hpp).  The radial sensors are bands of the revolved chamber
// wall along its height (the bands' radial force over their area Theta R dz), the axial
// ones rings of the floor along the radius (the rings' axial force over their area
// Theta / 2 (r1^2 - r0^2)).  A sector's force stands for the ring's, f 2 pi / Theta
// (sector_ring_loads.hpp): the stages' forces are the whole ring's [N].
#include <cstddef>
#include <vector>

#include "dem/progress.hpp"
#include "dem/scenarios/pressure_loading.hpp"
#include "dem/scenarios/sector_compression.hpp"

namespace hgmf::dem {

/// The sector bed and the loading (its keep_contacts is not read: a sphere bed's contact
/// list is not written).
struct SectorPressureTransferParams : PressureLoadingParams {
  SectorBedParams bed{};
};

/// One load's averages, the ring's forces [N].  Force balance at rest:
/// indenter + weight = bottom + wall support.
struct SectorLoadStage {
  double load_Pa = 0.0;
  double indenter_pressure_Pa = 0.0;  ///< achieved (time average), on the bed's annulus
  double indenter_force_N = 0.0;      ///< pushing down on the bed
  double bottom_force_N = 0.0;        ///< the floor pushing up
  double wall_support_N = 0.0;        ///< upward friction of the chamber wall on the bed
  double bed_weight_N = 0.0;
  double bed_height_m = 0.0;  ///< under the indenter at the load
  double settling_ratio = 0.0;
  std::size_t n_steps = 0;
};

struct SectorPressureTransferResult {
  std::vector<PressureSensorReading> sensors;
  std::vector<SectorLoadStage> stages;
  BedReport bed;
  double bed_height_m = 0.0;    ///< the bed's top before loading
  std::size_t n_particles = 0;  ///< the sector's spheres
};

/// Throws InputError without loads or sensors, and for a sector the container refuses.
[[nodiscard]] SectorPressureTransferResult run_sector_pressure_transfer(
    const SectorPressureTransferParams& params, const ProgressCallback& progress = {});

}  // namespace hgmf::dem
