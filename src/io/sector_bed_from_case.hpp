#pragma once
// The round bed (a sector of spheres, docs/dem.md "The round bed") as the case describes it:
// bed.geometry = "sector", bed.sector_angle, bed.sector_axis, bed.sphere_* keys.  The sphere
// stiffnesses are the sector's own [N/m], never converted from the slice's [N/m^2].
#include <cstddef>
#include <optional>

#include "dem/scenarios/confined_compression.hpp"
#include "dem/scenarios/sector_compression.hpp"
#include "io/case_reader.hpp"
#include "io/sector_bed_estimate.hpp"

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

/// The spheres a sector of the round chamber holds at bed.sphere_target_porosity, and
/// their memory (hgmf check).
[[nodiscard]] SectorBedEstimate estimate_sector_bed(const LoadedCase& loaded,
                                                    double chamber_diameter_m, double height_m);

}  // namespace hgmf::io
