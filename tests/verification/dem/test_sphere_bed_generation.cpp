// The round bed's generation (a sector of spheres by the multi-layer under-compaction of
// Jiang et al. 2003, the disk bed's schedule): the volume porosity against an exact
// arrangement, the seed's and the thread count's reproducibility, the bed's porosity near
// its target and homogeneous over its height, and the bed at rest on its container.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/constants.hpp"
#include "dem/spheres/sphere_bed_generation.hpp"
#include "support/dem_defaults.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

TEST(SphereBedGeneration, SphereSlabVolume) {
  const double r = 2.0;
  const double whole = 4.0 / 3.0 * pi * r * r * r;
  EXPECT_NEAR(sphere_volume_between(-5.0, 5.0, 0.0, r), whole, 1e-12);
  EXPECT_NEAR(sphere_volume_between(-5.0, 0.0, 0.0, r), 0.5 * whole, 1e-12);
  // A cap of height h = r / 2: pi h^2 (3 r - h) / 3.
  const double h = 0.5 * r;
  EXPECT_NEAR(sphere_volume_between(-r, -r + h, 0.0, r), pi * h * h * (3.0 * r - h) / 3.0, 1e-12);
  EXPECT_NEAR(sphere_volume_between(0.5, 1.0, 0.0, r) + sphere_volume_between(-1.0, 0.5, 0.0, r),
              sphere_volume_between(-1.0, 1.0, 0.0, r), 1e-12);
}

TEST(SphereBedGeneration, SectorContainerChecks) {
  const double d = 3.5e-4;
  // A core of 2 d / Theta: 30 deg in a 10 mm chamber gives r_core = 1.34 mm.
  const SectorContainer c = make_sector_container(10e-3, 0.0, 0.02, pi / 6.0, SectorAxis::core, d);
  EXPECT_NEAR(c.core_radius_m, 2.0 * d / (pi / 6.0), 1e-15);
  EXPECT_NEAR(sector_area_m2(c), 0.5 * pi / 6.0 * (1e-4 - c.core_radius_m * c.core_radius_m),
              1e-18);
  // Too narrow: the core reaches the wall.
  EXPECT_THROW((void)make_sector_container(2e-3, 0.0, 0.02, 0.2, SectorAxis::core, d), InputError);
  // Mirrors close 90 and 180 deg only.
  EXPECT_NO_THROW((void)make_sector_container(2e-3, 0.0, 0.02, 0.5 * pi, SectorAxis::mirror, d));
  EXPECT_NO_THROW((void)make_sector_container(2e-3, 0.0, 0.02, pi, SectorAxis::mirror, d));
  EXPECT_THROW((void)make_sector_container(2e-3, 0.0, 0.02, pi / 3.0, SectorAxis::mirror, d),
               InputError);
  EXPECT_THROW((void)make_sector_container(2e-3, 0.0, 0.02, 1.1 * pi, SectorAxis::core, d),
               InputError);
}

// An exact arrangement: four layers of equal spheres on a square lattice in a quadrant,
// touching layer on layer.  The slabs reach one diameter below the top (floor + 6 r), so
// each of three slabs 2 r high holds one whole layer: its porosity is
// 1 - n_layer (4/3) pi r^3 / ((pi/4) R^2 2 r), independent of the measurement's sums.
TEST(SphereBedGeneration, PorosityOfAKnownArrangement) {
  SphereSettings settings = sphere_testing::quiet_settings();
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  const double r = 1.5e-4;
  const double chamber = 2.2e-3;
  const SectorContainer container =
      make_sector_container(chamber, 0.0, 0.01, 0.5 * pi, SectorAxis::mirror, 2.0 * r);
  (void)add_sector_container(system, container, sphere_testing::sphere_wall_material(0.3),
                             sphere_testing::sphere_wall_material(0.3));
  std::size_t per_layer = 0;
  for (int layer = 0; layer < 4; ++layer) {
    per_layer = 0;
    for (int i = 0; i < 7; ++i) {
      for (int k = 0; k < 7; ++k) {
        const Vec3 p{r + 2.0 * r * i, r + 2.0 * r * layer, r + 2.0 * r * k};
        if (std::hypot(p.x, p.z) + r > chamber) continue;
        (void)system.add_sphere(p, r, m);
        ++per_layer;
      }
    }
  }
  const BedReport report = measure_sphere_bed(system, container, 3);
  const double expected = 1.0 - static_cast<double>(per_layer) * (4.0 / 3.0) * pi * r * r * r /
                                    (0.25 * pi * chamber * chamber * 2.0 * r);
  ASSERT_EQ(report.band_porosity.size(), 3U);
  for (const double band : report.band_porosity) EXPECT_NEAR(band, expected, 1e-12);
  EXPECT_NEAR(report.porosity, expected, 1e-12);
  EXPECT_NEAR(report.porosity_spread, 0.0, 1e-12);
  EXPECT_NEAR(report.bed_top_m, 8.0 * r, 1e-15);
}

struct GeneratedSphereBed {
  BedReport report;
  std::vector<Vec3> positions;  // by id
  double weight_carried_viscous = 0.0;
};

/// The container's upward reaction over the bed's weight.
double weight_carried(const SphereSystem& system) {
  double weight = 0.0;
  for (const double m : system.spheres().mass_kg) weight += 9.81 * m;
  double carried = 0.0;
  for (const PlaneWall& wall : system.walls()) carried -= wall.force_N.y;
  for (const RevolvedWall& wall : system.revolved_walls()) carried -= wall.force.axial_N;
  return carried / weight;
}

// A small bed: 200 spheres of the default mix (amplified 2.5 times), four layers, the
// sphere engine's test stiffnesses (no case key sets them yet for this test's purpose:
// the schedule holds for any stiffness).
GeneratedSphereBed generate(const SectorAxis axis, const double angle_rad, const double radius_m,
                            const std::uint64_t seed, const int threads) {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.gravity_m_per_s2 = {0.0, -9.81, 0.0};
  settings.damping = {0.7, 0.0, 0.0, true};
  settings.n_threads = threads;
  settings.min_spheres_for_threads = 0;  // threads from the first sphere on
  if (axis == SectorAxis::core) settings.periodic_sector_rad = angle_rad;
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  BedGenerationParams params = hgmf::testing::bed_generation_params();
  params.n_particles = 200;
  params.n_layers = 4;
  params.seed = seed;
  params.target_porosity = 0.36;
  params.n_porosity_bands = 4;
  const double max_diameter = 2.5 * 0.140e-3;
  const SectorContainer container =
      make_sector_container(radius_m, 0.0, 0.03, angle_rad, axis, max_diameter);
  (void)add_sector_container(system, container, sphere_testing::sphere_wall_material(0.15),
                             sphere_testing::sphere_wall_material(0.15));
  GeneratedSphereBed bed{generate_sphere_bed(system, m, params, container), {}};
  const SphereStore& s = system.spheres();
  for (std::size_t id = 0; id < s.size(); ++id) {
    bed.positions.push_back(s.position_m[s.index_of_id[id]]);
  }
  // At the generation's end the PFC local damping holds part of the weight (as in the
  // disk bed, docs/dem.md "What holds the generated bed").  Whether the packing itself
  // stands on its container: let it settle on viscous contact damping alone (zeta 0.3, no
  // local damping) for 4 ms (about 0.7 fall times sqrt(d / g) of a bead, hundreds of
  // periods of the bed's lowest elastic mode), then take the mean over 2 ms more (what the
  // container carries swings with the bed's slow vertical oscillation).
  system.set_damping({0.0, 0.3, 0.3, true});
  system.step(1);  // the caller's time step (0: chosen at the first step) comes back
  system.step(static_cast<std::size_t>(4e-3 / system.time_step_s()));
  const auto n_samples = static_cast<std::size_t>(2e-3 / system.time_step_s() / 100.0);
  for (std::size_t k = 0; k < n_samples; ++k) {
    system.step(100);
    bed.weight_carried_viscous += weight_carried(system) / static_cast<double>(n_samples);
  }
  return bed;
}

void print(const char* what, const GeneratedSphereBed& bed) {
  const BedReport& report = bed.report;
  std::printf("%s: carried after a viscous settle %.3f\n", what, bed.weight_carried_viscous);
  std::printf("%s: porosity %.4f, spread %.4f, bands:", what, report.porosity,
              report.porosity_spread);
  for (const double value : report.band_porosity) std::printf(" %.4f", value);
  std::printf(", bulk at 0-4 d_max:");
  for (const double value : report.bulk_porosity_by_inset) std::printf(" %.4f", value);
  std::printf(", %zu steps, weight carried %.3f, settling ratio %.2e\n", report.n_steps,
              report.weight_carried_fraction, report.final_settling_ratio);
  for (const BedStageRecord& stage : report.stages) {
    std::printf("  layer %zu %s: %zu steps, ratio %.2e\n", stage.layer, stage_name(stage.kind),
                stage.n_steps, stage.settling_ratio);
  }
}

void expect_a_good_bed(const GeneratedSphereBed& bed) {
  const BedReport& report = bed.report;
  EXPECT_EQ(report.n_particles, 200U);
  ASSERT_EQ(report.stages.size(), 3U * 4U + 1U);
  // The target is 0.36 (random close packing).  A bed this small (7 diameters across, four
  // slabs of 2 diameters) is mostly wall layer: the floor, the chamber and the core or
  // mirrors loosen the packing within about a diameter of them (porosity near 0.5 at a
  // wall, Benenati & Brosilow 1962, AIChE J. 8, 359), and the soft test spheres spring back
  // when the platen is released: 0.30-0.50 bounds it.
  EXPECT_GT(report.porosity, 0.30);
  EXPECT_LT(report.porosity, 0.50);
  // Homogeneity: a slab holds ~50 spheres, whose porosity scatters by about 0.02 by chance,
  // and the lowest slab holds the floor's wall layer; 0.04 allows both.
  EXPECT_LT(report.porosity_spread, 0.04);
  // The bulk porosity at an inset of 0 is the whole measured bed's (exact slabs against
  // the region's quadrature; only the spheres' overlaps with the walls differ).
  ASSERT_EQ(report.bulk_porosity_by_inset.size(), 5U);
  EXPECT_NEAR(report.bulk_porosity_by_inset[0], report.porosity, 2e-3);
  // At rest: without local damping the floor and walls carry the weight (the disk bed's
  // container carries 91-97 % after the same change, docs/dem.md); 0.9 asked.
  EXPECT_GT(bed.weight_carried_viscous, 0.9);
  EXPECT_LT(bed.weight_carried_viscous, 1.1);
}

TEST(SphereBedGeneration, MirrorQuadrantIsHomogeneousAndAtRest) {
  const GeneratedSphereBed bed = generate(SectorAxis::mirror, 0.5 * pi, 2.2e-3, 42, 1);
  print("mirror quadrant", bed);
  expect_a_good_bed(bed);
}

TEST(SphereBedGeneration, PeriodicSectorWithCoreIsReproducibleOnAnyThreadCount) {
  // 60 deg in a 3 mm chamber: r_core = 2 d / Theta = 0.67 mm.
  const GeneratedSphereBed bed = generate(SectorAxis::core, pi / 3.0, 3.0e-3, 7, 1);
  print("periodic 60 deg sector with core", bed);
  expect_a_good_bed(bed);
  const GeneratedSphereBed again = generate(SectorAxis::core, pi / 3.0, 3.0e-3, 7, 2);
  EXPECT_EQ(bed.positions, again.positions);  // bit for bit, one thread or two
  EXPECT_EQ(bed.report.n_steps, again.report.n_steps);
  // Another seed, another bed.
  BedGenerationParams params = hgmf::testing::bed_generation_params();
  EXPECT_NE(particle_diameters(params, 200, 7), particle_diameters(params, 200, 8));
}

}  // namespace
}  // namespace hgmf::dem
