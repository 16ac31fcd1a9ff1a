#pragma once
// Confined (uniaxial) compression in the round: a sector 0 <= phi < Theta of the rigid
// cylinder filled with spheres (spheres/sphere_bed_generation.hpp), the indenter a plane
// normal to the axis driven down at a constant speed.  The sector's indenter force F stands
// for the ring's F 2 pi / Theta (sector_ring_loads.hpp), so the axial stress is
// F (2 pi / Theta) / (pi R^2).  The loading and its sampling are the slice's
// (compression_curve.hpp); the curve has the slice's columns (porosity: 3D, by volume).
#include <cstddef>
#include <span>

#include "dem/bed_generation.hpp"
#include "dem/progress.hpp"
#include "dem/scenarios/calibration.hpp"
#include "dem/scenarios/confined_compression.hpp"
#include "dem/spheres/sphere_bed_generation.hpp"
#include "dem/spheres/sphere_system.hpp"

namespace hgmf::dem {

/// The sector bed of a DEM test scenario.  No defaults (io builds it from the case).
struct SectorBedParams {
  SphereMaterial material{};
  SphereWallMaterial wall{};  ///< chamber, floor and indenter
  SphereSettings settings{};  ///< its periodic_sector_rad is set from the axis
  BedGenerationParams bed{};  ///< the schedule, the count and the seed (x range not read)
  double radius_m{};          ///< the cylinder's inner radius R
  double sector_angle_rad{};  ///< Theta
  SectorAxis axis = SectorAxis::mirror;
};

struct SectorCompressionParams {
  SectorBedParams bed{};
  double indenter_speed_m_per_s{};
  double max_axial_strain{};
  double max_axial_stress_Pa{};
  std::size_t n_points{};
};

/// A generated sector bed in its container.
struct SectorBed {
  SphereSystem system;
  MaterialIndex material = 0;
  SectorContainer container{};
  BedReport bed;
  std::size_t floor_wall = 0;    ///< the floor's plane wall
  std::size_t chamber_wall = 0;  ///< the chamber's revolved wall
};

/// The container (walls tall enough for the loose placement of the last layer) and its bed.
/// Throws InputError for a sector the container refuses (make_sector_container).
[[nodiscard]] SectorBed make_sector_bed(const SectorBedParams& params,
                                        const ProgressCallback& progress = {});

/// Generates the bed and compresses it.  ConfinedCompressionResult::n_particles counts the
/// sector's spheres.
[[nodiscard]] ConfinedCompressionResult run_sector_compression(
    const SectorCompressionParams& params, const ProgressCallback& progress = {});

/// The compression stage alone on a prepared bed (consumed).
[[nodiscard]] std::vector<CurvePoint> compress_sector_bed(SectorBed bed,
                                                          const SectorCompressionParams& params,
                                                          double& initial_height_m,
                                                          const ProgressCallback& progress = {});

/// `hgmf calibrate` in the round: the sphere kn (and ks/kn) fitted to a measured curve by
/// the slice's search (calibration.hpp, fit_stiffness) over `search` [N/m].  One bed is
/// generated with compression.bed.material (the initial guess) and reused for every trial,
/// as for disks.  The result's stiffness fields hold N/m.
[[nodiscard]] CalibrationResult calibrate_sector_stiffness(
    const SectorCompressionParams& compression, const StiffnessSearch& search,
    std::span<const MeasuredPoint> measured, const ProgressCallback& progress = {});

}  // namespace hgmf::dem
