#include "fe/flange_wrinkling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/constants.hpp"

namespace hgmf::fe {
namespace {

// A flange of n_elements equal elements from hinge_m to hinge_m + width_m, uniform forces.
std::vector<FlangeElement> uniform_flange(const double hinge_m, const double width_m,
                                          const int n_elements, const double radial_N_per_m,
                                          const double hoop_N_per_m, const double stiffness_N_m,
                                          const double thickness_m = 1e-3) {
  std::vector<FlangeElement> flange;
  for (int e = 0; e < n_elements; ++e) {
    FlangeElement element;
    element.inner_radius_m = hinge_m + width_m * e / n_elements;
    element.outer_radius_m = hinge_m + width_m * (e + 1) / n_elements;
    element.thickness_m = thickness_m;
    element.radial_force_N_per_m = radial_N_per_m;
    element.hoop_force_N_per_m = hoop_N_per_m;
    element.bending_stiffness_N_m = stiffness_N_m;
    flange.push_back(element);
  }
  return flange;
}

TEST(FlangeWrinkling, BasisFunctionsMeetTheirEdgeConditions) {
  for (const EdgeSupport inner : {EdgeSupport::free, EdgeSupport::hinged, EdgeSupport::clamped}) {
    for (const EdgeSupport outer : {EdgeSupport::free, EdgeSupport::hinged, EdgeSupport::clamped}) {
      const ModeBasis basis{inner, outer, 4};
      for (int term = 0; term < 4; ++term) {
        const ShapeValue at_inner = mode_basis_function(basis, term, 0.0);
        const ShapeValue at_outer = mode_basis_function(basis, term, 1.0);
        if (inner != EdgeSupport::free) {
          EXPECT_EQ(at_inner.phi, 0.0);
        }
        if (inner == EdgeSupport::clamped) {
          EXPECT_EQ(at_inner.dphi_dxi, 0.0);
        }
        if (outer != EdgeSupport::free) {
          EXPECT_EQ(at_outer.phi, 0.0);
        }
        if (outer == EdgeSupport::clamped) {
          EXPECT_EQ(at_outer.dphi_dxi, 0.0);
        }
        for (const double xi : {0.1, 0.4, 0.8}) {
          const double h = 1e-6;
          const ShapeValue value = mode_basis_function(basis, term, xi);
          const ShapeValue up = mode_basis_function(basis, term, xi + h);
          const ShapeValue down = mode_basis_function(basis, term, xi - h);
          EXPECT_NEAR(value.dphi_dxi, (up.phi - down.phi) / (2.0 * h), 1e-6);
          EXPECT_NEAR(value.d2phi_dxi2, (up.dphi_dxi - down.dphi_dxi) / (2.0 * h), 1e-5);
        }
      }
    }
  }
}

TEST(FlangeWrinkling, TangentModulusStiffness) {
  const double E = 60e9, h = 600e6, t = 1e-3, nu = 0.33;
  const double elastic = plate_bending_stiffness(E, h, false, t, nu);
  EXPECT_DOUBLE_EQ(elastic, E * t * t * t / (12.0 * (1.0 - nu * nu)));
  const double plastic = plate_bending_stiffness(E, h, true, t, nu);
  EXPECT_NEAR(plastic / elastic, h / (E + h), 1e-15);
}

// The narrow annuli below lie far from the axis (b / r = 1e-3): long strips, whose results
// the ring reproduces to its curvature corrections of order b / r.
constexpr double strip_hinge_m = 20.0;
constexpr double strip_width_m = 0.02;
double strip_ratio(const ModeBasis& basis, const double k, const double hoop_N_per_m,
                   const double radial_N_per_m, const double D, const double nu) {
  const double r_mid = strip_hinge_m + 0.5 * strip_width_m;
  const int n_waves = static_cast<int>(std::lround(k * r_mid));
  const auto flange =
      uniform_flange(strip_hinge_m, strip_width_m, 40, radial_N_per_m, hoop_N_per_m, D);
  return critical_radial_mode(flange, strip_hinge_m, strip_hinge_m + strip_width_m, basis, n_waves,
                              nu)
      .load_ratio;
}

// Hinged on one edge, free on the other, one term (w = y sin kx): the energy solution of
// Timoshenko & Gere (Theory of Elastic Stability, 1961, sec. 9.3), sigma_cr t = D (k^2 +
// 6 (1 - nu) / b^2), whose long-wave coefficient 6 (1 - nu) / pi^2 is the book's 0.456 for
// nu = 0.25 and the design value 0.425 for nu = 0.3 (exact at long waves: the plate turns
// about the hinge).  More terms can only lower the critical force (Ritz), and at long waves
// they cannot improve on the exact linear mode.
TEST(FlangeWrinkling, HingedFreeStripIsTimoshenkosPlateWithOneFreeEdge) {
  const double nu = 0.25, D = 5.0, b = strip_width_m;
  EXPECT_NEAR(6.0 * (1.0 - nu) / (pi * pi), 0.456, 5e-4);
  for (const double k : {2.5, 25.0, 100.0}) {
    const double critical_N_per_m = D * (k * k + 6.0 * (1.0 - nu) / (b * b));
    const double one_term = strip_ratio({EdgeSupport::hinged, EdgeSupport::free, 1}, k,
                                        -0.5 * critical_N_per_m, 0.0, D, nu);
    EXPECT_NEAR(one_term, 0.5, 0.5 * 3e-3) << k;
    const double four_terms = strip_ratio({EdgeSupport::hinged, EdgeSupport::free, 4}, k,
                                          -0.5 * critical_N_per_m, 0.0, D, nu);
    EXPECT_GE(four_terms, one_term * (1.0 - 1e-12)) << k;
    if (k * b < 0.1) {
      EXPECT_NEAR(four_terms, one_term, 1e-3 * one_term) << k;
    }
  }
}

// Hinged on both edges: the exact mode sin(pi y / b) of the long simply supported plate,
// sigma_cr t = D (k^2 + pi^2 / b^2)^2 / k^2 (Timoshenko & Gere, sec. 9.2), least at k = pi / b
// with the classical coefficient 4: the four-term polynomial Ritz sum reaches it.
TEST(FlangeWrinkling, HingedHingedStripIsTheSimplySupportedPlate) {
  const double nu = 0.3, D = 5.0, b = strip_width_m;
  for (const double k : {50.0, pi / b, 300.0}) {
    const double sum = k * k + pi * pi / (b * b);
    const double critical_N_per_m = D * sum * sum / (k * k);
    EXPECT_NEAR(strip_ratio({EdgeSupport::hinged, EdgeSupport::hinged, 4}, k, -critical_N_per_m,
                            0.0, D, nu),
                1.0, 3e-3)
        << k;
  }
}

// Clamped at the die edge, free at the rim, one term w = (y/b)^2 sin kx: by the same energy
// method (derived here) sigma_cr t = D (20 / (k^2 b^4) - 20 / (3 b^2) + k^2 + 20 (1 - nu) / b^2).
// The converged Ritz sum lies below it; its least value over k, for a long plate with
// nu = 0.25, is Timoshenko and Gere's 1.328 pi^2 D / b^2 for the plate with one edge built in
// and one free (sec. 9.3).
TEST(FlangeWrinkling, ClampedFreeStripIsTimoshenkosBuiltInAndFreePlate) {
  const double nu = 0.25, D = 5.0, b = strip_width_m;
  for (const double k : {100.0, 224.0, 400.0}) {
    const double one_term_N_per_m = D * (20.0 / (k * k * b * b * b * b) - 20.0 / (3.0 * b * b) +
                                         k * k + 20.0 * (1.0 - nu) / (b * b));
    EXPECT_NEAR(
        strip_ratio({EdgeSupport::clamped, EdgeSupport::free, 1}, k, -one_term_N_per_m, 0.0, D, nu),
        1.0, 3e-3)
        << k;
  }
  double least_coefficient = 1e30;
  for (double k = 40.0; k <= 400.0; k += 2.0) {
    const double ratio = strip_ratio({EdgeSupport::clamped, EdgeSupport::free, 5}, k,
                                     -pi * pi * D / (b * b), 0.0, D, nu);
    least_coefficient = std::min(least_coefficient, 1.0 / ratio);
  }
  EXPECT_NEAR(least_coefficient, 1.328, 0.005);
}

// Radial tension stabilises the hinged-free mode: with w = y sin(k x) its energy N_r / (2 b)
// per unit length gives sigma_cr t = D (k^2 + 6 (1 - nu) / b^2) + 3 N_r / (b^2 k^2), least at
// k^4 = 3 N_r / (D b^2) (117 /m here).  The load ratio scales N_r and N_theta together, so at
// the critical N_theta it is 1.  Checked around the optimum: far below it the two membrane
// terms nearly cancel and the ring's curvature corrections dominate.
TEST(FlangeWrinkling, RadialTensionRaisesTheCriticalHoopForce) {
  const double nu = 0.3, D = 2.0, b = strip_width_m, radial = 5e4;
  for (const double k : {75.0, 117.0, 200.0}) {
    const double critical_N_per_m =
        D * (k * k + 6.0 * (1.0 - nu) / (b * b)) + 3.0 * radial / (b * b * k * k);
    EXPECT_NEAR(strip_ratio({EdgeSupport::hinged, EdgeSupport::free, 1}, k, -critical_N_per_m,
                            radial, D, nu),
                1.0, 3e-3)
        << k;
  }
}

TEST(FlangeWrinkling, HoopTensionNeverWrinkles) {
  const auto flange = uniform_flange(0.045, 0.017, 20, 1e4, 1e4, 0.1);
  const FlangeWrinkling state = analyse_flange_wrinkling(flange, 0.045, 1.15e-3, 0.33, 200);
  EXPECT_FALSE(state.wrinkled);
  EXPECT_EQ(state.load_ratio, 0.0);
  for (const double h : state.height_m) EXPECT_EQ(h, 0.0);
}

TEST(FlangeWrinkling, CompressedFlangeFillsItsClearance) {
  // A flange of the default part, plastically compressed: the tangent-modulus D is small.
  const double hinge = 0.04483, gap = 1.15e-3;
  auto flange = uniform_flange(hinge, 0.0177, 30, 2e4, -3e5, 0.05, 1.05e-3);
  const FlangeWrinkling state = analyse_flange_wrinkling(flange, hinge, gap, 0.33, 300);
  ASSERT_TRUE(state.wrinkled);
  EXPECT_GT(state.load_ratio, 1.0);
  EXPECT_GT(state.n_waves, 2);
  EXPECT_LT(state.n_waves, 300);
  EXPECT_EQ(state.basis.outer, EdgeSupport::free);
  EXPECT_EQ(state.basis.inner, EdgeSupport::clamped);
  for (std::size_t e = 0; e < flange.size(); ++e) {
    EXPECT_LE(state.height_m[e], gap - flange[e].thickness_m + 1e-15);
    EXPECT_GE(state.height_m[e], 0.0);
    if (state.pressing[e]) {
      EXPECT_DOUBLE_EQ(state.height_m[e], gap - flange[e].thickness_m);
    }
  }
  // The most critical mode is the maximum over N of the load ratio.
  for (const int n : {state.n_waves - 1, state.n_waves + 1})
    EXPECT_LE(
        critical_radial_mode(flange, hinge, flange.back().outer_radius_m, state.basis, n, 0.33)
            .load_ratio,
        state.load_ratio);
}

TEST(FlangeWrinkling, RimPinchedAtTheGapEndsTheSpan) {
  const double hinge = 0.04483, gap = 1.15e-3;
  auto flange = uniform_flange(hinge, 0.0177, 30, 2e4, -3e5, 0.05, 1.05e-3);
  for (std::size_t e = 25; e < flange.size(); ++e) flange[e].thickness_m = 1.16e-3;
  const FlangeWrinkling state = analyse_flange_wrinkling(flange, hinge, gap, 0.33, 300);
  EXPECT_EQ(state.basis.outer, EdgeSupport::clamped);
  EXPECT_DOUBLE_EQ(state.span_outer_radius_m, flange[25].inner_radius_m);
  ASSERT_TRUE(state.wrinkled);
  for (std::size_t e = 25; e < flange.size(); ++e) EXPECT_EQ(state.height_m[e], 0.0);
  for (std::size_t e = 0; e < 25; ++e) EXPECT_LE(state.height_m[e], gap - 1.05e-3 + 1e-15);
}

TEST(FlangeWrinkling, LoadRatioScalesWithTheForcesAndWrinklesAtOne) {
  // Elastic D of a 1 mm sheet (5.5 N m) over the default flange, 17.7 mm wide.
  const double hinge = 0.04483, b = 0.0177, D = 5.5, nu = 0.33;
  const auto probe = uniform_flange(hinge, b, 30, 1e4, -1e5, D);
  const double ratio = analyse_flange_wrinkling(probe, hinge, 1.15e-3, nu, 300).load_ratio;
  ASSERT_GT(ratio, 0.0);
  for (const double target : {0.5, 2.0}) {
    const auto flange =
        uniform_flange(hinge, b, 30, 1e4 * target / ratio, -1e5 * target / ratio, D);
    const FlangeWrinkling state = analyse_flange_wrinkling(flange, hinge, 1.15e-3, nu, 300);
    EXPECT_NEAR(state.load_ratio, target, 1e-9 * target);
    EXPECT_EQ(state.wrinkled, target >= 1.0);
  }
}

}  // namespace
}  // namespace hgmf::fe
