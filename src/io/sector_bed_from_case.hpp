#pragma once
// The round bed (a sector of spheres, docs/dem.md "The round bed") as the case describes it:
// bed.geometry = "sector", bed.sector_angle, bed.sector_axis, bed.sphere_* keys.  The sphere
// stiffnesses are the sector's own [N/m], never converted from the slice's [N/m^2].
#include <cstddef>
#include <optional>

#include "coupling/sector_bed.hpp"
#include "dem/scenarios/confined_compression.hpp"
#include "dem/scenarios/pressure_transfer.hpp"
#include "dem/scenarios/sector_compression.hpp"
#include "dem/scenarios/sector_pressure_transfer.hpp"
#include "io/case_reader.hpp"

namespace hgmf::io {

/// The sector bed of a scenario in a cylinder of this diameter, its schedule from bed.*
/// (its target porosity bed.sphere_target_porosity), `n_particles` spheres.  Throws
/// InputError naming bed.sphere_normal_stiffness or bed.sphere_shear_stiffness while they
/// are not set, and bed.sector_angle or bed.sector_axis for a sector the cylinder refuses.
[[nodiscard]] dem::SectorBedParams make_sector_bed_params(const LoadedCase& loaded,
                                                          const dem::BedGenerationParams& schedule,
                                                          double cylinder_diameter_m,
                                                          std::size_t n_particles);

/// `hgmf compress` in the round: the slice's compression.* settings on a sector bed.
[[nodiscard]] dem::SectorCompressionParams make_sector_compression_params(
    const LoadedCase& loaded, const dem::ConfinedCompressionParams& slice);

/// `hgmf pressure-test` in the round: the slice's pressure_test.* settings (loads, sensors,
/// servo, the cylinder's diameter, the count as spheres) on a sector bed.
[[nodiscard]] dem::SectorPressureTransferParams make_sector_pressure_test_params(
    const LoadedCase& loaded, const dem::PressureTransferParams& slice);

/// The coupled run's sector bed (hgmf run with bed.geometry = "sector"): the axis
/// (bed.sector_axis "core": periodic faces and a core; "mirror": the quadrant's mirror
/// planes: the quadrant, whatever bed.sector_angle says; hgmf run refuses another angle), the
/// angle, the sphere stiffnesses (a tool's 0:
/// the sphere's) and bed.sphere_target_porosity.  Throws InputError naming the key.
[[nodiscard]] coupling::SectorBedParameters make_run_sector_parameters(const LoadedCase& loaded);

}  // namespace hgmf::io
