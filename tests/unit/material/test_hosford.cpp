// Hosford's 1979 yield function with normal anisotropy (material/hosford.hpp), as the
// non-quadratic locus evaluates it: yield points, the r-value of its flow rule, convexity,
// normality, the inverse of the flow rule, and Hill-48 at a = 2.
#include "material/hosford.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "locus_test_tools.hpp"
#include "material/hill48.hpp"

namespace hgmf::material {
namespace {

using testing::finite_difference_gradient;
using testing::rotated;
using testing::sample_stresses;
using testing::smallest_turn;

TEST(Hosford, LocusEqualsTheFormulaInPrincipalStresses) {
  for (const double r : {0.5, 0.7207, 1.6}) {
    for (const double a : {2.0, 6.0, 8.0, 9.5, 12.0}) {
      const NonQuadraticLocus locus = hosford_locus(r, a);
      for (const PlaneStress& s : sample_stresses()) {
        const double reference = hosford_equivalent_stress(s, r, a);
        EXPECT_NEAR(locus.equivalent_stress(s), reference, 1e-12 * reference)
            << "r " << r << " a " << a;
      }
    }
  }
}

TEST(Hosford, UniaxialAndEquibiaxialYieldStresses) {
  const double sigma = 250e6;
  for (const double r : {0.5, 0.7207, 1.6}) {
    for (const double a : {2.0, 6.0, 8.0, 12.0}) {
      const NonQuadraticLocus locus = hosford_locus(r, a);
      // Uniaxial at 0, 90 and 30 degrees to axis 1 (planar isotropy).
      for (const double angle : {0.0, 1.5707963267948966, 0.5235987755982988}) {
        EXPECT_NEAR(locus.equivalent_stress(rotated({sigma, 0, 0}, angle)), sigma, 1e-9 * sigma);
      }
      // 2 sigma_b^a = (1 + r) sigma^a.
      const double sigma_b = sigma * std::pow((1.0 + r) / 2.0, 1.0 / a);
      EXPECT_NEAR(locus.equivalent_stress({sigma_b, sigma_b, 0}), sigma, 1e-9 * sigma);
      // Pure shear s1 = -s2 = tau: (2^a r + 2) tau^a = (1 + r) sigma^a.
      const double tau = sigma * std::pow((1.0 + r) / (std::pow(2.0, a) * r + 2.0), 1.0 / a);
      EXPECT_NEAR(locus.equivalent_stress({0, 0, tau}), sigma, 1e-9 * sigma);
    }
  }
}

TEST(Hosford, FlowRuleGivesTheInputRValue) {
  // r = d e2 / d e3 = g22 / (-(g11 + g22)) for uniaxial tension along 1, and along any
  // direction in the plane (the strain increment rotated back).
  for (const double r : {0.5, 0.7207, 1.6}) {
    for (const double a : {2.0, 8.0, 12.0}) {
      const NonQuadraticLocus locus = hosford_locus(r, a);
      for (const double angle : {0.0, 0.7853981633974483, 1.5707963267948966}) {
        const PlaneStress g = locus.gradient(rotated({1e8, 0, 0}, angle));
        // Strain increment back in the loading axes: the tensor rotates like the stress,
        // with g12 engineering shear (half of it enters the tensor).
        const PlaneStress back = rotated({g.s11_Pa, g.s22_Pa, 0.5 * g.s12_Pa}, -angle);
        EXPECT_NEAR(back.s22_Pa / -(back.s11_Pa + back.s22_Pa), r, 1e-10) << angle;
        EXPECT_NEAR(back.s12_Pa, 0.0, 1e-12);
      }
    }
  }
}

TEST(Hosford, LocusIsConvex) {
  for (const double r : {0.3, 0.7207, 2.0}) {
    for (const double a : {2.0, 6.0, 8.0, 16.0}) {
      const NonQuadraticLocus locus = hosford_locus(r, a);
      EXPECT_GE(smallest_turn([&](const PlaneStress& s) { return locus.equivalent_stress(s); }),
                -1e-12)
          << "r " << r << " a " << a;
      // Midpoints in the full (s11, s22, s12) space lie inside.
      const auto stresses = sample_stresses(30, 11);
      for (std::size_t i = 0; i + 1 < stresses.size(); ++i) {
        const PlaneStress& p = stresses[i];
        const PlaneStress& q = stresses[i + 1];
        const PlaneStress mid{0.5 * (p.s11_Pa + q.s11_Pa), 0.5 * (p.s22_Pa + q.s22_Pa),
                              0.5 * (p.s12_Pa + q.s12_Pa)};
        EXPECT_LE(locus.equivalent_stress(mid),
                  0.5 * (locus.equivalent_stress(p) + locus.equivalent_stress(q)) * (1 + 1e-12));
      }
      // The Hessian in (S, R) of a function homogeneous of degree 1 vanishes along the ray
      // (S, R) and is non-negative across it (convexity).
      for (const PlaneStress& s : sample_stresses()) {
        const double mean = 0.5 * (s.s11_Pa + s.s22_Pa);
        const double radius = std::hypot(0.5 * (s.s11_Pa - s.s22_Pa), s.s12_Pa);
        const LocusDerivatives d = locus.derivatives(mean, radius);
        const double size = std::abs(mean) + radius;
        const double scale = std::abs(d.d_ss) + std::abs(d.d_sr) + std::abs(d.d_rr);
        EXPECT_NEAR((d.d_ss * mean + d.d_sr * radius) / size, 0.0, 1e-9 * scale);
        EXPECT_NEAR((d.d_sr * mean + d.d_rr * radius) / size, 0.0, 1e-9 * scale);
        const double across =
            d.d_ss * radius * radius - 2 * d.d_sr * mean * radius + d.d_rr * mean * mean;
        EXPECT_GE(across / (size * size), -1e-12 * scale);
      }
    }
  }
}

TEST(Hosford, GradientAndHessianMatchFiniteDifferences) {
  for (const double a : {2.0, 8.0, 9.5}) {
    const NonQuadraticLocus locus = hosford_locus(0.7207, a);
    const auto phi = [&](const PlaneStress& s) { return locus.equivalent_stress(s); };
    for (const PlaneStress& s : sample_stresses()) {
      const PlaneStress g = locus.gradient(s);
      const PlaneStress fd = finite_difference_gradient(phi, s);
      EXPECT_NEAR(g.s11_Pa, fd.s11_Pa, 1e-6) << a;
      EXPECT_NEAR(g.s22_Pa, fd.s22_Pa, 1e-6) << a;
      EXPECT_NEAR(g.s12_Pa, fd.s12_Pa, 1e-6) << a;
      // Euler's theorem for a function homogeneous of degree 1.
      EXPECT_NEAR(s.s11_Pa * g.s11_Pa + s.s22_Pa * g.s22_Pa + s.s12_Pa * g.s12_Pa, phi(s),
                  1e-9 * phi(s));
    }
    // Hessian in (S, R) against differences of the gradient.
    for (const auto& [mean, radius] :
         {std::pair{1e8, 3e7}, std::pair{-5e7, 1.2e8}, std::pair{2e8, 1e6}, std::pair{1e7, 2e8}}) {
      const LocusDerivatives d = locus.derivatives(mean, radius);
      const double h = 1e-5 * (std::abs(mean) + radius);
      const LocusDerivatives ds_plus = locus.derivatives(mean + h, radius);
      const LocusDerivatives ds_minus = locus.derivatives(mean - h, radius);
      const LocusDerivatives dr_plus = locus.derivatives(mean, radius + h);
      const LocusDerivatives dr_minus = locus.derivatives(mean, radius - h);
      const double scale = 1.0 / (std::abs(mean) + radius);
      EXPECT_NEAR(d.d_ss, (ds_plus.d_s - ds_minus.d_s) / (2 * h), 1e-6 * scale);
      EXPECT_NEAR(d.d_sr, (dr_plus.d_s - dr_minus.d_s) / (2 * h), 1e-6 * scale);
      EXPECT_NEAR(d.d_rr, (dr_plus.d_r - dr_minus.d_r) / (2 * h), 1e-6 * scale);
      EXPECT_NEAR(d.d_sr, (ds_plus.d_r - ds_minus.d_r) / (2 * h), 1e-6 * scale);
    }
  }
}

TEST(Hosford, DualNormAndStressDirectionInvertTheFlowRule) {
  for (const double a : {2.0, 6.0, 8.0, 16.0}) {
    const NonQuadraticLocus locus = hosford_locus(0.7207, a);
    for (const PlaneStress& s : sample_stresses()) {
      const double phi = locus.equivalent_stress(s);
      const PlaneStress n = locus.gradient(s);
      const double eq_strain = 0.013;
      const StrainIncrement d{eq_strain * n.s11_Pa, eq_strain * n.s22_Pa, eq_strain * n.s12_Pa};
      EXPECT_NEAR(locus.equivalent_strain(d), eq_strain, 1e-12) << a;
      const PlaneStress direction = locus.stress_direction(d);
      EXPECT_NEAR(direction.s11_Pa, s.s11_Pa / phi, 1e-9) << a;
      EXPECT_NEAR(direction.s22_Pa, s.s22_Pa / phi, 1e-9) << a;
      EXPECT_NEAR(direction.s12_Pa, s.s12_Pa / phi, 1e-9) << a;
    }
  }
  const NonQuadraticLocus locus = hosford_locus(0.7207, 8.0);
  EXPECT_EQ(locus.equivalent_strain({0, 0, 0}), 0.0);
}

TEST(Hosford, PlaneStrainStressRatioFromTheInverseFlowRule) {
  // The stress of the strain path (1, 0, 0) has d e22 = 0; found independently by bisection
  // on s22/s11 of d phi / d s22 = 0 with the principal-stress formula.
  const double r = 0.7207;
  const double a = 8.0;
  const NonQuadraticLocus locus = hosford_locus(r, a);
  const PlaneStress s = locus.stress_direction({1.0, 0.0, 0.0});
  const auto d_phi_d_s22 = [&](const double ratio) {
    const double h = 1e-7;
    return hosford_equivalent_stress({1.0, ratio + h, 0}, r, a) -
           hosford_equivalent_stress({1.0, ratio - h, 0}, r, a);
  };
  double low = 0.0;
  double high = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (d_phi_d_s22(mid) < 0.0 ? low : high) = mid;
  }
  EXPECT_NEAR(s.s22_Pa / s.s11_Pa, 0.5 * (low + high), 1e-6);
  EXPECT_NEAR(locus.equivalent_stress(s), 1.0, 1e-12);
}

TEST(Hosford, ExponentTwoIsHill48) {
  for (const double r : {0.5, 0.7207, 1.6}) {
    const NonQuadraticLocus locus = hosford_locus(r, 2.0);
    for (const PlaneStress& s : sample_stresses()) {
      const double hill = hill48_equivalent_stress(s, r);
      EXPECT_NEAR(locus.equivalent_stress(s), hill, 1e-12 * hill);
      const PlaneStress g = locus.gradient(s);
      const PlaneStress h = hill48_gradient(s, r);
      EXPECT_NEAR(g.s11_Pa, h.s11_Pa, 1e-12);
      EXPECT_NEAR(g.s22_Pa, h.s22_Pa, 1e-12);
      EXPECT_NEAR(g.s12_Pa, h.s12_Pa, 1e-12);
      const StrainIncrement d{1e-3 * g.s11_Pa, 2e-4 * g.s22_Pa - 3e-4, 5e-4 * g.s12_Pa};
      EXPECT_NEAR(locus.equivalent_strain(d), hill48_equivalent_strain(d, r), 1e-15);
      const PlaneStress u = locus.stress_direction(d);
      const PlaneStress v = hill48_stress_direction(d, r);
      EXPECT_NEAR(u.s11_Pa, v.s11_Pa, 1e-12);
      EXPECT_NEAR(u.s22_Pa, v.s22_Pa, 1e-12);
      EXPECT_NEAR(u.s12_Pa, v.s12_Pa, 1e-12);
    }
  }
}

}  // namespace
}  // namespace hgmf::material

namespace hgmf::material {
namespace {

TEST(Hosford, ApproximateDualNormIsALowerBoundWithinHalfAPerCent) {
  // The FE's strain-rate measure: the plastic work with a stress on a chord between
  // tabulated locus points, never above the dual norm and close to it (measured: 6e-4 at
  // a = 2, 1.7e-3 at 8, 4.3e-3 at 16; eq. 1's stress moves by m times that, 4e-5 at a = 8).
  for (const double a : {2.0, 8.0, 16.0}) {
    const NonQuadraticLocus locus = hosford_locus(0.7207, a);
    double worst = 0.0;
    for (int i = 0; i <= 2000; ++i) {
      const double angle = 3.14159265358979323846 * i / 2000.0;
      for (const double shear : {0.0, 0.3}) {
        const StrainIncrement d{std::cos(angle), std::sin(angle), shear};
        const double exact = locus.equivalent_strain(d);
        const double approximate = locus.approximate_equivalent_strain(d);
        EXPECT_LE(approximate, exact * (1 + 1e-14));
        worst = std::max(worst, 1.0 - approximate / exact);
      }
    }
    EXPECT_LT(worst, 5e-3) << "a " << a;
  }
}

}  // namespace
}  // namespace hgmf::material
