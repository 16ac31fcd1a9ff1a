#pragma once
// The pressure-transfer test (docs/dem.md; `hgmf pressure-test`): a cylinder (2D slice:
// a box of its inner diameter, 40 mm) filled with about 28,800 particles is loaded by a
// servo-controlled indenter to a sequence of pressures; at each load, radial-pressure
// sensors on the wall (at heights along the axis) and axial-pressure sensors on the bottom
// (at distances from the axis) are read, with the force balance and the contact list.
// Sensor readings are averaged over both side walls (radial) and both halves of the
// bottom (axial), which the slice's symmetry allows, and over several samples in time.
#include <cstddef>
#include <vector>

#include "dem/measurements.hpp"
#include "dem/progress.hpp"
#include "dem/scenarios/box_bed.hpp"
#include "dem/scenarios/pressure_loading.hpp"

namespace hgmf::dem {

/// The slice's box and the loading (pressure_loading.hpp).
struct PressureTransferParams : PressureLoadingParams {
  BoxBedParams box{};
};

struct LoadStage {
  double load_Pa = 0.0;
  double indenter_pressure_Pa = 0.0;       ///< achieved (time average)
  double indenter_force_N_per_m = 0.0;     ///< pushing down on the bed
  double bottom_force_N_per_m = 0.0;       ///< the bottom pushing up
  double side_wall_support_N_per_m = 0.0;  ///< upward friction of both side walls on the bed
  double bed_weight_N_per_m = 0.0;
  double settling_ratio = 0.0;
  std::size_t n_steps = 0;
  std::vector<ContactRecord> contacts;  ///< at the end of the stage
};

struct PressureTransferResult {
  std::vector<PressureSensorReading> sensors;
  std::vector<LoadStage> stages;
  BedReport bed;
  double bed_height_m = 0.0;
  std::size_t n_particles = 0;
};

[[nodiscard]] PressureTransferResult run_pressure_transfer(const PressureTransferParams& params,
                                                           const ProgressCallback& progress = {});

}  // namespace hgmf::dem
