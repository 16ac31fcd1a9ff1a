#include "material/yld2000.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"
#include "material/parameter_fields.hpp"

namespace hgmf::material {

namespace {

/// Principal values of a symmetric 2 x 2 tensor (xx, yy, xy).
struct Principal {
  double first;
  double second;
};
Principal principal(const double xx, const double yy, const double xy) noexcept {
  const double mean = 0.5 * (xx + yy);
  const double radius = std::hypot(0.5 * (xx - yy), xy);
  return {mean + radius, mean - radius};
}

double signed_power(const double x, const double exponent) noexcept {
  return std::copysign(std::pow(std::abs(x), exponent), x);
}

}  // namespace

double yld2000_equivalent_stress(const PlaneStress& s, const Yld2000Alphas& alphas,
                                 const double exponent) noexcept {
  const auto& al = alphas.alpha;
  // Barlat et al. 2003, eq. 14: L' from alpha1, alpha2, alpha7; L'' from alpha3..6, alpha8.
  const double l1_11 = 2.0 * al[0] / 3.0;
  const double l1_12 = -al[0] / 3.0;
  const double l1_21 = -al[1] / 3.0;
  const double l1_22 = 2.0 * al[1] / 3.0;
  const double l1_66 = al[6];
  const double l2_11 = (-2.0 * al[2] + 2.0 * al[3] + 8.0 * al[4] - 2.0 * al[5]) / 9.0;
  const double l2_12 = (al[2] - 4.0 * al[3] - 4.0 * al[4] + 4.0 * al[5]) / 9.0;
  const double l2_21 = (4.0 * al[2] - 4.0 * al[3] - 4.0 * al[4] + al[5]) / 9.0;
  const double l2_22 = (-2.0 * al[2] + 8.0 * al[3] + 2.0 * al[4] - 2.0 * al[5]) / 9.0;
  const double l2_66 = al[7];
  const Principal x1 = principal(l1_11 * s.s11_Pa + l1_12 * s.s22_Pa,
                                 l1_21 * s.s11_Pa + l1_22 * s.s22_Pa, l1_66 * s.s12_Pa);
  const Principal x2 = principal(l2_11 * s.s11_Pa + l2_12 * s.s22_Pa,
                                 l2_21 * s.s11_Pa + l2_22 * s.s22_Pa, l2_66 * s.s12_Pa);
  const double a = exponent;
  const double sum = std::pow(std::abs(x1.first - x1.second), a) +
                     std::pow(std::abs(2.0 * x2.second + x2.first), a) +
                     std::pow(std::abs(2.0 * x2.first + x2.second), a);
  return std::pow(0.5 * sum, 1.0 / a);
}

namespace {

/// The reduced function's constants (A, P, Q).
struct Reduced {
  double a_coefficient;
  double p_coefficient;
  double q_coefficient;
};

Reduced solve_reduced(const double r, const double a, const double biaxial_yield_ratio) {
  const auto fail = [&](const std::string& why) {
    using Field = SheetMaterialField;
    throw ParameterError<Field>(
        {Field::biaxial_yield_ratio, Field::yield_exponent, Field::yield_function,
         Field::r_intercept, Field::r_slope},
        fmt::format("no Yld2000-2d function with normal anisotropy has r = {:.4g}, "
                    "exponent {:.4g} and sigma_b / sigma_0 = {:.4g}: {}",
                    r, a, biaxial_yield_ratio, why));
  };
  if (!(r > 0.0) || !std::isfinite(r)) fail("r must be > 0");
  if (!(biaxial_yield_ratio > 0.0) || !std::isfinite(biaxial_yield_ratio)) {
    fail("sigma_b / sigma_0 must be > 0");
  }
  const double p = 1.0 / biaxial_yield_ratio;
  if (a == 2.0) {
    // Quadratic: Hill-48, whose equibiaxial yield stress r fixes; A and Q are then not
    // separate (only 2A^2 + Q^2 enters): take Q = P, i.e. Hosford's form.
    const double hill_p = std::sqrt(2.0 / (1.0 + r));
    if (std::abs(p / hill_p - 1.0) > 1e-9) {
      fail(
          fmt::format("at exponent 2 the function is Hill-48, whose sigma_b / sigma_0 is "
                      "sqrt((1 + r)/2) = {:.6g}",
                      1.0 / hill_p));
    }
    return {std::sqrt(2.0 - p * p), p, p};
  }
  // Uniaxial tension s1 = 1, s2 = 0 is S = R = 1/2; with u = (P - Q)/2, v = (P + Q)/2:
  //   yield:   A^a = 2 - |u|^a - |v|^a,
  //   r-value: phi_R / phi_S = 1 + 2r (d e2 / d e3 = r), i.e. g(Q) = 0 with
  //   g = 2 A^a + Q (v^(a-1) - u^(a-1)) - (1 + 2r) P (u^(a-1) + v^(a-1))  (signed powers).
  const auto a_power = [&](const double q) {
    return 2.0 - std::pow(std::abs(0.5 * (p - q)), a) - std::pow(std::abs(0.5 * (p + q)), a);
  };
  const auto g = [&](const double q) {
    const double u = 0.5 * (p - q);
    const double v = 0.5 * (p + q);
    const double pu = signed_power(u, a - 1.0);
    const double pv = signed_power(v, a - 1.0);
    return 2.0 * a_power(q) + q * (pv - pu) - (1.0 + 2.0 * r) * p * (pu + pv);
  };
  if (!(a_power(0.0) > 0.0)) fail("sigma_b / sigma_0 is too small for any uniaxial yield");
  // The largest Q with A^a > 0 (|u|^a + |v|^a grows with Q > 0).
  double q_low = 0.0;
  double q_high = 2.0 * std::pow(2.0, 1.0 / a) + p;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (q_low + q_high);
    (a_power(mid) > 0.0 ? q_low : q_high) = mid;
  }
  const double q_max = q_low;
  // The root of g in (0, q_max): scan for a sign change, then bisect (g is odd in Q, so
  // only Q > 0 is searched; -Q gives the same function).
  constexpr int n_scan = 400;
  double left = 0.0;
  double g_left = g(0.0);
  for (int i = 1; i <= n_scan; ++i) {
    double right = q_max * i / n_scan;
    const double g_right = g(right);
    if (g_right == 0.0 || (g_right < 0.0) != (g_left < 0.0)) {
      for (int k = 0; k < 200 && g_right != 0.0 && right - left > 1e-15 * right; ++k) {
        const double mid = 0.5 * (left + right);
        const double g_mid = g(mid);
        if ((g_mid < 0.0) == (g_left < 0.0)) {
          left = mid;
          g_left = g_mid;
        } else {
          right = mid;
        }
      }
      const double q = g_right == 0.0 ? right : 0.5 * (left + right);
      const double a_pow = a_power(q);
      if (!(a_pow > 0.0)) break;
      return {std::pow(a_pow, 1.0 / a), p, q};
    }
    left = right;
    g_left = g_right;
  }
  fail("the r-value condition has no root with a real A");
  return {};
}

}  // namespace

Yld2000Alphas yld2000_normal_anisotropy_alphas(const double r_value, const double exponent,
                                               const double biaxial_yield_ratio) {
  const Reduced reduced = solve_reduced(r_value, exponent, biaxial_yield_ratio);
  // 2C + B = 3P, 2C - B = Q.
  const double c = 0.25 * (3.0 * reduced.p_coefficient + reduced.q_coefficient);
  const double b = 0.5 * (3.0 * reduced.p_coefficient - reduced.q_coefficient);
  const double a = reduced.a_coefficient;
  Yld2000Alphas alphas;
  alphas.alpha = {a, a, b, c, c, b, a, 2.0 * c - b};
  return alphas;
}

NonQuadraticLocus yld2000_locus(const double r_value, const double exponent,
                                const double biaxial_yield_ratio) {
  const Reduced reduced = solve_reduced(r_value, exponent, biaxial_yield_ratio);
  const double p = reduced.p_coefficient;
  const double q = reduced.q_coefficient;
  return NonQuadraticLocus({{{1.0, 0.0, 2.0 * reduced.a_coefficient}, {1.0, p, -q}, {1.0, p, q}}},
                           2.0, exponent);
}

}  // namespace hgmf::material
