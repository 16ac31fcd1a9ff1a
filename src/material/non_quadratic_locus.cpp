#include "material/non_quadratic_locus.hpp"

#include <algorithm>
#include <cmath>

namespace hgmf::material {

NonQuadraticLocus::NonQuadraticLocus(const std::array<Term, 3>& terms, const double normaliser,
                                     const double exponent) noexcept
    : terms_(terms), inverse_normaliser_(1.0 / normaliser), exponent_(exponent) {
  // Integer fast paths: |u|^(a-2) by multiplication for an even a (a = 8 for aluminium), the
  // 1/a-th root by square roots for a = 2, 4, 8, 16.  Both give the same function as pow().
  const double half = 0.5 * (exponent - 2.0);
  if (half >= 0.0 && half <= 16.0 && half == std::floor(half)) {
    even_power_half_ = static_cast<int>(half);
  }
  for (int k = 1; k <= 4; ++k) {
    if (exponent == std::ldexp(1.0, k)) root_halvings_ = k;
  }
  const double equibiaxial = value(1.0, 0.0);
  const double shear = value(0.0, 1.0);
  equibiaxial_square_ = equibiaxial * equibiaxial;
  shear_square_ = shear * shear;
  for (int i = 0; i < n_start_points; ++i) {
    const double q = static_cast<double>(i) / (n_start_points - 1);
    const auto index = static_cast<std::size_t>(i);
    const double t = normal_point(1.0 - q, q);
    const double phi = value(1.0 - t, t);
    start_points_[index] = t;
    unit_points_[index] = {(1.0 - t) / phi, t / phi};
  }
  start_points_ready_ = true;
}

namespace {

/// |u|^(a-2), with the even-integer fast path.
inline double power_a_minus_two(const double u, const int even_power_half,
                                const double exponent) noexcept {
  if (even_power_half >= 0) {
    const double u2 = u * u;
    double p = 1.0;
    for (int k = 0; k < even_power_half; ++k) p *= u2;
    return p;
  }
  return std::pow(std::abs(u), exponent - 2.0);
}

/// |u|^(a-2) for a = 2 half + 2 known when compiling: the loop of power_a_minus_two() with
/// its count fixed, unrolled (the same products in the same order, so the same bits).
template <int Half>
inline double even_power_a_minus_two(const double u) noexcept {
  const double u2 = u * u;
  double p = 1.0;
  for (int k = 0; k < Half; ++k) p *= u2;
  return p;
}

/// sqrt(x^2 + y^2) without std::hypot's overflow guard (stresses and strains are far from
/// 1e154): std::hypot is several times slower, and an elastic step takes two.
inline double mohr_radius(const double x, const double y) noexcept {
  return std::sqrt(x * x + y * y);
}

/// x^a for x >= 0, with the even-integer fast path.
inline double power_a(const double x, const int even_power_half, const double exponent) noexcept {
  if (even_power_half >= 0) return power_a_minus_two(x, even_power_half, exponent) * x * x;
  return std::pow(x, exponent);
}

/// z^(1/a), with square roots for a = 2^k.
inline double root_a(const double z, const int root_halvings, const double exponent) noexcept {
  if (root_halvings > 0) {
    double x = z;
    for (int k = 0; k < root_halvings; ++k) x = std::sqrt(x);
    return x;
  }
  return std::pow(z, 1.0 / exponent);
}

}  // namespace

namespace {

/// The sums of term_sums() with |u|^(a-2) from `power_a_minus_two`.
template <class Power>
inline TermSums sums_with(const std::array<NonQuadraticLocus::Term, 3>& terms, const double x,
                          const double y, const Power& power_a_minus_two) noexcept {
  // F = sum w |u|^a, u = cS x + cR y: F_x = a sum w |u|^(a-2) u cS, F_xy = a(a-1) sum w
  // |u|^(a-2) cS cR (one power per term); the sums here leave out the factors a, a(a-1).
  TermSums sum;
  for (const NonQuadraticLocus::Term& term : terms) {
    const double u = term.coefficient_s * x + term.coefficient_r * y;
    const double wp = term.weight * power_a_minus_two(u);
    sum.f += wp * u * u;
    sum.f_s += wp * u * term.coefficient_s;
    sum.f_r += wp * u * term.coefficient_r;
    sum.f_ss += wp * term.coefficient_s * term.coefficient_s;
    sum.f_sr += wp * term.coefficient_s * term.coefficient_r;
    sum.f_rr += wp * term.coefficient_r * term.coefficient_r;
  }
  return sum;
}

/// is_outside() with |u|^(a-2) from `power_a_minus_two` and x^a from `power_a`.
template <class PowerMinusTwo, class Power>
inline bool outside_with(const std::array<NonQuadraticLocus::Term, 3>& terms,
                         const double inverse_normaliser, const double mean_Pa,
                         const double radius_Pa, const double stress_Pa,
                         const PowerMinusTwo& power_a_minus_two, const Power& power_a) noexcept {
  // phi > sigma  <=>  F / W > (sigma / scale)^a at unit scale: no root to take.
  const double scale = std::abs(mean_Pa) + std::abs(radius_Pa);
  if (scale == 0.0) return false;
  const double x = mean_Pa / scale;
  const double y = radius_Pa / scale;
  double f = 0.0;
  for (const NonQuadraticLocus::Term& term : terms) {
    const double u = term.coefficient_s * x + term.coefficient_r * y;
    f += term.weight * power_a_minus_two(u) * u * u;
  }
  // NaN stays "not outside", so that the elastic branch passes it on.
  return f * inverse_normaliser > power_a(stress_Pa / scale);
}

}  // namespace

TermSums NonQuadraticLocus::term_sums(const double x, const double y) const noexcept {
  // a = 8 (aluminium, the default) with the power's loop unrolled; the same sums.
  if (even_power_half_ == 3) return sums_with(terms_, x, y, even_power_a_minus_two<3>);
  return sums_with(terms_, x, y, [this](const double u) {
    return power_a_minus_two(u, even_power_half_, exponent_);
  });
}

double NonQuadraticLocus::value(const double mean_Pa, const double radius_Pa) const noexcept {
  // Evaluated at unit scale (phi is homogeneous of degree 1), so that |u|^a neither
  // overflows nor underflows for any stress.
  const double scale = std::abs(mean_Pa) + std::abs(radius_Pa);
  if (scale == 0.0) return 0.0;
  const double x = mean_Pa / scale;
  const double y = radius_Pa / scale;
  double f = 0.0;
  for (const Term& term : terms_) {
    const double u = term.coefficient_s * x + term.coefficient_r * y;
    f += term.weight * power_a_minus_two(u, even_power_half_, exponent_) * u * u;
  }
  return scale * root_a(f * inverse_normaliser_, root_halvings_, exponent_);
}

bool NonQuadraticLocus::is_outside(const double mean_Pa, const double radius_Pa,
                                   const double stress_Pa) const noexcept {
  // a = 8 (aluminium, the default) with the power's loop unrolled; the same test.
  if (even_power_half_ == 3) {
    return outside_with(terms_, inverse_normaliser_, mean_Pa, radius_Pa, stress_Pa,
                        even_power_a_minus_two<3>,
                        [](const double z) { return even_power_a_minus_two<3>(z) * z * z; });
  }
  return outside_with(
      terms_, inverse_normaliser_, mean_Pa, radius_Pa, stress_Pa,
      [this](const double u) { return power_a_minus_two(u, even_power_half_, exponent_); },
      [this](const double z) { return power_a(z, even_power_half_, exponent_); });
}

LocusDerivatives NonQuadraticLocus::derivatives(const double mean_Pa,
                                                const double radius_Pa) const noexcept {
  const double scale = std::abs(mean_Pa) + std::abs(radius_Pa);
  if (scale == 0.0) return {};
  const double x = mean_Pa / scale;
  const double y = radius_Pa / scale;
  const double a = exponent_;
  const TermSums sum = term_sums(x, y);
  // phi = (F / W)^(1/a): phi_x = phi F_x / (a F) (F_x above lacks its factor a, so
  // phi_x = phi f_x / f), phi_xy = phi / (a F) (F_xy + (1/a - 1) F_x F_y / F), which with the
  // factors a and a(a-1) taken out reads phi / f ((a-1) f_xy + (1 - a) f_x f_y / f).
  const double phi_unit = root_a(sum.f * inverse_normaliser_, root_halvings_, a);
  const double g = phi_unit / sum.f;
  LocusDerivatives d;
  d.value = scale * phi_unit;
  d.d_s = g * sum.f_s;
  d.d_r = g * sum.f_r;
  const double h = (a - 1.0) * g / scale;  // second derivatives scale as 1 / stress
  d.d_ss = h * (sum.f_ss - sum.f_s * sum.f_s / sum.f);
  d.d_sr = h * (sum.f_sr - sum.f_s * sum.f_r / sum.f);
  d.d_rr = h * (sum.f_rr - sum.f_r * sum.f_r / sum.f);
  return d;
}

double NonQuadraticLocus::equivalent_stress(const PlaneStress& s) const noexcept {
  return value(0.5 * (s.s11_Pa + s.s22_Pa), mohr_radius(0.5 * (s.s11_Pa - s.s22_Pa), s.s12_Pa));
}

PlaneStress NonQuadraticLocus::gradient(const PlaneStress& s) const noexcept {
  const double half_difference = 0.5 * (s.s11_Pa - s.s22_Pa);
  const double radius = mohr_radius(half_difference, s.s12_Pa);
  const LocusDerivatives d = derivatives(0.5 * (s.s11_Pa + s.s22_Pa), radius);
  // dS/ds11 = dS/ds22 = 1/2; dR/d(s11, s22, s12) = (b/2, -b/2, s12) / R, b the half
  // difference.  At R = 0, b = s12 = 0 and d_r = 0 (phi is even in R): no radial part.
  const double k = radius > 0.0 ? d.d_r / radius : 0.0;
  return {0.5 * d.d_s + 0.5 * k * half_difference, 0.5 * d.d_s - 0.5 * k * half_difference,
          k * s.s12_Pa};
}

double NonQuadraticLocus::normal_point(const double mean, const double radius) const noexcept {
  // The gradient is homogeneous of degree 0, so the point may move on the segment
  // (S, R) = (1 - t, t) from the equibiaxial point (t = 0) to pure shear (t = 1).  There
  // phi_S radius - phi_R mean falls from phi_S radius >= 0 to -phi_R mean <= 0 (the normal
  // turns monotonically on a convex locus).  The gradient of phi is that of F = sum w |u|^a
  // times the positive phi / (a F), so the root is that of f(t) = F_S radius - F_R mean,
  // which needs no root of F: Newton safeguarded by bisection, started from a table of
  // solutions (or, while that table is built, where a quadratic locus with the same
  // equibiaxial and shear yield stresses has its normal).
  if (!(radius > 0.0)) return 0.0;
  if (!(mean > 0.0)) return 1.0;
  double t = 0.0;
  if (start_points_ready_) {
    const double position = radius / (mean + radius) * (n_start_points - 1);
    const int i = std::min(static_cast<int>(position), n_start_points - 2);
    const double w = position - i;
    const auto index = static_cast<std::size_t>(i);
    t = (1.0 - w) * start_points_[index] + w * start_points_[index + 1];
  } else {
    const double s_quadratic = mean / equibiaxial_square_;
    const double r_quadratic = radius / shear_square_;
    t = r_quadratic / (s_quadratic + r_quadratic);
  }
  double low = 0.0;
  double high = 1.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const TermSums d = term_sums(1.0 - t, t);
    const double f = d.f_s * radius - d.f_r * mean;
    if (f == 0.0) return t;
    if (f > 0.0) {
      low = t;
    } else {
      high = t;
    }
    // d/dt along (-1, 1); the factor a - 1 of the second derivatives (the first ones' a is
    // left out of both).
    const double slope =
        (exponent_ - 1.0) * ((d.f_sr - d.f_ss) * radius - (d.f_rr - d.f_sr) * mean);
    const double step = -f / slope;
    // Newton converges quadratically: a step of 1e-10 leaves an error of order 1e-20.
    if (slope < 0.0 && std::abs(step) <= 1e-10) return t + step;
    double next = slope < 0.0 ? t + step : 0.5 * (low + high);
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    if (high - low <= 1e-16) return next;
    t = next;
  }
  return t;
}

InverseFlow NonQuadraticLocus::inverse_flow(const StrainIncrement& d) const noexcept {
  const double mean = 0.5 * (d.e11 + d.e22);
  const double half_difference = 0.5 * (d.e11 - d.e22);
  const double radius = mohr_radius(half_difference, 0.5 * d.g12);
  if (!(std::abs(mean) > 0.0 || radius > 0.0)) return {};
  const double t = normal_point(std::abs(mean), radius);
  const double phi = value(1.0 - t, t);
  // The stress on the unit locus, (S, R) = (1 - t, t) / phi, with S of the sign of the mean.
  const double s_mean = std::copysign((1.0 - t) / phi, mean);
  const double s_radius = t / phi;
  InverseFlow out;
  // Plastic work: s : d eps = 2 (S mean + R radius) = phi(s) d eps_p with phi(s) = 1.
  out.equivalent_strain = 2.0 * ((1.0 - t) * std::abs(mean) + t * radius) / phi;
  // Stress and strain increment share their principal axes (planar isotropy).
  const double cos_part = radius > 0.0 ? half_difference / radius : 0.0;
  const double sin_part = radius > 0.0 ? 0.5 * d.g12 / radius : 0.0;
  out.stress_direction = {s_mean + s_radius * cos_part, s_mean - s_radius * cos_part,
                          s_radius * sin_part};
  return out;
}

double NonQuadraticLocus::equivalent_strain(const StrainIncrement& d) const noexcept {
  return inverse_flow(d).equivalent_strain;
}

double NonQuadraticLocus::approximate_equivalent_strain(const StrainIncrement& d) const noexcept {
  // The dual norm is the largest plastic work s : d eps over the unit locus, reached at the
  // exact normal point.  Here s is taken on the chord between the two tabulated unit-locus
  // points whose normals bracket the increment's direction (radius / (mean + radius) in
  // 32 steps): inside the convex locus, so the work is a little low, by the chord's sagitta
  // and the square of the point's offset from the normal (the work is stationary there):
  // measured at most 0.17 % at a = 8 (unit test), against a rate bucket of 5 %.
  const double mean = std::abs(0.5 * (d.e11 + d.e22));
  const double radius = std::sqrt(0.25 * (d.e11 - d.e22) * (d.e11 - d.e22) + 0.25 * d.g12 * d.g12);
  if (!(mean > 0.0 || radius > 0.0)) return 0.0;
  const double position = radius / (mean + radius) * (n_start_points - 1);
  const int i = std::min(static_cast<int>(position), n_start_points - 2);
  const double w = position - i;
  const auto index = static_cast<std::size_t>(i);
  const double s_mean = (1.0 - w) * unit_points_[index][0] + w * unit_points_[index + 1][0];
  const double s_radius = (1.0 - w) * unit_points_[index][1] + w * unit_points_[index + 1][1];
  return 2.0 * (s_mean * mean + s_radius * radius);
}

PlaneStress NonQuadraticLocus::stress_direction(const StrainIncrement& d) const noexcept {
  return inverse_flow(d).stress_direction;
}

bool NonQuadraticLocus::plastic_return(const double mean_trial_Pa, const double radius_trial_Pa,
                                       const double eq_plastic_strain,
                                       const FlowValue& initial_yield,
                                       const PlaneStressElasticity& elasticity,
                                       const FlowCurveSlice& flow, double& mean_Pa,
                                       double& radius_Pa, double& multiplier,
                                       double& mean_gradient) const noexcept {
  // Backward Euler with d eps_p = d lambda (phi is homogeneous of degree 1): the mean and
  // the radius of the plastic strain increment are d lambda phi_S / 2 and d lambda phi_R / 2,
  // and isotropic elasticity maps them onto S and R with E/(1-nu) and E/(1+nu):
  //   r1 = S - S_trial + kS dl phi_S = 0,  kS = E / (2 (1 - nu)),
  //   r2 = R - R_trial + kR dl phi_R = 0,  kR = E / (2 (1 + nu)),
  //   r3 = phi(S, R) - sigma_y(eps_p + dl) = 0.
  const double youngs_modulus = elasticity.youngs_modulus_Pa;
  const double nu = elasticity.poisson_ratio;
  const double k_s = 0.5 * youngs_modulus / (1.0 - nu);
  const double k_r = 0.5 * youngs_modulus / (1.0 + nu);
  struct Residual {
    LocusDerivatives d;
    FlowValue yield;
    double r1, r2, r3;
    [[nodiscard]] double merit() const noexcept { return r1 * r1 + r2 * r2 + r3 * r3; }
  };
  const auto residual = [&](const double s, const double r, const double dl) {
    Residual out;
    out.d = derivatives(s, r);
    out.yield = flow.evaluate(eq_plastic_strain + dl);
    out.r1 = s - mean_trial_Pa + k_s * dl * out.d.d_s;
    out.r2 = r - radius_trial_Pa + k_r * dl * out.d.d_r;
    out.r3 = out.d.value - out.yield.stress_Pa;
    return out;
  };
  double s = mean_trial_Pa;
  double r = radius_trial_Pa;
  double dl = 0.0;
  // At the trial point (d lambda = 0) the yield stress is known already.
  Residual now;
  now.d = derivatives(s, r);
  now.yield = initial_yield;
  now.r1 = 0.0;
  now.r2 = 0.0;
  now.r3 = now.d.value - initial_yield.stress_Pa;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double tolerance = 1e-12 * now.yield.stress_Pa;
    if (std::abs(now.r1) <= tolerance && std::abs(now.r2) <= tolerance &&
        std::abs(now.r3) <= tolerance) {
      mean_Pa = s;
      radius_Pa = r;
      multiplier = dl;
      mean_gradient = now.d.d_s;
      return true;
    }
    // Newton: [A b; n^T -H] (dS, dR, d dl) = -(r12, r3), A = I + dl K Hess(phi),
    // b = K grad(phi), n = grad(phi), H the hardening slope; eliminated through A^-1.
    const LocusDerivatives& d = now.d;
    const double a11 = 1.0 + k_s * dl * d.d_ss;
    const double a12 = k_s * dl * d.d_sr;
    const double a21 = k_r * dl * d.d_sr;
    const double a22 = 1.0 + k_r * dl * d.d_rr;
    const double det = a11 * a22 - a12 * a21;
    const auto solve = [&](const double v1, const double v2, double& x1, double& x2) {
      x1 = (a22 * v1 - a12 * v2) / det;
      x2 = (a11 * v2 - a21 * v1) / det;
    };
    double ar1 = 0.0, ar2 = 0.0, ab1 = 0.0, ab2 = 0.0;
    solve(now.r1, now.r2, ar1, ar2);
    solve(k_s * d.d_s, k_r * d.d_r, ab1, ab2);
    const double denominator = d.d_s * ab1 + d.d_r * ab2 + now.yield.slope_Pa;
    const double step_dl = (now.r3 - d.d_s * ar1 - d.d_r * ar2) / denominator;
    const double step_s = -(ar1 + ab1 * step_dl);
    const double step_r = -(ar2 + ab2 * step_dl);
    if (!std::isfinite(step_dl) || !std::isfinite(step_s) || !std::isfinite(step_r)) break;
    // Backtracking on the squared residual, keeping R >= 0 and dl >= 0.
    const double merit = now.merit();
    double alpha = 1.0;
    bool accepted = false;
    for (int halving = 0; halving < 40; ++halving, alpha *= 0.5) {
      const double s_new = s + alpha * step_s;
      const double r_new = std::max(r + alpha * step_r, 0.0);
      const double dl_new = std::max(dl + alpha * step_dl, 0.0);
      const Residual trial = residual(s_new, r_new, dl_new);
      if (trial.merit() <= (1.0 - 1e-4 * alpha) * merit) {
        s = s_new;
        r = r_new;
        dl = dl_new;
        now = trial;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  mean_Pa = s;
  radius_Pa = r;
  multiplier = dl;
  mean_gradient = now.d.d_s;
  return false;
}

namespace {

/// The elastic predictor in (S, b, s12) and the Mohr radius of the trial stress.
struct ElasticTrial {
  double mean_before, mean_trial, b_trial, s12_trial, radius_trial;
};

inline ElasticTrial elastic_trial(const PlaneStressElasticity& elasticity,
                                  const MaterialPointState& before,
                                  const StrainIncrement& increment) noexcept {
  const double youngs_modulus = elasticity.youngs_modulus_Pa;
  const double nu = elasticity.poisson_ratio;
  // The mean stress S and the deviator (b, s12) separately.
  ElasticTrial trial{};
  trial.mean_before = 0.5 * (before.stress.s11_Pa + before.stress.s22_Pa);
  trial.mean_trial =
      trial.mean_before + youngs_modulus / (1.0 - nu) * 0.5 * (increment.e11 + increment.e22);
  trial.b_trial = 0.5 * (before.stress.s11_Pa - before.stress.s22_Pa) +
                  youngs_modulus / (1.0 + nu) * 0.5 * (increment.e11 - increment.e22);
  trial.s12_trial = before.stress.s12_Pa + 0.5 * youngs_modulus / (1.0 + nu) * increment.g12;
  trial.radius_trial = mohr_radius(trial.b_trial, trial.s12_trial);
  return trial;
}

/// The update of a point that stays elastic: the trial stress.
inline StressUpdate elastic_result(const ElasticTrial& trial,
                                   const PlaneStressElasticity& elasticity,
                                   const double eq_plastic_strain) noexcept {
  StressUpdate update;
  update.state.stress = {trial.mean_trial + trial.b_trial, trial.mean_trial - trial.b_trial,
                         trial.s12_trial};
  update.state.eq_plastic_strain = eq_plastic_strain;
  update.thickness_strain_increment = -elasticity.poisson_ratio / elasticity.youngs_modulus_Pa *
                                      2.0 * (trial.mean_trial - trial.mean_before);
  return update;
}

}  // namespace

bool NonQuadraticLocus::elastic_update(const PlaneStressElasticity& elasticity,
                                       const MaterialPointState& before,
                                       const StrainIncrement& increment,
                                       const double yield_bound_Pa,
                                       StressUpdate& update) const noexcept {
  const ElasticTrial trial = elastic_trial(elasticity, before, increment);
  // The test of update_once(): is_outside() grows with the stress it is given, so a trial
  // inside the bound is inside every yield stress above it.
  if (is_outside(trial.mean_trial, trial.radius_trial, yield_bound_Pa * (1.0 + 1e-13))) {
    return false;
  }
  update = elastic_result(trial, elasticity, before.eq_plastic_strain);
  return true;
}

StressUpdate NonQuadraticLocus::update_once(const PlaneStressElasticity& elasticity,
                                            const FlowCurveSlice& flow,
                                            const MaterialPointState& before,
                                            const StrainIncrement& increment,
                                            const FlowValue& yield_before,
                                            bool& converged) const noexcept {
  const double youngs_modulus = elasticity.youngs_modulus_Pa;
  const double nu = elasticity.poisson_ratio;
  // Elastic predictor.
  const ElasticTrial trial = elastic_trial(elasticity, before, increment);
  const double mean_before = trial.mean_before;
  const double mean_trial = trial.mean_trial;
  const double b_trial = trial.b_trial;
  const double s12_trial = trial.s12_trial;
  const double radius_trial = trial.radius_trial;
  const double eps_p = before.eq_plastic_strain;
  const FlowValue& yield = yield_before;
  StressUpdate update;
  converged = true;
  if (!is_outside(mean_trial, radius_trial, yield.stress_Pa * (1.0 + 1e-13))) {
    return elastic_result(trial, elasticity, eps_p);
  }
  double mean = mean_trial;
  double radius = radius_trial;
  double multiplier = 0.0;
  double mean_gradient = 0.0;
  converged = plastic_return(mean_trial, radius_trial, eps_p, yield, elasticity, flow, mean, radius,
                             multiplier, mean_gradient);
  // The deviator keeps the trial's direction; only its length changes.
  const double shrink = radius_trial > 0.0 ? radius / radius_trial : 0.0;
  const double b = b_trial * shrink;
  update.state.stress = {mean + b, mean - b, s12_trial * shrink};
  update.state.eq_plastic_strain = eps_p + multiplier;
  // Plastic thickness strain -(d e11p + d e22p) = -dl phi_S (incompressibility).
  update.thickness_strain_increment =
      -nu / youngs_modulus * 2.0 * (mean - mean_before) - multiplier * mean_gradient;
  update.eq_plastic_strain_increment = multiplier;
  update.plastic = true;
  return update;
}

StressUpdate NonQuadraticLocus::update(const PlaneStressElasticity& elasticity,
                                       const FlowCurveSlice& flow, const MaterialPointState& before,
                                       const StrainIncrement& increment) const noexcept {
  return update(elasticity, flow, before, increment, flow.evaluate(before.eq_plastic_strain));
}

StressUpdate NonQuadraticLocus::update(const PlaneStressElasticity& elasticity,
                                       const FlowCurveSlice& flow, const MaterialPointState& before,
                                       const StrainIncrement& increment,
                                       const FlowValue& yield_before) const noexcept {
  bool converged = true;
  const StressUpdate once =
      update_once(elasticity, flow, before, increment, yield_before, converged);
  if (converged) return once;
  // Last resort for an increment too large for Newton near a sharp corner of the locus:
  // 2, 4, ..., 64 equal sub-steps.
  for (int n_parts = 2; n_parts <= 64; n_parts *= 2) {
    const double part = 1.0 / n_parts;
    const StrainIncrement step{increment.e11 * part, increment.e22 * part, increment.g12 * part};
    StressUpdate total;
    total.state = before;
    bool all_converged = true;
    for (int k = 0; k < n_parts && all_converged; ++k) {
      const StressUpdate u =
          update_once(elasticity, flow, total.state, step,
                      flow.evaluate(total.state.eq_plastic_strain), all_converged);
      total.state = u.state;
      total.thickness_strain_increment += u.thickness_strain_increment;
      total.eq_plastic_strain_increment += u.eq_plastic_strain_increment;
      total.plastic = total.plastic || u.plastic;
    }
    if (all_converged) return total;
  }
  return once;
}

}  // namespace hgmf::material
