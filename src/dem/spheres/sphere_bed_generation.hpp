#pragma once
// The round bed's generation: a sector 0 <= phi < Theta of the round chamber (radius R, floor
// at y0) filled with spheres by the multi-layer under-compaction method of Jiang, Konrad &
// Leroueil (2003), the schedule the disk bed runs (layered_generation.hpp), bound here to a
// SphereSystem.  The axis is closed either by the periodic faces with a frictionless core
// r_core = 2 d_max / Theta (the system's periodic_sector_rad = Theta), or by mirror planes
// for Theta = 90 or 180 deg (no periodic faces).  The platen is a plane normal to the axis.
// The porosity is a 3D volume porosity (docs/dem.md, "The round bed").
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dem/bed_generation.hpp"
#include "dem/progress.hpp"
#include "dem/spheres/sphere_system.hpp"

namespace hgmf::dem {

/// How a sector's axis is closed.
enum class SectorAxis {
  core,   ///< periodic faces and a frictionless revolved core r_core = 2 d_max / Theta
  mirror  ///< frictionless mirror planes phi = 0 and phi = Theta (Theta = 90 or 180 deg)
};

struct SectorContainer {
  double radius_m{};          ///< the chamber's inner radius R
  double floor_y_m{};         ///< the chamber's floor
  double height_m{};          ///< the chamber wall's height above the floor
  double sector_angle_rad{};  ///< Theta
  SectorAxis axis = SectorAxis::core;
  double core_radius_m = 0.0;  ///< r_core (0 with mirror planes)
};

/// The container for beads of largest diameter d_max: r_core = 2 d_max / Theta with a core,
/// 0 with mirrors.  Throws InputError for Theta outside (0, 180] deg, mirror planes at
/// another angle than 90 or 180 deg, or an annulus R - r_core narrower than two largest
/// beads (the sector is then too narrow for the chamber: the message says the smallest
/// angle that fits).
[[nodiscard]] SectorContainer make_sector_container(double radius_m, double floor_y_m,
                                                    double height_m, double sector_angle_rad,
                                                    SectorAxis axis, double max_diameter_m);

/// Adds the container's walls to `system`: the floor (a plane normal to the axis), the
/// chamber cylinder and the core (revolved walls; the core frictionless) or the mirror
/// planes (frictionless planes).  Returns the index of the chamber's revolved wall.  Throws
/// InputError where the system's periodic sector does not match the axis (a core needs
/// periodic_sector_rad = Theta, mirrors none).
std::size_t add_sector_container(SphereSystem& system, const SectorContainer& container,
                                 const SphereWallMaterial& chamber,
                                 const SphereWallMaterial& floor);

/// Volume of a sphere (centre height y_c, radius r) between heights y0 < y1 [m^3] (the
/// spherical cap pi h^2 (3 r - h) / 3 below each height).
[[nodiscard]] double sphere_volume_between(double y0_m, double y1_m, double centre_y_m,
                                           double radius_m) noexcept;

/// The container's horizontal area inside the sector, Theta / 2 (R^2 - r_core^2) [m^2].
[[nodiscard]] double sector_area_m2(const SectorContainer& container) noexcept;

/// Volume porosity of the bed between the floor and one largest diameter below its top, in
/// n_bands horizontal slabs (exact sphere-slab volumes; each sphere's whole volume counts
/// once, its part beyond a periodic face standing for its partners' parts that come in).
[[nodiscard]] BedReport measure_sphere_bed(const SphereSystem& system,
                                           const SectorContainer& container, std::size_t n_bands);

/// Mean unbalanced force over mean contact force (pairs and walls), as
/// DemSystem::settling_ratio(); +infinity without contacts.
[[nodiscard]] double sphere_settling_ratio(const SphereSystem& system);

/// Memory of one sphere of a dense bed [bytes]: its arrays in SphereStore and 7 entries of
/// the pair list (a half list: a dense random packing has about 6 contacts per sphere,
/// Bernal & Mason 1960, and the Verlet skin lists about as many near neighbours again) with
/// its wall entries and cell grid slot.  An estimate for hgmf check, not a measurement.
[[nodiscard]] double estimated_bytes_per_sphere() noexcept;

/// Fills the container (its walls added by add_sector_container) with spheres of
/// `material`.  `params` gives the schedule as for disks (its x_min, x_max and floor are not
/// read; target_porosity is the volume porosity aimed at).  Placement: random sequential,
/// uniform in the sector's volume (rho^2 uniform), clear of the container's walls and, across
/// the periodic faces, of the partners' images.  Seeded, bit for bit; the thread count does
/// not change it.  The platen is a plane wall added to `system` and parked out of reach after
/// the last layer (its index is the last plane wall).  Interrupt as generate_bed.
BedReport generate_sphere_bed(SphereSystem& system, MaterialIndex material,
                              const BedGenerationParams& params, const SectorContainer& container,
                              const ProgressCallback& progress = {},
                              const InterruptCheck& interrupted = {});

}  // namespace hgmf::dem
