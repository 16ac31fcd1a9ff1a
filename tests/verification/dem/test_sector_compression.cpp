// Confined compression in the round (a mirror quadrant of spheres): the sector's indenter
// force stands for the ring's, so the axial stress F (2 pi / Theta) / (pi R^2) is a
// compression (> 0) that grows with the strain, and the porosity falls as the volume
// V_solid / (Theta / 2 R^2 h) says.
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "dem/scenarios/sector_compression.hpp"
#include "support/dem_defaults.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

TEST(SectorCompression, StressIsACompressionThatGrowsWithStrain) {
  SectorCompressionParams params;
  params.bed.material = sphere_testing::sphere_material();
  params.bed.wall = sphere_testing::sphere_wall_material(0.15);
  params.bed.settings = sphere_testing::quiet_settings();
  params.bed.settings.gravity_m_per_s2 = {0.0, -9.81, 0.0};
  params.bed.settings.damping = {0.7, 0.0, 0.0, true};
  params.bed.bed = hgmf::testing::bed_generation_params();
  params.bed.bed.n_particles = 200;
  params.bed.bed.n_layers = 2;
  params.bed.bed.target_porosity = 0.36;
  params.bed.radius_m = 2.2e-3;
  params.bed.sector_angle_rad = 0.5 * pi;
  params.bed.axis = SectorAxis::mirror;
  params.indenter_speed_m_per_s = 0.02;
  params.max_axial_strain = 0.02;
  params.max_axial_stress_Pa = 1e9;
  params.n_points = 10;
  const ConfinedCompressionResult result = run_sector_compression(params);
  ASSERT_EQ(result.curve.size(), 11U);
  EXPECT_EQ(result.n_particles, 200U);
  // Before the indenter touches, the porosity over the whole height is close to the
  // generation's (the report leaves the top diameter out: a few hundredths apart).
  EXPECT_NEAR(result.curve.front().porosity, result.bed.porosity, 0.08);
  for (std::size_t k = 1; k < result.curve.size(); ++k) {
    EXPECT_LT(result.curve[k].porosity, result.curve[k - 1].porosity);
  }
  const CurvePoint& last = result.curve.back();
  const CurvePoint& half = result.curve[result.curve.size() / 2];
  EXPECT_GT(last.axial_stress_Pa, 0.0);
  EXPECT_GT(last.axial_stress_Pa, half.axial_stress_Pa);
  EXPECT_NEAR(last.axial_strain, 0.02, 0.002);
}

}  // namespace
}  // namespace hgmf::dem
