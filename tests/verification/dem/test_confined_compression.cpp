// Confined compression: the stress rises with the strain and the porosity falls by the
// volume change (the particles are rigid apart from small overlaps, so the porosity follows
// 1 - A_s / (W h) exactly by construction; the stress curve is the physics).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "dem/scenarios/confined_compression.hpp"
#include "support/dem_defaults.hpp"

namespace hgmf::dem {
namespace {

ConfinedCompressionParams small_compression() {
  ConfinedCompressionParams params = hgmf::testing::compression_params();
  params.box.width_m = 4e-3;
  params.box.bed.n_particles = 200;
  params.box.bed.n_layers = 2;
  params.indenter_speed_m_per_s = 0.2;
  params.max_axial_strain = 0.02;
  params.n_points = 10;
  return params;
}

TEST(ConfinedCompression, StressRisesAndPorosityFalls) {
  const ConfinedCompressionResult result = run_confined_compression(small_compression());
  ASSERT_EQ(result.curve.size(), 11U);
  for (const CurvePoint& point : result.curve) {
    std::printf("strain %.4f stress %.3f MPa porosity %.4f\n", point.axial_strain,
                1e-6 * point.axial_stress_Pa, point.porosity);
  }
  // The stress grows with the strain.  A bed of 200 disks rearranges in bursts (a force
  // chain buckles, the stress drops by a few per cent, then recovers), so each point is
  // only required to stay above 85 % of the largest stress so far, and the stress at the
  // end to be at least twice the stress at a quarter of the strain.
  double largest = 0.0;
  for (std::size_t k = 1; k < result.curve.size(); ++k) {
    largest = std::max(largest, result.curve[k].axial_stress_Pa);
    EXPECT_GT(result.curve[k].axial_stress_Pa, 0.85 * largest) << "point " << k;
    // Porosity 1 - A_s/(W h) falls with the height by construction.
    EXPECT_LT(result.curve[k].porosity, result.curve[k - 1].porosity);
  }
  EXPECT_GT(result.curve.back().axial_stress_Pa, 2.0 * result.curve[3].axial_stress_Pa);
  // 2 % strain of a dense bed with contact stiffness 1.25e8 N/m: of the order of MPa.
  EXPECT_GT(result.curve.back().axial_stress_Pa, 0.3e6);
}

}  // namespace
}  // namespace hgmf::dem
