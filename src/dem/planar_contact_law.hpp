#pragma once
// The contact laws of contact_law.hpp for a contact in the plane of a 2D slice, with every
// tangential quantity a component along the contact's tangent t = perp(n).  In 2D the
// tangent plane is a line, so the shear spring, the tangential velocity and the Coulomb cap
// are scalars: |Fs| <= mu Fn needs no square root, and the force on i is
//   F = Fs t - Fn n,  whose moment cross(n, F) is Fs.
// The formulas are those of linear_pfc_contact and hertz_mindlin_contact term by term (the
// tests check the two forms against each other).  They are templates over the number type
// (double, or SimdDouble for several contacts at once, simd.hpp) with no branch on the data:
// the sliding test and the tension cut-off are selects.
#include "dem/contact_law.hpp"
#include "dem/simd.hpp"

namespace hgmf::dem {

/// One in-plane contact at one time step (see ContactKinematics for the meaning).
template <class Real>
struct PlanarContactKinematics {
  Real overlap_m{};
  Real approach_speed_m_per_s{};    ///< (v_i - v_j) . n at the contact
  Real tangential_speed_m_per_s{};  ///< (v_i - v_j) . t at the contact
  Real sqrt_effective_mass{};
  Real shear_force_N_per_m{};  ///< stored shear spring force on i along t
  double time_step_s = 0.0;
};

template <class Real>
struct PlanarContactResult {
  Real normal_N_per_m{};        ///< Fn along -n on i, dashpot included (pulls only if allowed)
  Real shear_total_N_per_m{};   ///< Fs along t on i, spring + dashpot
  Real shear_spring_N_per_m{};  ///< new stored shear spring force on i along t
};

/// The incremental shear spring with its Coulomb cap and the shear dashpot, which acts only
/// while the contact sticks (PFC): shared by both laws.
template <class Real>
[[nodiscard]] inline PlanarContactResult<Real> planar_shear(const Real& normal,
                                                            const Real& trial_shear,
                                                            const Real& limit,
                                                            const Real& shear_dashpot) noexcept {
  const Real spring = min_of(max_of(trial_shear, Real(-limit)), limit);
  const Real dashpot = select(abs_of(trial_shear) > limit, Real(0.0), shear_dashpot);
  return {normal, spring - dashpot, spring};
}

/// PFC linear model in the plane: linear_pfc_contact with scalar tangential components.
template <class Real>
[[nodiscard]] inline PlanarContactResult<Real> linear_pfc_contact_planar(
    const PreparedLinearContact& params, const PlanarContactKinematics<Real>& state) noexcept {
  const Real spring_normal = params.normal_stiffness_N_per_m2 * state.overlap_m;
  Real normal = spring_normal + params.normal_dashpot_factor * state.sqrt_effective_mass *
                                    state.approach_speed_m_per_s;
  if (params.dashpot_tension_cutoff) normal = max_of(normal, Real(0.0));
  const Real trial = state.shear_force_N_per_m - params.shear_stiffness_N_per_m2 *
                                                     state.time_step_s *
                                                     state.tangential_speed_m_per_s;
  return planar_shear(normal, trial, Real(params.friction * spring_normal),
                      Real(params.shear_dashpot_factor * state.sqrt_effective_mass *
                           state.tangential_speed_m_per_s));
}

/// Hertz-Mindlin in the plane: hertz_mindlin_contact with scalar tangential components.
/// params.effective_radius_m is ignored; the radius comes per contact.
template <class Real>
[[nodiscard]] inline PlanarContactResult<Real> hertz_mindlin_contact_planar(
    const HertzMindlinParams& params, const Real& effective_radius_m,
    const PlanarContactKinematics<Real>& state) noexcept {
  const Real contact_half_width = sqrt_of(Real(effective_radius_m * state.overlap_m));
  const Real spring_normal =
      4.0 / 3.0 * params.effective_modulus_Pa * contact_half_width * state.overlap_m;
  const Real normal_tangent_stiffness = 2.0 * params.effective_modulus_Pa * contact_half_width;
  const Real shear_stiffness = 8.0 * params.effective_shear_modulus_Pa * contact_half_width;
  Real normal = spring_normal + 2.0 * params.normal_damping_ratio *
                                    sqrt_of(normal_tangent_stiffness) * state.sqrt_effective_mass *
                                    state.approach_speed_m_per_s;
  if (params.dashpot_tension_cutoff) normal = max_of(normal, Real(0.0));
  const Real trial = state.shear_force_N_per_m -
                     shear_stiffness * state.time_step_s * state.tangential_speed_m_per_s;
  return planar_shear(normal, trial, Real(params.friction * spring_normal),
                      Real(2.0 * params.shear_damping_ratio * sqrt_of(shear_stiffness) *
                           state.sqrt_effective_mass * state.tangential_speed_m_per_s));
}

}  // namespace hgmf::dem
