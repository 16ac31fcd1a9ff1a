#pragma once
// The granule bed (medium 5# NMG, spec section 2) as the case describes it: particle and
// wall materials, damping, contact law, bed generation, and the DEM test scenarios.
#include "dem/scenarios/calibration.hpp"
#include "dem/scenarios/confined_compression.hpp"
#include "dem/scenarios/pressure_transfer.hpp"
#include "io/case_spec.hpp"

namespace hgmf::io {

[[nodiscard]] dem::Material make_bed_material(const CaseSpec& spec);
/// The chamber (cylinder) wall: bed.wall_* stiffnesses, bed.chamber_wall_friction.
[[nodiscard]] dem::WallMaterial make_chamber_wall_material(const CaseSpec& spec);
[[nodiscard]] dem::DampingParams make_damping(const CaseSpec& spec);
[[nodiscard]] dem::ContactModel make_contact_model(const CaseSpec& spec);

/// A box bed (a 2D slice of a cylinder of `width_m`) with the case's bed keys.
[[nodiscard]] dem::BoxBedParams make_box_bed_params(const CaseSpec& spec, double width_m,
                                                    std::int64_t n_particles,
                                                    std::int64_t n_layers);

[[nodiscard]] dem::ConfinedCompressionParams make_compression_params(const CaseSpec& spec);
[[nodiscard]] dem::CalibrationParams make_calibration_params(const CaseSpec& spec);
[[nodiscard]] dem::PressureTransferParams make_pressure_test_params(const CaseSpec& spec);

}  // namespace hgmf::io
