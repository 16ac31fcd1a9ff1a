// Bed generation by multi-layer under-compaction (Jiang et al. 2003): the bed must come
// out homogeneous over its height, and a seed must reproduce it.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/constants.hpp"
#include "dem/bed_generation.hpp"
#include "support/dem_defaults.hpp"

namespace hgmf::dem {
namespace {

struct GeneratedBed {
  BedReport report;
  std::vector<Vec2> positions;  // by id
};

GeneratedBed generate(const std::uint64_t seed) {
  DemSystem system(hgmf::testing::dem_settings());
  const MaterialIndex m = system.add_material(hgmf::testing::bead_material());
  const double width = 6e-3;
  system.add_wall(make_segment_wall({0, 0}, {width, 0}, hgmf::testing::chamber_wall_material()));
  system.add_wall(make_segment_wall({0, 0}, {0, 0.03}, hgmf::testing::chamber_wall_material()));
  system.add_wall(
      make_segment_wall({width, 0}, {width, 0.03}, hgmf::testing::chamber_wall_material()));
  BedGenerationParams params = hgmf::testing::bed_generation_params();
  params.n_particles = 400;
  params.n_layers = 4;
  params.x_max_m = width;
  params.seed = seed;
  params.n_porosity_bands = 4;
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
  BedGenerationParams params = hgmf::testing::bed_generation_params();
  EXPECT_NE(particle_diameters(params, 400, 42), particle_diameters(params, 400, 43));
}

// Every layer goes through its compaction, hold and release, in that order, then the bed
// settles once; the report's step count is the stages' sum.  The platen reaches each
// layer's target height (a compaction is not cut short by max_steps_per_stage), and the
// generation leaves the system's damping and time step as it found them.
TEST(BedGeneration, RunsEveryStageOfEveryLayer) {
  DemSettings settings = hgmf::testing::dem_settings();
  settings.damping.local_damping = 0.2;
  settings.time_step_s = 1e-7;
  DemSystem system(settings);
  const MaterialIndex m = system.add_material(hgmf::testing::bead_material());
  const double width = 4e-3;
  system.add_wall(make_segment_wall({0, 0}, {width, 0}, hgmf::testing::chamber_wall_material()));
  system.add_wall(make_segment_wall({0, 0}, {0, 0.02}, hgmf::testing::chamber_wall_material()));
  system.add_wall(
      make_segment_wall({width, 0}, {width, 0.02}, hgmf::testing::chamber_wall_material()));
  BedGenerationParams params = hgmf::testing::bed_generation_params();
  params.n_particles = 150;
  params.n_layers = 3;
  params.x_max_m = width;
  const BedReport report = generate_bed(system, m, params);
  ASSERT_EQ(report.stages.size(), 3 * params.n_layers + 1);
  const BedStageKind order[] = {BedStageKind::compaction, BedStageKind::hold,
                                BedStageKind::release};
  std::size_t total = 0;
  for (std::size_t i = 0; i < report.stages.size(); ++i) {
    const BedStageRecord& stage = report.stages[i];
    total += stage.n_steps;
    EXPECT_GT(stage.n_steps, 0U);
    if (i + 1 == report.stages.size()) {
      EXPECT_EQ(stage.kind, BedStageKind::final_settling);
      EXPECT_EQ(stage.layer, params.n_layers);
    } else {
      EXPECT_EQ(stage.kind, order[i % 3]);
      EXPECT_EQ(stage.layer, i / 3);
      EXPECT_EQ(stage.n_particles, params.n_particles * (i / 3 + 1) / params.n_layers);
    }
    if (stage.kind == BedStageKind::compaction) {
      EXPECT_LT(stage.n_steps, params.max_steps_per_stage);
    }
  }
  EXPECT_EQ(total, report.n_steps);
  EXPECT_EQ(system.settings().damping.local_damping, 0.2);
  EXPECT_EQ(system.time_step_s(), 1e-7);
}

TEST(BedGeneration, DiameterMixFollowsRatio) {
  BedGenerationParams params = hgmf::testing::bed_generation_params();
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
