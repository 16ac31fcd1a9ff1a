// Bed generation by multi-layer under-compaction (Jiang et al. 2003): the bed must come
// out homogeneous over its height, and a seed must reproduce it.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/constants.hpp"
#include "dem/bed_generation.hpp"

namespace hgmf::dem {
namespace {

struct GeneratedBed {
  BedReport report;
  std::vector<Vec2> positions;  // by id
};

GeneratedBed generate(const std::uint64_t seed) {
  DemSystem system;
  const MaterialIndex m = system.add_material(Material{});
  const double width = 6e-3;
  system.add_wall(make_segment_wall({0, 0}, {width, 0}, WallMaterial{}));
  system.add_wall(make_segment_wall({0, 0}, {0, 0.03}, WallMaterial{}));
  system.add_wall(make_segment_wall({width, 0}, {width, 0.03}, WallMaterial{}));
  BedGenerationParams params;
  params.n_particles = 400;
  params.n_layers = 4;
  params.x_max_m = width;
  params.seed = seed;
  params.n_porosity_bands = 4;
  params.platen_speed_m_per_s = 2.0;
  GeneratedBed bed{generate_bed(system, m, params), {}};
  const ParticleStore& p = system.particles();
  for (std::size_t id = 0; id < p.size(); ++id)
    bed.positions.push_back(p.position_m[p.index_of_id[id]]);
  return bed;
}

TEST(BedGeneration, IsHomogeneousOverHeightAndReproducible) {
  const GeneratedBed bed = generate(42);
  std::printf("porosity %.4f, spread %.4f, bands:", bed.report.porosity,
              bed.report.porosity_spread);
  for (const double value : bed.report.band_porosity) std::printf(" %.4f", value);
  std::printf(", %zu steps\n", bed.report.n_steps);
  EXPECT_EQ(bed.report.n_particles, 400U);
  // Dense 2D packings of this size mix lie near porosity 0.15-0.22; the target is 0.18.
  EXPECT_GT(bed.report.porosity, 0.12);
  EXPECT_LT(bed.report.porosity, 0.24);
  // Homogeneity: bands of about 6 particle rows fluctuate by about 0.01 by chance alone
  // (a band holds ~100 disks); a layered bed without under-compaction would show a
  // trend of several hundredths.  0.02 allows the chance part with margin.
  EXPECT_LT(bed.report.porosity_spread, 0.02);
  const GeneratedBed again = generate(42);
  EXPECT_EQ(bed.positions, again.positions);  // bit for bit
  // Another seed gives another bed (its size order already differs).
  BedGenerationParams params;
  EXPECT_NE(particle_diameters(params, 400, 42), particle_diameters(params, 400, 43));
}

TEST(BedGeneration, DiameterMixFollowsRatio) {
  BedGenerationParams params;
  const std::vector<double> d = particle_diameters(params, 400, 1);
  std::size_t small = 0, middle = 0, large = 0;
  for (const double value : d) {
    small += value == 2.5 * 0.117e-3;
    middle += value == 2.5 * 0.125e-3;
    large += value == 2.5 * 0.140e-3;
  }
  EXPECT_EQ(small, 100U);
  EXPECT_EQ(middle, 200U);
  EXPECT_EQ(large, 100U);
}

TEST(BedGeneration, DiskBandArea) {
  // Half a disk below its centre line, all of it across a band that covers it.
  EXPECT_NEAR(disk_area_between(-1.0, 0.0, 0.0, 1.0), 0.5 * pi, 1e-12);
  EXPECT_NEAR(disk_area_between(-2.0, 2.0, 0.0, 1.0), pi, 1e-12);
}

}  // namespace
}  // namespace hgmf::dem
