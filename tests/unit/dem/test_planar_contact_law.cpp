// The in-plane (scalar-tangent) forms of the contact laws against the vector forms of
// contact_law.hpp, and their SIMD instantiation against the scalar one, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/planar_contact_law.hpp"
#include "dem/random.hpp"

namespace hgmf::dem {
namespace {

// A random in-plane contact: the vector kinematics and the same contact in components.
struct SampledContact {
  ContactKinematics vector;
  PlanarContactKinematics<double> planar;
};

SampledContact sample_contact(Random& random) {
  const double angle = random.uniform(0.0, 6.283185307179586);
  const Vec2 normal{std::cos(angle), std::sin(angle)};
  const Vec2 tangent = perp(normal);
  const double tangential_speed = random.uniform(-0.2, 0.2);
  const double shear = random.uniform(-40.0, 40.0);  // some beyond the cap: sliding
  SampledContact c;
  c.planar = {random.uniform(1e-8, 4e-6),
              random.uniform(-0.3, 0.3),
              tangential_speed,
              random.uniform(5e-3, 2e-2),
              shear,
              1e-7};
  c.vector.overlap_m = c.planar.overlap_m;
  c.vector.normal = normal;
  c.vector.approach_speed_m_per_s = c.planar.approach_speed_m_per_s;
  c.vector.tangential_velocity_m_per_s = tangential_speed * tangent;
  c.vector.sqrt_effective_mass = c.planar.sqrt_effective_mass;
  c.vector.shear_force_N_per_m = shear * tangent;
  c.vector.time_step_s = c.planar.time_step_s;
  return c;
}

// F = Fs t - Fn n from the in-plane result.
Vec2 planar_force(const PlanarContactResult<double>& r, const Vec2 normal) {
  return r.shear_total_N_per_m * perp(normal) - r.normal_N_per_m * normal;
}

// The two forms are the same formulas in another order of operations (the tangential part
// as a component instead of a vector, the cap as a clamp instead of a rescaling), so they
// differ by a few roundings of the force: 1e-12 of its magnitude (plus 1 N/m) is about 1e4
// machine epsilons, far below any physical difference and far above the rounding.
void expect_close(const Vec2 a, const Vec2 b, const double scale) {
  EXPECT_NEAR(a.x, b.x, 1e-12 * scale);
  EXPECT_NEAR(a.y, b.y, 1e-12 * scale);
}

TEST(PlanarContactLaw, LinearMatchesTheVectorLawWithDashpotsAndSliding) {
  for (const bool cutoff : {true, false}) {
    const PreparedLinearContact params =
        prepare_linear_contact({1.25e8, 5e7, 0.15, 0.3, 0.2, cutoff});
    Random random(11);
    int sliding = 0;
    for (int k = 0; k < 2000; ++k) {
      const SampledContact c = sample_contact(random);
      const ContactResult expected = linear_pfc_contact(params, c.vector);
      const PlanarContactResult<double> got = linear_pfc_contact_planar(params, c.planar);
      const double scale = 1.0 + norm(expected.force_on_i_N_per_m);
      expect_close(planar_force(got, c.vector.normal), expected.force_on_i_N_per_m, scale);
      expect_close(got.shear_spring_N_per_m * perp(c.vector.normal), expected.shear_force_N_per_m,
                   scale);
      EXPECT_NEAR(std::max(got.normal_N_per_m, 0.0), expected.normal_force_N_per_m, 1e-12 * scale);
      sliding += expected.sliding;
    }
    EXPECT_GT(sliding, 200);  // both regimes were sampled
    EXPECT_LT(sliding, 1800);
  }
}

TEST(PlanarContactLaw, HertzMindlinMatchesTheVectorLaw) {
  HertzMindlinParams params{3.5e10, 1.4e10, 0.0, 0.15, 0.2, 0.1, true};
  params.effective_radius_m = 7.5e-5;
  Random random(12);
  for (int k = 0; k < 2000; ++k) {
    const SampledContact c = sample_contact(random);
    const ContactResult expected = hertz_mindlin_contact(params, c.vector);
    const PlanarContactResult<double> got =
        hertz_mindlin_contact_planar(params, params.effective_radius_m, c.planar);
    const double scale = 1.0 + norm(expected.force_on_i_N_per_m);
    expect_close(planar_force(got, c.vector.normal), expected.force_on_i_N_per_m, scale);
    expect_close(got.shear_spring_N_per_m * perp(c.vector.normal), expected.shear_force_N_per_m,
                 scale);
  }
}

TEST(PlanarContactLaw, SimdLanesGiveTheScalarBits) {
  const PreparedLinearContact linear = prepare_linear_contact({1.25e8, 5e7, 0.15, 0.3, 0.2, true});
  HertzMindlinParams hertz{3.5e10, 1.4e10, 0.0, 0.15, 0.2, 0.1, true};
  constexpr std::size_t width = SimdDouble::size();
  Random random(13);
  for (int pack = 0; pack < 200; ++pack) {
    std::vector<PlanarContactKinematics<double>> lanes;
    for (std::size_t k = 0; k < width; ++k) lanes.push_back(sample_contact(random).planar);
    const auto field = [&](auto member) {
      return SimdDouble([&](const auto k) { return lanes[k].*member; });
    };
    const PlanarContactKinematics<SimdDouble> packed{
        field(&PlanarContactKinematics<double>::overlap_m),
        field(&PlanarContactKinematics<double>::approach_speed_m_per_s),
        field(&PlanarContactKinematics<double>::tangential_speed_m_per_s),
        field(&PlanarContactKinematics<double>::sqrt_effective_mass),
        field(&PlanarContactKinematics<double>::shear_force_N_per_m),
        lanes[0].time_step_s};
    const SimdDouble radius(7.5e-5);
    const PlanarContactResult<SimdDouble> linear_pack = linear_pfc_contact_planar(linear, packed);
    const PlanarContactResult<SimdDouble> hertz_pack =
        hertz_mindlin_contact_planar(hertz, radius, packed);
    for (std::size_t k = 0; k < width; ++k) {
      const PlanarContactResult<double> one = linear_pfc_contact_planar(linear, lanes[k]);
      EXPECT_EQ(linear_pack.normal_N_per_m[k], one.normal_N_per_m);
      EXPECT_EQ(linear_pack.shear_total_N_per_m[k], one.shear_total_N_per_m);
      EXPECT_EQ(linear_pack.shear_spring_N_per_m[k], one.shear_spring_N_per_m);
      const PlanarContactResult<double> hertz_one =
          hertz_mindlin_contact_planar(hertz, 7.5e-5, lanes[k]);
      EXPECT_EQ(hertz_pack.normal_N_per_m[k], hertz_one.normal_N_per_m);
      EXPECT_EQ(hertz_pack.shear_total_N_per_m[k], hertz_one.shear_total_N_per_m);
      EXPECT_EQ(hertz_pack.shear_spring_N_per_m[k], hertz_one.shear_spring_N_per_m);
    }
  }
}

}  // namespace
}  // namespace hgmf::dem
