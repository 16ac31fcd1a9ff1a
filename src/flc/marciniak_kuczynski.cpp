#include "flc/marciniak_kuczynski.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <variant>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/golden_section.hpp"
#include "material/yield_locus.hpp"

namespace hgmf::flc {

void validate(const MkOptions& options) {
  const auto require = [](const bool ok, const MkField field, const char* what,
                          const double value) {
    if (!ok) throw ParameterError<MkField>(field, fmt::format("{}, got {}", what, value));
  };
  require(options.imperfection_f0 > 0.0 && options.imperfection_f0 < 1.0, MkField::imperfection,
          "the imperfection f0 must be in (0, 1)", options.imperfection_f0);
  require(options.strain_rate_per_s > 0.0 && std::isfinite(options.strain_rate_per_s),
          MkField::strain_rate, "the homogeneous strain rate must be > 0 1/s",
          options.strain_rate_per_s);
  require(options.groove_angle_step_rad >= min_groove_angle_step_rad &&
              options.groove_angle_step_rad <= 0.5 * pi,
          MkField::groove_angle_step, "the groove angle step must be in [0.1, 90] deg",
          options.groove_angle_step_rad);
  require(options.max_groove_angle_rad >= 0.0 && options.max_groove_angle_rad < 0.5 * pi,
          MkField::max_groove_angle, "the largest groove angle must be in [0, 90) deg",
          options.max_groove_angle_rad);
  // Any tolerance >= 0 ends: the golden-section search stops after 100 steps (0.618^100).
  require(options.groove_angle_tolerance_rad >= 0.0 &&
              std::isfinite(options.groove_angle_tolerance_rad),
          MkField::groove_angle_tolerance, "the groove angle tolerance must be >= 0",
          options.groove_angle_tolerance_rad);
  require(options.strain_increment >= min_strain_increment && options.strain_increment <= 0.05,
          MkField::strain_increment, "the strain increment must be in [1e-5, 0.05]",
          options.strain_increment);
  require(options.localization_ratio > 1.0 && options.localization_ratio <= 1000.0,
          MkField::localization_ratio, "the localisation ratio must be in (1, 1000]",
          options.localization_ratio);
  require(options.max_eq_strain > 0.0 && options.max_eq_strain <= 10.0, MkField::max_eq_strain,
          "the largest equivalent strain must be in (0, 10]", options.max_eq_strain);
  if (options.path_ratios.empty()) {
    throw ParameterError<MkField>(MkField::path_ratios, "at least one path ratio is needed");
  }
  for (const double rho : options.path_ratios) {
    require(rho >= -1.0 && rho <= 1.0, MkField::path_ratios, "path ratios must be in [-1, 1]", rho);
  }
}

namespace {

/// The groove zone's unknowns in groove axes (n normal to the groove, t along it).
struct GrooveIncrement {
  double e_nn = 0.0;  ///< normal strain increment
  double g_nt = 0.0;  ///< engineering shear increment
};

/// What one M-K run needs at every increment, fixed for the run: the material, and its
/// yield function at the run's temperature (Hill-48 or a non-quadratic one, a template
/// parameter: chosen once per run, not per increment).
template <class Locus>
struct Run {
  const material::SheetMaterial* material;
  const Locus* locus;
  double temperature_C;
  double youngs_modulus_Pa;
  double rate_a;  ///< homogeneous equivalent strain rate [1/s]
};

template <class Locus>
double flow_stress(const Run<Locus>& run, const double eq_strain, const double rate) {
  return run.material->flow.flow_stress_Pa(eq_strain, rate, run.temperature_C,
                                           run.youngs_modulus_Pa);
}

/// Equilibrium residual of the groove for a trial increment (normalised by the homogeneous
/// force per unit length).  Returns false if the trial is unusable (no deformation).
struct GrooveResidual {
  double normal = 0.0;
  double shear = 0.0;
  double eq_strain_increment = 0.0;
  double log_thickness_after = 0.0;
};

template <class Locus>
bool groove_residual(const Run<Locus>& run, const GrooveIncrement& x, const double e_tt,
                     const double eq_strain_b, const double log_thickness_b, const double dt,
                     const double force_nn, const double force_nt, const double force_scale,
                     GrooveResidual& out) {
  const material::StrainIncrement d{x.e_nn, e_tt, x.g_nt};
  const material::InverseFlow flow = run.locus->inverse_flow(d);
  const double d_eq = flow.equivalent_strain;
  if (!(d_eq > 0.0) || !std::isfinite(d_eq)) return false;
  const material::PlaneStress& direction = flow.stress_direction;
  const double sigma = flow_stress(run, eq_strain_b + d_eq, d_eq / dt);
  const double log_thickness = log_thickness_b - (x.e_nn + e_tt);
  const double thickness = std::exp(log_thickness);
  out.normal = (sigma * direction.s11_Pa * thickness - force_nn) / force_scale;
  out.shear = (sigma * direction.s12_Pa * thickness - force_nt) / force_scale;
  out.eq_strain_increment = d_eq;
  out.log_thickness_after = log_thickness;
  return std::isfinite(out.normal) && std::isfinite(out.shear);
}

/// Newton on the groove increment with a finite-difference Jacobian and step halving.
/// Returns false when no equilibrium is found (the groove cannot carry the load).
template <class Locus>
bool solve_groove(const Run<Locus>& run, GrooveIncrement& x, const double e_tt,
                  const double eq_strain_b, const double log_thickness_b, const double dt,
                  const double force_nn, const double force_nt, const double force_scale,
                  const double strain_scale, GrooveResidual& result) {
  GrooveResidual r0;
  if (!groove_residual(run, x, e_tt, eq_strain_b, log_thickness_b, dt, force_nn, force_nt,
                       force_scale, r0)) {
    return false;
  }
  constexpr double tolerance = 1e-11;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double norm0 = std::max(std::abs(r0.normal), std::abs(r0.shear));
    if (norm0 <= tolerance) {
      result = r0;
      return true;
    }
    const double h0 = 1e-7 * std::max(std::abs(x.e_nn), strain_scale);
    const double h1 = 1e-7 * std::max(std::abs(x.g_nt), strain_scale);
    GrooveResidual r_a;
    GrooveResidual r_b;
    if (!groove_residual(run, {x.e_nn + h0, x.g_nt}, e_tt, eq_strain_b, log_thickness_b, dt,
                         force_nn, force_nt, force_scale, r_a) ||
        !groove_residual(run, {x.e_nn, x.g_nt + h1}, e_tt, eq_strain_b, log_thickness_b, dt,
                         force_nn, force_nt, force_scale, r_b)) {
      return false;
    }
    const double j00 = (r_a.normal - r0.normal) / h0;
    const double j10 = (r_a.shear - r0.shear) / h0;
    const double j01 = (r_b.normal - r0.normal) / h1;
    const double j11 = (r_b.shear - r0.shear) / h1;
    const double det = j00 * j11 - j01 * j10;
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return false;
    const double step0 = -(j11 * r0.normal - j01 * r0.shear) / det;
    const double step1 = -(-j10 * r0.normal + j00 * r0.shear) / det;
    // Damped update: halve until the residual decreases.
    double lambda = 1.0;
    bool accepted = false;
    for (int halving = 0; halving < 20; ++halving, lambda *= 0.5) {
      const GrooveIncrement trial{x.e_nn + lambda * step0, x.g_nt + lambda * step1};
      GrooveResidual r_trial;
      if (groove_residual(run, trial, e_tt, eq_strain_b, log_thickness_b, dt, force_nn, force_nt,
                          force_scale, r_trial) &&
          std::max(std::abs(r_trial.normal), std::abs(r_trial.shear)) < norm0) {
        x = trial;
        r0 = r_trial;
        accepted = true;
        break;
      }
    }
    if (!accepted) return false;
  }
  if (std::max(std::abs(r0.normal), std::abs(r0.shear)) <= 1e-8) {
    result = r0;
    return true;
  }
  return false;
}

template <class Locus>
FlcPoint mk_point(const material::SheetMaterial& material, const Locus& locus,
                  const double temperature_C, const double path_ratio,
                  const double groove_angle_rad, const MkOptions& options) {
  const Run<Locus> run{&material, &locus, temperature_C, material.youngs_modulus_Pa(temperature_C),
                       options.strain_rate_per_s};
  const double rho = path_ratio;
  // Homogeneous zone: principal strain increments (1, rho) * d_eq / kappa and the stress
  // direction of the yield function's flow rule for that strain path.
  const double kappa = locus.equivalent_strain({1.0, rho, 0.0});
  const material::PlaneStress u_a = locus.stress_direction({1.0, rho, 0.0});

  double eq_a = 0.0;     // homogeneous equivalent plastic strain
  double eq_b = 0.0;     // groove equivalent plastic strain
  double log_t_a = 0.0;  // ln(t_a / t0)
  double log_t_b = std::log(options.imperfection_f0);
  double tan_psi = std::tan(groove_angle_rad);
  GrooveIncrement guess;  // the groove increment of the previous step (scaled)
  bool have_guess = false;
  double previous_ratio = 1.0;
  double previous_eq_a = 0.0;

  const auto point_at = [&](const double eq) {
    return FlcPoint{rho, rho * eq / kappa, eq / kappa, groove_angle_rad, true};
  };

  while (eq_a < options.max_eq_strain) {
    const double cos_psi = 1.0 / std::sqrt(1.0 + tan_psi * tan_psi);
    const double sin_psi = tan_psi * cos_psi;
    const double c2 = cos_psi * cos_psi;
    const double s2 = sin_psi * sin_psi;
    const double sc = sin_psi * cos_psi;
    GrooveResidual groove;
    // One increment d_eq_a of the homogeneous zone: solve the groove's equilibrium.
    const auto attempt = [&](const double d_eq_a) {
      const double d1 = d_eq_a / kappa;
      const double d2 = rho * d1;
      const double dt = d_eq_a / run.rate_a;
      // Homogeneous zone at the end of the increment (backward Euler).
      const double sigma_a = flow_stress(run, eq_a + d_eq_a, run.rate_a);
      const double t_a = std::exp(log_t_a - (d1 + d2));
      const double force_nn = sigma_a * (u_a.s11_Pa * c2 + u_a.s22_Pa * s2) * t_a;
      const double force_nt = sigma_a * (u_a.s22_Pa - u_a.s11_Pa) * sc * t_a;
      const double force_scale = sigma_a * t_a;
      // Compatibility: the groove's strain along itself equals the homogeneous one.
      const double e_tt = d1 * s2 + d2 * c2;
      GrooveIncrement x = have_guess ? GrooveIncrement{guess.e_nn * d_eq_a, guess.g_nt * d_eq_a}
                                     : GrooveIncrement{d1 * c2 + d2 * s2, 2.0 * (d2 - d1) * sc};
      if (!solve_groove(run, x, e_tt, eq_b, log_t_b, dt, force_nn, force_nt, force_scale, d_eq_a,
                        groove)) {
        return false;
      }
      guess = {x.e_nn / d_eq_a, x.g_nt / d_eq_a};
      have_guess = true;
      return true;
    };
    double d_eq_a = options.strain_increment / std::max(1.0, previous_ratio);
    bool solved = attempt(d_eq_a);
    for (int cut = 0; cut < 12 && !solved; ++cut) {
      d_eq_a *= 0.5;
      solved = attempt(d_eq_a);
    }
    if (!solved) {
      // No equilibrium in the groove even for a tiny increment: it cannot carry the load.
      return point_at(eq_a);
    }
    const double d1 = d_eq_a / kappa;
    const double d2 = rho * d1;
    const double ratio = groove.eq_strain_increment / d_eq_a;
    eq_a += d_eq_a;
    eq_b += groove.eq_strain_increment;
    log_t_a -= d1 + d2;
    log_t_b = groove.log_thickness_after;
    // The groove turns with the homogeneous deformation: tan psi = tan psi0 exp(e1 - e2).
    tan_psi *= std::exp(d1 - d2);
    if (ratio >= options.localization_ratio) {
      // Interpolate the crossing of the ratio between the last two increments.
      const double w =
          previous_ratio < options.localization_ratio
              ? (options.localization_ratio - previous_ratio) / (ratio - previous_ratio)
              : 1.0;
      return point_at(previous_eq_a + w * (eq_a - previous_eq_a));
    }
    previous_ratio = ratio;
    previous_eq_a = eq_a;
  }
  FlcPoint point = point_at(eq_a);
  point.localized = false;
  return point;
}

template <class Locus>
FlcPoint search_groove_angle(const material::SheetMaterial& material, const Locus& locus,
                             const double temperature_C, const double rho,
                             const MkOptions& options) {
  const auto run = [&](const double psi) {
    return mk_point(material, locus, temperature_C, rho, psi, options);
  };
  // Coarse scan.
  const auto n_steps = static_cast<int>(
      std::floor(options.max_groove_angle_rad / options.groove_angle_step_rad + 1e-9));
  FlcPoint best = run(0.0);
  int best_index = 0;
  for (int i = 1; i <= n_steps; ++i) {
    const FlcPoint candidate = run(i * options.groove_angle_step_rad);
    if (candidate.major_strain < best.major_strain) {
      best = candidate;
      best_index = i;
    }
  }
  if (options.groove_angle_tolerance_rad <= 0.0 || n_steps == 0) return best;
  // Golden-section search within the neighbouring coarse steps.
  const double low = std::max(0.0, (best_index - 1) * options.groove_angle_step_rad);
  const double high =
      std::min(options.max_groove_angle_rad, (best_index + 1) * options.groove_angle_step_rad);
  // The cap of 100 steps (0.618^100) ends a tolerance below the bracket's rounding.
  const auto refined = golden_section_minimum(
      run, [](const FlcPoint& a, const FlcPoint& b) { return a.major_strain < b.major_strain; },
      low, high, options.groove_angle_tolerance_rad, 100);
  if (refined.value.major_strain < best.major_strain) best = refined.value;
  return best;
}

template <class Locus>
FlcPoint mk_limit(const material::SheetMaterial& material, const Locus& locus,
                  const double temperature_C, const double path_ratio, const MkOptions& options) {
  const bool search = path_ratio < 0.0 || options.search_right_side;
  return search ? search_groove_angle(material, locus, temperature_C, path_ratio, options)
                : mk_point(material, locus, temperature_C, path_ratio, 0.0, options);
}

}  // namespace

// The public entry points resolve the yield function once (std::visit) and run the
// templated code for it: no dispatch inside the increments.
FlcPoint marciniak_kuczynski_point(const material::SheetMaterial& material,
                                   const double temperature_C, const double path_ratio,
                                   const double groove_angle_rad, const MkOptions& options) {
  return std::visit(
      [&](const auto& locus) {
        return mk_point(material, locus, temperature_C, path_ratio, groove_angle_rad, options);
      },
      material::yield_locus_at(material, temperature_C));
}

FlcPoint marciniak_kuczynski_limit(const material::SheetMaterial& material,
                                   const double temperature_C, const double path_ratio,
                                   const MkOptions& options) {
  return std::visit(
      [&](const auto& locus) {
        return mk_limit(material, locus, temperature_C, path_ratio, options);
      },
      material::yield_locus_at(material, temperature_C));
}

std::vector<FlcPoint> marciniak_kuczynski_flc(const material::SheetMaterial& material,
                                              const double temperature_C,
                                              const MkOptions& options) {
  const auto n_ratios = static_cast<std::ptrdiff_t>(options.path_ratios.size());
  std::vector<FlcPoint> points(options.path_ratios.size());
  const material::YieldLocus yield_locus = material::yield_locus_at(material, temperature_C);
  std::visit(
      [&](const auto& locus) {
#pragma omp parallel for schedule(dynamic, 1)
        for (std::ptrdiff_t i = 0; i < n_ratios; ++i) {
          const auto index = static_cast<std::size_t>(i);
          points[index] =
              mk_limit(material, locus, temperature_C, options.path_ratios[index], options);
        }
      },
      yield_locus);
  return points;
}

}  // namespace hgmf::flc
