#pragma once
// The container of the DEM test scenarios: a 2D slice of the rigid cylinder, i.e. a box of
// the cylinder's inner diameter with a bottom and two side walls, filled by the
// multi-layer under-compaction method.  Defaults are those of medium 5# NMG (spec
// section 2) and the chamber-wall friction of spec section 4.
#include <cstddef>
#include <cstdint>

#include "dem/bed_generation.hpp"
#include "dem/dem_system.hpp"
#include "dem/progress.hpp"

namespace hgmf::dem {

/// 5# NMG (spec section 2): kn 2.5e8 N/m^2, ks 1e8 N/m^2, mu 0.15, rho 2600 kg/m^3,
/// E 50 GPa, nu 0.25.
[[nodiscard]] Material nmg5_material();
/// The chamber wall: the particle's stiffness (spec: assumed equal), friction 0.15.
[[nodiscard]] WallMaterial chamber_wall_material();

struct BoxBedParams {
  Material material = nmg5_material();
  WallMaterial wall = chamber_wall_material();
  DampingParams damping{};  ///< PFC local damping 0.7 by default
  double width_m = 10e-3;   ///< inner width (the cylinder's diameter)
  std::size_t n_particles = 1500;
  std::size_t n_layers = 5;
  std::uint64_t seed = 1;
  double size_amplification = 2.5;
  int n_threads = 0;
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
