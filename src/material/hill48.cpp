#include "material/hill48.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hgmf::material {

double hill48_equivalent_stress(const PlaneStress& s, const double r_value) noexcept {
  const double r = r_value;
  const double square = s.s11_Pa * s.s11_Pa + s.s22_Pa * s.s22_Pa -
                        2.0 * r / (1.0 + r) * s.s11_Pa * s.s22_Pa +
                        2.0 * (1.0 + 2.0 * r) / (1.0 + r) * s.s12_Pa * s.s12_Pa;
  return std::sqrt(std::max(square, 0.0));
}

PlaneStress hill48_gradient(const PlaneStress& s, const double r_value) noexcept {
  const double phi = hill48_equivalent_stress(s, r_value);
  if (!(phi > 0.0)) return {};
  const double a = r_value / (1.0 + r_value);
  const double shear = 2.0 * (1.0 + 2.0 * r_value) / (1.0 + r_value);
  return {(s.s11_Pa - a * s.s22_Pa) / phi, (s.s22_Pa - a * s.s11_Pa) / phi, shear * s.s12_Pa / phi};
}

double hill48_equivalent_strain(const StrainIncrement& d, const double r_value) noexcept {
  const double r = r_value;
  const double ea = 0.5 * (d.e11 + d.e22);
  const double eb = 0.5 * (d.e11 - d.e22);
  const double square = 2.0 * (1.0 + r) * ea * ea +
                        2.0 * (1.0 + r) / (1.0 + 2.0 * r) * (eb * eb + 0.25 * d.g12 * d.g12);
  return std::sqrt(std::max(square, 0.0));
}

PlaneStress hill48_stress_direction(const StrainIncrement& d, const double r_value) noexcept {
  const double eq = hill48_equivalent_strain(d, r_value);
  if (!(eq > 0.0)) return {};
  const double r = r_value;
  // Inverse of 2 ea = eq * 2/(1+r) sa/phi, 2 eb = eq * 2(1+2r)/(1+r) sb/phi,
  // g12 = eq * 2(1+2r)/(1+r) s12/phi.
  const double sa = (1.0 + r) * 0.5 * (d.e11 + d.e22) / eq;
  const double sb = (1.0 + r) / (1.0 + 2.0 * r) * 0.5 * (d.e11 - d.e22) / eq;
  const double s12 = (1.0 + r) / (2.0 * (1.0 + 2.0 * r)) * d.g12 / eq;
  return {sa + sb, sa - sb, s12};
}

StressUpdate hill48_update(const SheetMaterial& material, const MaterialPointState& before,
                           const StrainIncrement& increment, const double strain_rate_per_s,
                           const double temperature_C) noexcept {
  return hill48_update(material, material.flow_at(strain_rate_per_s, temperature_C), before,
                       increment, temperature_C);
}

StressUpdate hill48_update(const SheetMaterial& material, const FlowCurveSlice& flow,
                           const MaterialPointState& before, const StrainIncrement& increment,
                           const double temperature_C) noexcept {
  return hill48_update({material.youngs_modulus_Pa(temperature_C), material.poisson_ratio},
                       material.r_value(temperature_C), flow, before, increment);
}

StressUpdate hill48_update(const PlaneStressElasticity& elasticity, const double r_value,
                           const FlowCurveSlice& flow, const MaterialPointState& before,
                           const StrainIncrement& increment) noexcept {
  return hill48_update(elasticity, r_value, flow, before, increment,
                       flow.evaluate(before.eq_plastic_strain));
}

namespace {

/// The elastic predictor in (sa, sb, s12) and Hill-48's phi of the trial stress.
struct Hill48Trial {
  double sa_before, sa_trial, sb_trial, s12_trial;
  double mean_square, deviator_square;  ///< the two parts of phi^2
  double phi_trial;
};

inline Hill48Trial hill48_trial(const PlaneStressElasticity& elasticity, const double r,
                                const MaterialPointState& before,
                                const StrainIncrement& increment) noexcept {
  const double youngs_modulus = elasticity.youngs_modulus_Pa;
  const double nu = elasticity.poisson_ratio;
  const double bulk_plane = youngs_modulus / (1.0 - nu);  // sa = bulk_plane * ea
  const double shear2 = youngs_modulus / (1.0 + nu);      // sb = 2G eb, s12 = G g12
  Hill48Trial trial{};
  trial.sa_before = 0.5 * (before.stress.s11_Pa + before.stress.s22_Pa);
  trial.sa_trial = trial.sa_before + bulk_plane * 0.5 * (increment.e11 + increment.e22);
  trial.sb_trial = 0.5 * (before.stress.s11_Pa - before.stress.s22_Pa) +
                   shear2 * 0.5 * (increment.e11 - increment.e22);
  trial.s12_trial = before.stress.s12_Pa + 0.5 * shear2 * increment.g12;
  const double ca = 2.0 / (1.0 + r);
  const double cb = 2.0 * (1.0 + 2.0 * r) / (1.0 + r);
  trial.mean_square = ca * trial.sa_trial * trial.sa_trial;
  trial.deviator_square =
      cb * (trial.sb_trial * trial.sb_trial + trial.s12_trial * trial.s12_trial);
  trial.phi_trial = std::sqrt(trial.mean_square + trial.deviator_square);
  return trial;
}

/// The update of a point that stays elastic: the trial stress.
inline StressUpdate hill48_elastic_result(const Hill48Trial& trial,
                                          const PlaneStressElasticity& elasticity,
                                          const double eq_plastic_strain) noexcept {
  StressUpdate update;
  update.state.stress = {trial.sa_trial + trial.sb_trial, trial.sa_trial - trial.sb_trial,
                         trial.s12_trial};
  update.state.eq_plastic_strain = eq_plastic_strain;
  update.thickness_strain_increment = -elasticity.poisson_ratio / elasticity.youngs_modulus_Pa *
                                      2.0 * (trial.sa_trial - trial.sa_before);
  update.eq_plastic_strain_increment = 0.0;
  update.plastic = false;
  return update;
}

}  // namespace

bool hill48_elastic_update(const PlaneStressElasticity& elasticity, const double r_value,
                           const MaterialPointState& before, const StrainIncrement& increment,
                           const double yield_bound_Pa, StressUpdate& update) noexcept {
  const Hill48Trial trial = hill48_trial(elasticity, r_value, before, increment);
  // The test of hill48_update(), monotone in the yield stress.
  if (trial.phi_trial > yield_bound_Pa * (1.0 + 1e-13)) return false;
  update = hill48_elastic_result(trial, elasticity, before.eq_plastic_strain);
  return true;
}

StressUpdate hill48_update(const PlaneStressElasticity& elasticity, const double r_value,
                           const FlowCurveSlice& flow, const MaterialPointState& before,
                           const StrainIncrement& increment,
                           const FlowValue& yield_before) noexcept {
  const double youngs_modulus = elasticity.youngs_modulus_Pa;
  const double nu = elasticity.poisson_ratio;
  const double r = r_value;

  // Elastic predictor in (sa, sb, s12).
  const double bulk_plane = youngs_modulus / (1.0 - nu);  // sa = bulk_plane * ea
  const double shear2 = youngs_modulus / (1.0 + nu);      // sb = 2G eb, s12 = G g12
  const Hill48Trial trial = hill48_trial(elasticity, r, before, increment);
  const double sa_trial = trial.sa_trial;
  const double sb_trial = trial.sb_trial;
  const double s12_trial = trial.s12_trial;
  const double phi_trial = trial.phi_trial;
  const double sa_before = trial.sa_before;
  const double mean_square = trial.mean_square;
  const double deviator_square = trial.deviator_square;
  const double ca = 2.0 / (1.0 + r);
  const double cb = 2.0 * (1.0 + 2.0 * r) / (1.0 + r);

  const double eps_p = before.eq_plastic_strain;
  const FlowValue& yield = yield_before;

  if (!(phi_trial > yield.stress_Pa * (1.0 + 1e-13))) {
    return hill48_elastic_result(trial, elasticity, eps_p);
  }
  StressUpdate update;

  // Plastic corrector: with the multiplier g = d eps_p / phi, the flow rule gives
  // sa = sa_trial / (1 + ka g), (sb, s12) = (sb, s12)_trial / (1 + kb g).  Consistency,
  // phi(g) = sigma_y(eps_p + g phi(g)), is solved in the scaled form
  //     R(g) = (1 + kb g) (phi(g) - sigma_y) = sqrt(M q^2 + D) - (1 + kb g) sigma_y,
  // q = (1 + kb g)/(1 + ka g), which is nearly linear in g when the deviatoric part
  // dominates (phi itself falls like 1/(1 + kb g), which slows Newton on large increments).
  // R has the sign of phi - sigma_y, decreasing in g for non-negative hardening, R(0) > 0;
  // each residual sign narrows the bracket [g_low, g_high] that guards the Newton steps.
  const double ka = bulk_plane * 0.5 * ca;
  const double kb = shear2 * 0.5 * cb;
  const double tolerance = 1e-12 * yield.stress_Pa;
  double g_low = 0.0;
  double g_high = std::numeric_limits<double>::infinity();
  // First Newton step from g = 0, where R = phi_trial - sigma_y and the flow value is known.
  double g = 0.0;
  {
    const double dphi_scaled = mean_square * (kb - ka) / phi_trial;
    const double slope = dphi_scaled - kb * yield.stress_Pa - yield.slope_Pa * phi_trial;
    g = -(phi_trial - yield.stress_Pa) / slope;
    if (!(g > 0.0)) g = (phi_trial - yield.stress_Pa) / (kb * phi_trial);
  }
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double a_factor = 1.0 + ka * g;
    const double b_factor = 1.0 + kb * g;
    const double q = b_factor / a_factor;
    const double phi_scaled = std::sqrt(mean_square * q * q + deviator_square);
    const double delta = g * phi_scaled / b_factor;
    const FlowValue value = flow.evaluate(eps_p + delta);
    const double residual = phi_scaled - b_factor * value.stress_Pa;
    if (std::abs(residual) <= tolerance * b_factor) break;
    if (residual > 0.0) {
      g_low = g;
    } else {
      g_high = g;
    }
    const double dq = (kb - ka) / (a_factor * a_factor);
    const double dphi_scaled = mean_square * q * dq / phi_scaled;
    const double ddelta = phi_scaled / (b_factor * b_factor) + g * dphi_scaled / b_factor;
    const double slope = dphi_scaled - kb * value.stress_Pa - b_factor * value.slope_Pa * ddelta;
    double g_next = g - residual / slope;
    if (!(g_next > g_low && g_next < g_high)) {
      // Newton left the bracket: bisect, or expand when no upper bound is known yet.
      g_next = std::isfinite(g_high) ? 0.5 * (g_low + g_high) : 2.0 * g + 1.0 / kb;
    }
    g = g_next;
  }
  const double fa = 1.0 / (1.0 + ka * g);
  const double fb = 1.0 / (1.0 + kb * g);
  const double sa = sa_trial * fa;
  const double sb = sb_trial * fb;
  const double s12 = s12_trial * fb;
  const double delta_eps_p = g * std::sqrt(mean_square * fa * fa + deviator_square * fb * fb);
  // Plastic thickness strain -(d e11p + d e22p) = -2 ea_p = -g ca sa (incompressibility).
  const double plastic_thickness = -g * ca * sa;
  update.state.stress = {sa + sb, sa - sb, s12};
  update.state.eq_plastic_strain = eps_p + delta_eps_p;
  update.thickness_strain_increment =
      -nu / youngs_modulus * 2.0 * (sa - sa_before) + plastic_thickness;
  update.eq_plastic_strain_increment = delta_eps_p;
  update.plastic = true;
  return update;
}

}  // namespace hgmf::material
