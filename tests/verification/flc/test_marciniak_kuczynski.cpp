// Verification of the Marciniak-Kuczynski forming limits (spec section 6 and the issue):
//
// 1. Plane strain, groove at 0 degrees, sigma = K eps^n rate^m (eps0 -> 0 by a huge E),
//    rigid-plastic (Hutchinson & Neale 1978).  Both zones deform in plane strain with the
//    same stress ratio, sigma_11 = c sigma_bar, eps_bar = c eps1, c = (1+r)/sqrt(1+2r) for
//    Hill-48, and t = t0 exp(-eps_bar / c).  Equilibrium sigma_bar_b t_b = sigma_bar_a t_a
//    at a constant rate in a reads
//        f0^(1/m) eps_b^(n/m) exp(-eps_b/(m c)) d eps_b = eps_a^(n/m) exp(-eps_a/(m c)) d eps_a,
//    so with G(x) = int_0^x s^(n/m) exp(-s/(m c)) ds:  f0^(1/m) G(eps_b) = G(eps_a), and
//    the ratio of increments d eps_b / d eps_a = eps_a^(n/m) e^(-eps_a/mc) /
//    (f0^(1/m) eps_b^(n/m) e^(-eps_b/mc)).  The limit is eps_a where that ratio reaches the
//    localisation ratio L; as L -> infinity it is G(eps_a) = f0^(1/m) G(infinity).
// 2. m = 0, f0 -> 1: the left side approaches Hill's eps1 + eps2 = n.
// 3. A smaller imperfection (f0 closer to 1) raises the whole curve.
// 4. Results converge (first order) as the strain increment is halved.
// 5. The result does not depend on the number of threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/errors.hpp"
#include "flc/fld.hpp"
#include "flc/marciniak_kuczynski.hpp"

namespace hgmf::flc {
namespace {

constexpr double kT = 250.0;
constexpr double kN = 0.1328;
constexpr double kM = 0.0208;

/// G(x) = int_0^x s^p exp(-s/scale) ds by composite Simpson (the integrand is smooth and
/// vanishes at 0 since p > 1).
double gamma_integral(const double x, const double p, const double scale) {
  const int n = 4000;
  const double h = x / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double s = i * h;
    const double f = std::pow(s, p) * std::exp(-s / scale);
    sum += (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * f;
  }
  return sum * h / 3.0;
}

double bisect(double low, double high, const auto& increasing_minus_target) {
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (low + high);
    (increasing_minus_target(mid) < 0.0 ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

/// Major strain at the plane-strain limit of Hutchinson & Neale (1978) with the
/// localisation criterion d eps_b / d eps_a = ratio (ratio <= 0: the L -> infinity limit).
double hutchinson_neale_plane_strain(const double r, const double f0, const double ratio) {
  const double c = (1 + r) / std::sqrt(1 + 2 * r);
  const double p = kN / kM;
  const double scale = kM * c;
  const double f = std::pow(f0, 1.0 / kM);
  const auto g = [&](const double x) { return gamma_integral(x, p, scale); };
  const auto eps_a_of_eps_b = [&](const double eps_b) {
    const double target = f * g(eps_b);
    return bisect(0.0, eps_b, [&](const double x) { return g(x) - target; });
  };
  double eps_a = 0.0;
  if (ratio <= 0.0) {
    const double target = f * g(3.0);
    eps_a = bisect(0.0, 3.0, [&](const double x) { return g(x) - target; });
  } else {
    const double eps_b = bisect(1e-3, 3.0, [&](const double eb) {
      const double ea = eps_a_of_eps_b(eb);
      return std::exp(p * std::log(ea / eb) - (ea - eb) / scale) / f - ratio;
    });
    eps_a = eps_a_of_eps_b(eps_b);
  }
  return eps_a / c;
}

material::SheetMaterial rigid_plastic_power_law(const double rate_sensitivity) {
  material::SheetMaterial material;
  material.youngs_modulus_20C_Pa = material.youngs_modulus_300C_Pa = 1e30;  // eps0 -> 0
  material::PowerFlowLaw law;
  law.rate_sensitivity = rate_sensitivity;
  material.flow = material::FlowCurve::power_law(law);
  return material;
}

TEST(MarciniakKuczynski, PlaneStrainMatchesHutchinsonNeale) {
  const material::SheetMaterial material = rigid_plastic_power_law(kM);
  const double r = material.r_value(kT);
  for (const double f0 : {0.99, 0.97}) {
    MkOptions options;
    options.imperfection_f0 = f0;
    options.strain_increment = 2.5e-4;
    const double mk = marciniak_kuczynski_point(material, kT, 0.0, 0.0, options).major_strain;
    const double exact = hutchinson_neale_plane_strain(r, f0, options.localization_ratio);
    EXPECT_NEAR(mk / exact, 1.0, 1.5e-3) << "f0 = " << f0 << ": " << mk << " vs " << exact;
  }
  // The L -> infinity statement of HN78, approached with a large localisation ratio.
  MkOptions options;
  options.strain_increment = 2.5e-4;
  options.localization_ratio = 1000.0;
  const double mk = marciniak_kuczynski_point(material, kT, 0.0, 0.0, options).major_strain;
  const double exact = hutchinson_neale_plane_strain(r, options.imperfection_f0, 0.0);
  EXPECT_NEAR(mk / exact, 1.0, 2e-3) << mk << " vs " << exact;
}

TEST(MarciniakKuczynski, RateIndependentLeftSideApproachesHillsLine) {
  const material::SheetMaterial material = rigid_plastic_power_law(0.0);
  MkOptions options;
  options.path_ratios = {-0.5, -0.3, -0.1, 0.0};
  double previous_worst = 0.0;
  for (const double f0 : {0.99, 0.999, 0.9999}) {
    options.imperfection_f0 = f0;
    double worst = 1.0;
    for (const FlcPoint& p : marciniak_kuczynski_flc(material, kT, options)) {
      const double sum = p.major_strain + p.minor_strain;
      EXPECT_LT(sum, kN * 1.001);
      worst = std::min(worst, sum / kN);
    }
    EXPECT_GT(worst, previous_worst);  // the gap closes as f0 -> 1
    previous_worst = worst;
  }
  EXPECT_GT(previous_worst, 0.93);  // f0 = 0.9999: within 7 % of eps1 + eps2 = n
}

TEST(MarciniakKuczynski, SmallerImperfectionRaisesTheCurve) {
  const material::SheetMaterial material;
  MkOptions options;
  options.path_ratios = {-0.5, -0.2, 0.0, 0.3, 0.6, 1.0};
  options.imperfection_f0 = 0.98;
  const std::vector<FlcPoint> deep = marciniak_kuczynski_flc(material, kT, options);
  options.imperfection_f0 = 0.995;
  const std::vector<FlcPoint> shallow = marciniak_kuczynski_flc(material, kT, options);
  for (std::size_t i = 0; i < deep.size(); ++i) {
    EXPECT_GT(shallow[i].major_strain, deep[i].major_strain * 1.05) << deep[i].path_ratio;
  }
}

TEST(MarciniakKuczynski, ConvergesAsTheStrainIncrementIsHalved) {
  const material::SheetMaterial material;
  MkOptions options;
  options.path_ratios = {-0.5, -0.2, 0.0, 0.5, 1.0};
  std::vector<std::vector<FlcPoint>> runs;
  for (const double increment : {4e-3, 2e-3, 1e-3, 5e-4}) {
    options.strain_increment = increment;
    runs.push_back(marciniak_kuczynski_flc(material, kT, options));
  }
  for (std::size_t i = 0; i < options.path_ratios.size(); ++i) {
    const double d1 = std::abs(runs[1][i].major_strain - runs[0][i].major_strain);
    const double d2 = std::abs(runs[2][i].major_strain - runs[1][i].major_strain);
    const double d3 = std::abs(runs[3][i].major_strain - runs[2][i].major_strain);
    // Differences shrink (about halve: first order); the default increment is within
    // 0.5 % of the Richardson extrapolation 2 x(0.5e-3) - x(1e-3).
    EXPECT_LT(d2, 0.75 * d1 + 1e-4) << options.path_ratios[i];
    EXPECT_LT(d3, 0.75 * d2 + 1e-4) << options.path_ratios[i];
    const double extrapolated = 2 * runs[3][i].major_strain - runs[2][i].major_strain;
    EXPECT_NEAR(runs[2][i].major_strain / extrapolated, 1.0, 5e-3);
  }
}

TEST(MarciniakKuczynski, LeftSideGrooveIsInclinedAndAboveHill) {
  const material::SheetMaterial material;
  MkOptions options;
  options.path_ratios = {-0.5, -0.3};
  const auto curves = compute_fld(material, {kT}, options);
  ASSERT_EQ(curves.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(curves[0].points[i].localized);
    EXPECT_GT(curves[0].points[i].groove_angle_rad, 0.1);  // a search found an inclined groove
    EXPECT_GT(curves[0].points[i].major_strain, curves[1].points[i].major_strain);
  }
}

TEST(MarciniakKuczynski, SameResultOnOneAndManyThreads) {
  const material::SheetMaterial material;
  MkOptions options;
  options.path_ratios = {-0.4, -0.1, 0.2, 0.7};
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = compute_fld(material, {200.0, 300.0}, options);
  omp_set_num_threads(std::max(threads, 3));
  const auto many = compute_fld(material, {200.0, 300.0}, options);
  omp_set_num_threads(threads);
  ASSERT_EQ(one.size(), many.size());
  for (std::size_t c = 0; c < one.size(); ++c) {
    for (std::size_t i = 0; i < one[c].points.size(); ++i) {
      EXPECT_EQ(one[c].points[i].major_strain, many[c].points[i].major_strain);
      EXPECT_EQ(one[c].points[i].groove_angle_rad, many[c].points[i].groove_angle_rad);
    }
  }
}

TEST(MarciniakKuczynski, BadOptionsAreInputErrors) {
  const material::SheetMaterial material;
  MkOptions options;
  options.imperfection_f0 = 1.0;
  EXPECT_THROW((void)marciniak_kuczynski_flc(material, kT, options), InputError);
  options = {};
  options.path_ratios = {-1.0};
  EXPECT_THROW((void)marciniak_kuczynski_flc(material, kT, options), InputError);
  options = {};
  options.strain_increment = 0.0;
  EXPECT_THROW((void)marciniak_kuczynski_flc(material, kT, options), InputError);
}

}  // namespace
}  // namespace hgmf::flc
