#pragma once
// The container of the DEM test scenarios: a 2D slice of the rigid cylinder, i.e. a box of
// the cylinder's inner diameter with a bottom and two side walls, filled by the
// multi-layer under-compaction method.  No defaults: io builds the parameters from the
// case (bed.*, compression.*, pressure_test.*; io/bed_from_case.hpp).
#include <cstddef>
#include <cstdint>

#include "dem/bed_generation.hpp"
#include "dem/dem_system.hpp"
#include "dem/progress.hpp"

namespace hgmf::dem {

struct BoxBedParams {
  Material material{};
  WallMaterial wall{};  ///< bottom and side walls
  DemSettings dem{};    ///< contact model, damping, gravity, time step, threads
  /// The bed: sizes, count, layers, porosity, seed; its container (x range, floor) is set
  /// by make_box_bed from width_m.
  BedGenerationParams bed{};
  double width_m{};  ///< inner width (the cylinder's diameter)
};

struct BoxBed {
  DemSystem system;
  MaterialIndex material = 0;
  WallId bottom = 0;
  WallId left = 0;
  WallId right = 0;
  double width_m = 0.0;
  BedReport bed;
};

/// Builds the box (walls tall enough for the loose layers) and generates the bed.
[[nodiscard]] BoxBed make_box_bed(const BoxBedParams& params,
                                  const ProgressCallback& progress = {});

/// The highest particle top [m].
[[nodiscard]] double highest_particle_top_m(const DemSystem& system);
/// Total solid area of the particles [m^2 per m depth].
[[nodiscard]] double particle_area_m2(const DemSystem& system);

}  // namespace hgmf::dem
