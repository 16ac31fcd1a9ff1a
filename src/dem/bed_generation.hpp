#pragma once
// Bed generation by the multi-layer under-compaction method (Jiang, Konrad & Leroueil
// 2003, "An efficient technique for generating homogeneous specimens for DEM studies",
// Computers and Geotechnics 30, 579-597; docs/dem.md).  The container is filled in
// n layers; layer k (1 = bottom) is compacted by a temporary platen to the porosity
//   n_k = n_target (1 + U_k),   U_k = U_1 (n - k) / (n - 1)   (U_n = 0),
// i.e. the lower layers are left looser, since compacting the layers above compacts them
// further; the whole bed ends near one uniform porosity.  Then the bed settles under
// gravity.  Seeded: a seed reproduces the bed bit for bit.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/dem_system.hpp"
#include "dem/progress.hpp"

namespace hgmf::dem {

/// What the case sets has no default (io builds it: bed.particle_diameters, bed.number_ratio,
/// bed.size_amplification, bed.layers, bed.target_porosity, bed.under_compaction, bed.seed,
/// bed.time_step_safety, bed.generation_local_damping; the count and the container come
/// from the scenario).  The numerical knobs of the method keep their defaults, measured in
/// docs/dem.md.
struct BedGenerationParams {
  /// Real particle diameters [m] and their number ratio.
  std::vector<double> real_diameters_m;
  std::vector<double> number_ratio;
  double size_amplification{};  ///< simulated diameters = amplification x real ones
  std::size_t n_particles{};
  std::size_t n_layers{};
  double target_porosity{};          ///< final 2D (area) porosity aimed at
  double bottom_under_compaction{};  ///< U_1 of Jiang et al. (2003)
  double x_min_m{};                  ///< container's inner horizontal extent
  double x_max_m{};
  double floor_y_m{};  ///< container's bottom
  /// Platen speeds.  The wave speed of the bed's contacts, c = d sqrt(kn_c / m) =
  /// sqrt(4 kn_c / (pi rho)), is about 250 m/s for 5# NMG at any size amplification; the
  /// platen moves at 1 % of it, a common quasi-static limit, and within slow_down_diameters
  /// (largest diameter) of the target at a speed falling in proportion to the distance left,
  /// down to 0.1 % of c.
  double platen_speed_m_per_s = 2.5;
  double platen_final_speed_m_per_s = 0.25;
  double slow_down_diameters = 2.0;
  double platen_release_speed_m_per_s = 0.1;  ///< unloading speed after each layer
  /// The hold after a layer's compaction ends when settling_ratio() falls below
  /// hold_settled_ratio, or after max_hold_periods periods T = 4 H / c of the bed's lowest
  /// elastic mode (H the bed height, c = d_min sqrt(k_max / m_min) the contact wave speed).
  /// The elastic transient of the platen's push dies out within a few T with local damping
  /// 0.7; what can go on for 1e5 steps (measured: 2e5-4e5 steps to reach 2e-3 in the small
  /// coupled case) is the slow creep of the under-compacted, loose by design, layers, which
  /// the compaction of the next layer overrides.  The final settling under gravity ends at
  /// settled_ratio, or after max_final_settle_periods T; BedReport says which.
  double hold_settled_ratio = 1e-2;
  double max_hold_periods = 5.0;
  double settled_ratio = 2e-3;
  double max_final_settle_periods = 10.0;
  std::size_t max_steps_per_stage = 400000;  ///< bound on a compaction or a release
  /// Solid fraction of the zone where each layer's disks are placed at random before its
  /// compaction (random sequential addition jams near 0.55 in 2D).  A denser placement
  /// shortens the platen's travel, but 0.5 left the default bed less homogeneous and a
  /// small bed looser (measured, docs/dem.md): 0.35 stays.
  double placement_solid_fraction = 0.35;
  /// The generation's time step (safety x critical step, DemSystem: the case's
  /// bed.time_step_safety) and local damping (bed.generation_local_damping, PFC's standard
  /// 0.7 for generation, apart from the run's bed.local_damping); no dashpots.  The
  /// system's own are restored at the end.
  double time_step_safety{};
  double local_damping{};
  std::uint64_t seed{};
  std::size_t n_porosity_bands = 6;  ///< horizontal bands for the homogeneity report
};

/// The fields of BedGenerationParams as validate() names them (ParameterError).
enum class BedGenerationField {
  diameters,
  number_ratio,
  size_amplification,
  n_layers,
  target_porosity,
  bottom_under_compaction,
  time_step_safety,
  local_damping,
  count
};

/// Throws ParameterError<BedGenerationField> for settings the generation cannot use: no
/// diameter or a non-positive one, not one number ratio per diameter, no layer, a porosity
/// outside (0, 1) or one that the under-compaction pushes to 1, a time-step safety outside
/// (0, 1], a local damping outside [0, 1).  The count and the container are the scenario's
/// (generate_bed checks them).
void validate(const BedGenerationParams& params);

/// One stage of the generation: a layer's compaction (platen moving down), its hold
/// (platen fixed until the layer settles), its release (platen raised until free), or the
/// final settling under gravity.
enum class BedStageKind { compaction, hold, release, final_settling };

struct BedStageRecord {
  std::size_t layer = 0;  ///< 0-based; the final settling has n_layers
  BedStageKind kind = BedStageKind::compaction;
  std::size_t n_particles = 0;  ///< in the system during the stage
  std::size_t n_steps = 0;
  std::size_t n_list_builds = 0;
  double seconds = 0.0;         ///< wall-clock time of the stage [s]
  double settling_ratio = 0.0;  ///< DemSystem::settling_ratio() at its end
};

[[nodiscard]] const char* stage_name(BedStageKind kind) noexcept;

struct BedReport {
  std::size_t n_particles = 0;
  double bed_top_m = 0.0;             ///< highest particle top
  double porosity = 0.0;              ///< over the bed without its top diameter
  std::vector<double> band_porosity;  ///< from the bottom up
  double porosity_spread = 0.0;       ///< standard deviation of band_porosity
  /// Sphere beds only (empty for disks): the volume porosity of the bulk, at 0, 1, 2, ...
  /// largest diameters from every wall, the axis and the measured top
  /// (spheres/sphere_bulk_porosity.hpp); NaN where nothing is left at that inset.
  std::vector<double> bulk_porosity_by_inset;
  std::size_t n_steps = 0;
  double final_settling_ratio = 0.0;  ///< DemSystem::settling_ratio() at the end
  /// The container's upward reaction over the bed's weight at the end (1 for a bed at
  /// rest on its walls; what is missing is held by the local damping, docs/dem.md).
  double weight_carried_fraction = 0.0;
  std::vector<BedStageRecord> stages;  ///< in the order run
};

/// The simulated diameters in number ratio, for n particles, in a seeded random order.
[[nodiscard]] std::vector<double> particle_diameters(const BedGenerationParams& params,
                                                     std::size_t n, std::uint64_t seed);

/// Fills the container (walls already in `system`) with a bed of `material` particles.
/// `progress` hears the layer and stage; `interrupted` is polled at least every 100 steps
/// (and between particles placed): when it returns true the generation stops with
/// hgmf::Interrupted, leaving `system` part-filled (the caller discards it; a seeded
/// generation started again gives the same bed).
BedReport generate_bed(DemSystem& system, MaterialIndex material, const BedGenerationParams& params,
                       const ProgressCallback& progress = {},
                       const InterruptCheck& interrupted = {});

/// Porosity of the bed between floor_y and top_y in n_bands horizontal bands over
/// [x_min, x_max] (exact disk-band intersection areas).
[[nodiscard]] BedReport measure_bed(const DemSystem& system, double x_min_m, double x_max_m,
                                    double floor_y_m, std::size_t n_bands);

/// Area of a disk (centre height y_c, radius r) between heights y0 < y1 [m^2].
[[nodiscard]] double disk_area_between(double y0_m, double y1_m, double centre_y_m,
                                       double radius_m) noexcept;

}  // namespace hgmf::dem
