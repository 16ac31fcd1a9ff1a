#pragma once
// Bed generation by the multi-layer under-compaction method (Jiang, Konrad & Leroueil
// 2003, "An efficient technique for generating homogeneous specimens for DEM studies",
// Computers and Geotechnics 30, 579-597; spec section 2).  The container is filled in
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

struct BedGenerationParams {
  /// Real particle diameters [m] and their number ratio (spec section 2: 5# NMG).
  std::vector<double> real_diameters_m{0.117e-3, 0.125e-3, 0.140e-3};
  std::vector<double> number_ratio{1.0, 2.0, 1.0};
  double size_amplification = 2.5;  ///< simulated diameters = amplification x real ones
  std::size_t n_particles = 2000;
  std::size_t n_layers = 5;
  double target_porosity = 0.18;          ///< final 2D (area) porosity aimed at
  double bottom_under_compaction = 0.10;  ///< U_1 of Jiang et al. (2003)
  double x_min_m = 0.0;                   ///< container's inner horizontal extent
  double x_max_m = 10e-3;
  double floor_y_m = 0.0;  ///< container's bottom
  double platen_speed_m_per_s = 1.0;
  double platen_release_speed_m_per_s = 0.1;  ///< unloading speed after each layer
  double settled_ratio = 2e-3;                ///< settling_ratio() at which a stage is done
  std::size_t max_steps_per_stage = 400000;
  std::size_t max_final_settle_steps = 20000;  ///< settling under gravity at the end
  std::uint64_t seed = 1;
  std::size_t n_porosity_bands = 6;  ///< horizontal bands for the homogeneity report
};

struct BedReport {
  std::size_t n_particles = 0;
  double bed_top_m = 0.0;             ///< highest particle top
  double porosity = 0.0;              ///< over the bed without its top diameter
  std::vector<double> band_porosity;  ///< from the bottom up
  double porosity_spread = 0.0;       ///< standard deviation of band_porosity
  std::size_t n_steps = 0;
  double final_settling_ratio = 0.0;  ///< DemSystem::settling_ratio() at the end
};

/// The simulated diameters in number ratio, for n particles, in a seeded random order.
[[nodiscard]] std::vector<double> particle_diameters(const BedGenerationParams& params,
                                                     std::size_t n, std::uint64_t seed);

/// Fills the container (walls already in `system`) with a bed of `material` particles.
BedReport generate_bed(DemSystem& system, MaterialIndex material, const BedGenerationParams& params,
                       const ProgressCallback& progress = {});

/// Porosity of the bed between floor_y and top_y in n_bands horizontal bands over
/// [x_min, x_max] (exact disk-band intersection areas).
[[nodiscard]] BedReport measure_bed(const DemSystem& system, double x_min_m, double x_max_m,
                                    double floor_y_m, std::size_t n_bands);

/// Area of a disk (centre height y_c, radius r) between heights y0 < y1 [m^2].
[[nodiscard]] double disk_area_between(double y0_m, double y1_m, double centre_y_m,
                                       double radius_m) noexcept;

}  // namespace hgmf::dem
