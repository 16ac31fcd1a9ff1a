#pragma once
// The round bed (a sector of spheres, docs/dem.md "The round bed") as the case describes it:
// bed.geometry = "sector", bed.sector_angle, bed.sector_axis, bed.sphere_* keys.  The sphere
// stiffnesses are the sector's own [N/m], never converted from the slice's [N/m^2].
#include <cstddef>
#include <optional>

#include "core/errors.hpp"
#include "coupling/sector_bed.hpp"
#include "dem/scenarios/confined_compression.hpp"
#include "dem/scenarios/pressure_transfer.hpp"
#include "dem/scenarios/sector_compression.hpp"
#include "dem/scenarios/sector_pressure_transfer.hpp"
#include "io/case_reader.hpp"
#include "io/refusable.hpp"

namespace hgmf::io {

/// The sector bed of a scenario in a cylinder of this diameter, its schedule from bed.*
/// (its target porosity bed.sphere_target_porosity), `n_particles` spheres.  Throws
/// InputError naming bed.sphere_normal_stiffness or bed.sphere_shear_stiffness while they
/// are not set, and bed.sector_angle for a sector that no cylinder holds (mirror planes at
/// another angle than 90 or 180 deg).  Whether this cylinder holds the sector is its
/// scenario's refusal (below).
[[nodiscard]] dem::SectorBedParams make_sector_bed_params(const LoadedCase& loaded,
                                                          const dem::BedGenerationParams& schedule,
                                                          double cylinder_diameter_m,
                                                          std::size_t n_particles);

/// `hgmf compress` (and calibrate) in the round: the slice's compression.* settings on a
/// sector bed; refused (naming bed.sector_angle, bed.sector_axis) where the sector does not
/// fit compression.cylinder_diameter.
[[nodiscard]] Refusable<dem::SectorCompressionParams> make_sector_compression_params(
    const LoadedCase& loaded, const dem::ConfinedCompressionParams& slice);

/// `hgmf pressure-test` in the round: the slice's pressure_test.* settings (loads, sensors,
/// servo, the cylinder's diameter, the count as spheres) on a sector bed; refused where the
/// sector does not fit pressure_test.cylinder_diameter.
[[nodiscard]] Refusable<dem::SectorPressureTransferParams> make_sector_pressure_test_params(
    const LoadedCase& loaded, const dem::PressureTransferParams& slice);

/// The coupled run's sector bed (hgmf run with bed.geometry = "sector"): the axis
/// (bed.sector_axis "core": periodic faces and a core; "mirror": the quadrant's mirror
/// planes: the quadrant, whatever bed.sector_angle says; hgmf run refuses another angle), the
/// angle, the sphere stiffnesses (a tool's 0:
/// the sphere's) and bed.sphere_target_porosity.  Throws InputError naming the key for the
/// sphere stiffnesses and a sector that no cylinder holds; whether the chamber holds the
/// sector is run_sector_refusal's.
[[nodiscard]] coupling::SectorBedParameters make_run_sector_parameters(const LoadedCase& loaded);

/// hgmf run's (and each sweep case's) refusal of a sector bed, or none: a sector that the
/// chamber (tools.chamber_diameter) cannot hold, then mirror planes at another angle than the
/// quadrant's 90 deg (the run's bed has the quadrant's two planes only).  The InputError
/// names bed.sector_angle and bed.sector_axis at the file and line that set them.
[[nodiscard]] std::optional<InputError> run_sector_refusal(const LoadedCase& loaded);

}  // namespace hgmf::io
