#pragma once
// The DEM module's structs at the default case (io/case_schema.cpp), for the tests; built
// from io::default_case() in tests/support/defaults.cpp, so that this header includes no io.
#include "dem/bed_generation.hpp"
#include "dem/dem_system.hpp"
#include "dem/material.hpp"
#include "dem/scenarios/calibration.hpp"
#include "dem/scenarios/confined_compression.hpp"
#include "dem/scenarios/pressure_transfer.hpp"

namespace hgmf::testing {

/// 5# NMG beads (bed.*).
[[nodiscard]] dem::Material bead_material();
/// The chamber wall (bed.wall_*, bed.chamber_wall_friction).
[[nodiscard]] dem::WallMaterial chamber_wall_material();
/// Contact model, damping, gravity, time-step safety of the default case; 0 threads.
[[nodiscard]] dem::DemSettings dem_settings();
/// The bed generation of the default case (sizes, ratio, amplification, layers, porosity,
/// seed, its damping and time step); no count and no container (the test sets them).
[[nodiscard]] dem::BedGenerationParams bed_generation_params();
/// `hgmf compress`, `calibrate` and `pressure-test` of the default case.
[[nodiscard]] dem::ConfinedCompressionParams compression_params();
[[nodiscard]] dem::CalibrationParams calibration_params();
[[nodiscard]] dem::PressureTransferParams pressure_test_params();

}  // namespace hgmf::testing
