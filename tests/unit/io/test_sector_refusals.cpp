// Each command refuses only the sector it makes: resolve_case keeps a sector too narrow for
// one command's chamber or cylinder as that command's refusal (io/refusable.hpp), which the
// command throws; a sector that no cylinder holds is refused by every command.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/case_reader.hpp"
#include "io/resolved_case.hpp"

namespace hgmf::io {
namespace {

/// A 10 deg sector with a core of beads 15 times their size: its core (about 24 mm) fits the
/// run's chamber (R = 45 mm), not the compression cylinder (R = 5 mm) or the pressure test's
/// (R = 20 mm) of the default case.
std::vector<std::string> core_sector(std::vector<std::string> more = {}) {
  std::vector<std::string> overrides{"bed.geometry=sector",
                                     "bed.sector_axis=core",
                                     "bed.sector_angle=10 deg",
                                     "bed.size_amplification=15",
                                     "bed.height=20 mm",
                                     "bed.sphere_normal_stiffness=1e6 N/m",
                                     "bed.sphere_shear_stiffness=4e5 N/m"};
  overrides.insert(overrides.end(), more.begin(), more.end());
  return overrides;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SectorRefusals, TheRunTakesASectorTooNarrowForTheCylinders) {
  const LoadedCase loaded = load_case(std::nullopt, core_sector());
  const ResolvedCase& resolved = loaded.resolved;
  EXPECT_FALSE(resolved.run_sector_refusal.has_value());
  EXPECT_GT(resolved.bed_estimate.n_particles, 0U);
  ASSERT_TRUE(resolved.sector_compression.has_value());
  ASSERT_TRUE(resolved.sector_compression->refusal.has_value());
  const InputError& compress = *resolved.sector_compression->refusal;
  EXPECT_EQ(compress.file(), "--set");
  EXPECT_EQ(compress.key(), "bed.sector_angle");
  EXPECT_TRUE(contains(compress.what(), "too narrow")) << compress.what();
  EXPECT_TRUE(contains(compress.what(), "R = 5 mm")) << compress.what();
  EXPECT_TRUE(contains(compress.what(), "compression.cylinder_diameter")) << compress.what();
  ASSERT_TRUE(resolved.sector_pressure_test.has_value());
  ASSERT_TRUE(resolved.sector_pressure_test->refusal.has_value());
  EXPECT_TRUE(contains(resolved.sector_pressure_test->refusal->what(), "R = 20 mm"));
  EXPECT_TRUE(
      contains(resolved.sector_pressure_test->refusal->what(), "pressure_test.cylinder_diameter"));
  // The estimates are made all the same (hgmf check prints them).
  EXPECT_GT(resolved.sector_compression_estimate.n_spheres, 0.0);
  EXPECT_GT(resolved.sector_pressure_test_estimate.n_spheres, 0.0);

  const std::vector<CommandRefusal> refusals = command_refusals(resolved);
  ASSERT_EQ(refusals.size(), 2U);
  EXPECT_EQ(refusals[0].commands, "compress / calibrate");
  EXPECT_EQ(refusals[1].commands, "pressure-test");
}

TEST(SectorRefusals, TheCommandThrowsItsStoredRefusal) {
  const LoadedCase loaded = load_case(std::nullopt, core_sector());
  const Refusable<dem::SectorCompressionParams>& compression = *loaded.resolved.sector_compression;
  try {
    (void)compression.runnable();
    ADD_FAILURE() << "hgmf compress took a sector its cylinder cannot hold";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), compression.refusal->what());
    EXPECT_EQ(error.key(), "bed.sector_angle");
  }
}

TEST(SectorRefusals, AWideEnoughCylinderTakesTheSector) {
  const LoadedCase loaded =
      load_case(std::nullopt, core_sector({"compression.cylinder_diameter=90 mm"}));
  EXPECT_FALSE(loaded.resolved.sector_compression->refusal.has_value());
  EXPECT_NO_THROW((void)loaded.resolved.sector_compression->runnable());
  EXPECT_TRUE(loaded.resolved.sector_pressure_test->refusal.has_value());
}

TEST(SectorRefusals, AChamberTooNarrowRefusesTheRunAlone) {
  // 3 deg: a core of about 80 mm, beyond the chamber's 45 mm; the cylinders widened to hold it.
  const LoadedCase loaded = load_case(
      std::nullopt, core_sector({"bed.sector_angle=3 deg", "compression.cylinder_diameter=400 mm",
                                 "pressure_test.cylinder_diameter=400 mm"}));
  ASSERT_TRUE(loaded.resolved.run_sector_refusal.has_value());
  const InputError& run = *loaded.resolved.run_sector_refusal;
  EXPECT_EQ(run.key(), "bed.sector_angle");
  EXPECT_TRUE(contains(run.what(), "R = 45 mm")) << run.what();
  EXPECT_TRUE(contains(run.what(), "tools.chamber_diameter")) << run.what();
  EXPECT_FALSE(loaded.resolved.sector_compression->refusal.has_value());
  EXPECT_FALSE(loaded.resolved.sector_pressure_test->refusal.has_value());
  const std::vector<CommandRefusal> refusals = command_refusals(loaded.resolved);
  ASSERT_EQ(refusals.size(), 1U);
  EXPECT_EQ(refusals[0].commands, "run / sweep");
}

TEST(SectorRefusals, TheRunRefusesMirrorPlanesOtherThanTheQuadrants) {
  const LoadedCase loaded =
      load_case(std::nullopt, core_sector({"bed.sector_axis=mirror", "bed.sector_angle=180 deg"}));
  ASSERT_TRUE(loaded.resolved.run_sector_refusal.has_value());
  EXPECT_TRUE(contains(loaded.resolved.run_sector_refusal->what(), "quadrant only"));
  EXPECT_FALSE(loaded.resolved.sector_compression->refusal.has_value());
}

TEST(SectorRefusals, ASectorNoCylinderHoldsIsBadInputForEveryCommand) {
  try {
    (void)load_case(std::nullopt,
                    core_sector({"bed.sector_axis=mirror", "bed.sector_angle=60 deg"}));
    ADD_FAILURE() << "mirror planes at 60 deg were taken";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "bed.sector_angle");
    EXPECT_TRUE(contains(error.what(), "90 or 180 deg only")) << error.what();
  }
}

TEST(SectorRefusals, ASliceBedHasNone) {
  const LoadedCase loaded = load_case(std::nullopt, {});
  EXPECT_FALSE(loaded.resolved.run_sector_refusal.has_value());
  EXPECT_FALSE(loaded.resolved.sector_compression.has_value());
  EXPECT_TRUE(command_refusals(loaded.resolved).empty());
}

}  // namespace
}  // namespace hgmf::io
