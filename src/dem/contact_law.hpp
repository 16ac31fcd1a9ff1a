#pragma once
// Contact laws as pure functions of value structs (style R1).  One law serves every
// contact kind: particle-particle and particle-wall differ only in how the kinematics are
// measured (style R3).  The law is chosen once, outside the contact loop (ContactModel
// below, resolved around the whole loop; style R4).
//
// Sign convention: the normal n points from body i towards body j (or the wall).  The
// relative velocity is that of i's contact point with respect to j's.
//
// One text of each law serves the 2D slice and the 3D sphere engine: the laws are templates
// on the vector type (Vec2 or Vec3), and the 2D names (ContactKinematics, ContactResult,
// CappedShear) are aliases of the Vec2 forms.  The units differ with the dimension, not the
// arithmetic:
//  - Vec2 (disks, the slice): forces per metre of depth [N/m], stiffnesses [N/m^2],
//    the effective mass per metre of depth [kg/m].
//  - Vec3 (spheres): forces [N], stiffnesses [N/m], the effective mass [kg].  The field
//    names below carry the 2D units; read N for N/m and N/m for N/m^2 with Vec3
//    (SphereContactKinematics, SphereContactResult).
#include <algorithm>
#include <cmath>
#include <variant>

#include "core/vec2.hpp"
#include "core/vec3.hpp"
#include "dem/damping.hpp"

namespace hgmf::dem {

/// What a contact law needs to know about one contact at one time step.  Vec: Vec2 or Vec3
/// (units above).
template <class Vec>
struct ContactKinematicsOf {
  double overlap_m = 0.0;               ///< [m], > 0 while touching
  Vec normal{};                         ///< unit vector from i towards j
  double approach_speed_m_per_s = 0.0;  ///< [m/s] (v_i - v_j) . n at the contact, > 0 closing
  Vec tangential_velocity_m_per_s{};    ///< [m/s] tangential part of v_i - v_j at the contact
  /// sqrt of the effective mass m_i m_j / (m_i + m_j) (m_i against a wall) [sqrt(kg/m)]:
  /// the dashpots need only its root, c = 2 zeta sqrt(k) sqrt(m), and it is fixed per pair,
  /// so the neighbour list keeps it per entry.
  double sqrt_effective_mass = 0.0;
  /// [N/m] stored shear spring force on i, already turned into the current tangent line
  /// (contact_history.hpp does that turn, before the law is called).
  Vec shear_force_N_per_m{};
  double time_step_s = 0.0;  ///< [s]
};

template <class Vec>
struct ContactResultOf {
  Vec force_on_i_N_per_m{};           ///< [N/m] total force on i (j gets the opposite)
  Vec shear_force_N_per_m{};          ///< [N/m] new stored shear spring force on i
  double normal_force_N_per_m = 0.0;  ///< [N/m] compressive normal force, >= 0
  bool sliding = false;               ///< the Coulomb limit was reached this step
};

using ContactKinematics = ContactKinematicsOf<Vec2>;        ///< disks: N/m, N/m^2, kg/m
using ContactResult = ContactResultOf<Vec2>;                ///< disks: N/m
using SphereContactKinematics = ContactKinematicsOf<Vec3>;  ///< spheres: N, N/m, kg
using SphereContactResult = ContactResultOf<Vec3>;          ///< spheres: N

/// Parameters of the PFC linear model for one contact (already mixed from the two bodies).
/// The stiffnesses are [N/m^2] for disks and [N/m] for spheres (the top of this file).
struct LinearContactParams {
  double normal_stiffness_N_per_m2 = 0.0;  ///< contact kn (series value)
  double shear_stiffness_N_per_m2 = 0.0;   ///< contact ks (series value)
  double friction = 0.0;                   ///< mu
  double normal_damping_ratio = 0.0;
  double shear_damping_ratio = 0.0;
  bool dashpot_tension_cutoff = true;
};

/// Applies the Coulomb cap |Fs| <= mu Fn to a trial shear force; shared by both laws.
template <class Vec>
struct CappedShearOf {
  Vec force_N_per_m;
  bool sliding;
};
using CappedShear = CappedShearOf<Vec2>;
template <class Vec>
[[nodiscard]] inline CappedShearOf<Vec> coulomb_cap(const Vec trial_shear_N_per_m,
                                                    const double limit_N_per_m) noexcept {
  const double magnitude2 = norm2(trial_shear_N_per_m);
  if (magnitude2 <= limit_N_per_m * limit_N_per_m) return {trial_shear_N_per_m, false};
  const double scale = magnitude2 > 0.0 ? limit_N_per_m / std::sqrt(magnitude2) : 0.0;
  return {trial_shear_N_per_m * scale, true};
}

/// The linear law's parameters with the dashpot factors 2 zeta sqrt(k) worked out once per
/// material pair (the contact loop then needs no square root for them).
struct PreparedLinearContact {
  double normal_stiffness_N_per_m2 = 0.0;
  double shear_stiffness_N_per_m2 = 0.0;
  double friction = 0.0;
  double normal_dashpot_factor = 0.0;  ///< 2 zeta_n sqrt(kn): c_n = factor sqrt(m_eff)
  double shear_dashpot_factor = 0.0;   ///< 2 zeta_s sqrt(ks)
  bool dashpot_tension_cutoff = true;
};

[[nodiscard]] inline PreparedLinearContact prepare_linear_contact(
    const LinearContactParams& params) noexcept {
  return {params.normal_stiffness_N_per_m2,
          params.shear_stiffness_N_per_m2,
          params.friction,
          2.0 * params.normal_damping_ratio * std::sqrt(params.normal_stiffness_N_per_m2),
          2.0 * params.shear_damping_ratio * std::sqrt(params.shear_stiffness_N_per_m2),
          params.dashpot_tension_cutoff};
}

/// PFC linear contact model (Cundall & Strack 1979; Itasca PFC "linear model"):
///   Fn = kn delta (never tensile) + normal dashpot c_n v_n,  c_n = 2 zeta_n sqrt(m_eff kn),
///   Fs <- Fs - ks (v_t dt)   (incremental shear spring),  |Fs| <= mu kn delta (sliding),
///   shear dashpot -c_s v_t only while not sliding (PFC dashpot mode).
template <class Vec>
[[nodiscard]] inline ContactResultOf<Vec> linear_pfc_contact(
    const PreparedLinearContact& params, const ContactKinematicsOf<Vec>& state) noexcept {
  const double spring_normal = params.normal_stiffness_N_per_m2 * state.overlap_m;
  double normal = spring_normal;
  if (params.normal_dashpot_factor > 0.0) {
    normal +=
        params.normal_dashpot_factor * state.sqrt_effective_mass * state.approach_speed_m_per_s;
    if (params.dashpot_tension_cutoff) normal = std::max(normal, 0.0);
  }
  const Vec trial = state.shear_force_N_per_m - params.shear_stiffness_N_per_m2 *
                                                    state.time_step_s *
                                                    state.tangential_velocity_m_per_s;
  const CappedShearOf<Vec> shear = coulomb_cap(trial, params.friction * spring_normal);
  Vec shear_total = shear.force_N_per_m;
  if (params.shear_dashpot_factor > 0.0 && !shear.sliding) {
    shear_total -= (params.shear_dashpot_factor * state.sqrt_effective_mass) *
                   state.tangential_velocity_m_per_s;
  }
  return {shear_total - normal * state.normal, shear.force_N_per_m, std::max(normal, 0.0),
          shear.sliding};
}

/// The same law from the plain parameters (tests, one-off uses).
template <class Vec>
[[nodiscard]] inline ContactResultOf<Vec> linear_pfc_contact(
    const LinearContactParams& params, const ContactKinematicsOf<Vec>& state) noexcept {
  return linear_pfc_contact(prepare_linear_contact(params), state);
}

/// Parameters of the Hertz-Mindlin option for one contact.  The formulas are the sphere's
/// (Hertz 1882; Johnson, Contact Mechanics, 1985, ch. 4).  Spheres (Vec3): they hold as
/// written, the force in [N].  Disks (Vec2), the 2D convention of PFC2D: a disk is treated
/// as a sphere for the contact formulas and the force is read per metre of depth [N/m] (a
/// disk of unit thickness).
struct HertzMindlinParams {
  double effective_modulus_Pa = 0.0;        ///< E* (material.hpp)
  double effective_shear_modulus_Pa = 0.0;  ///< G* (material.hpp)
  double effective_radius_m = 0.0;          ///< R* = R_i R_j / (R_i + R_j); R_i against a wall
  double friction = 0.0;
  double normal_damping_ratio = 0.0;
  double shear_damping_ratio = 0.0;
  bool dashpot_tension_cutoff = true;
};

/// Hertz normal force Fn = 4/3 E* sqrt(R*) delta^1.5 with the Mindlin no-slip tangential
/// stiffness kt = 8 G* sqrt(R* delta) used incrementally (Mindlin 1949; Di Renzo & Di Maio
/// 2004), Coulomb capped; dashpots from the tangent stiffnesses dFn/d delta = 2 E* sqrt(R* delta).
template <class Vec>
[[nodiscard]] inline ContactResultOf<Vec> hertz_mindlin_contact(
    const HertzMindlinParams& params, const ContactKinematicsOf<Vec>& state) noexcept {
  const double contact_half_width = std::sqrt(params.effective_radius_m * state.overlap_m);
  const double spring_normal =
      4.0 / 3.0 * params.effective_modulus_Pa * contact_half_width * state.overlap_m;
  const double normal_tangent_stiffness = 2.0 * params.effective_modulus_Pa * contact_half_width;
  const double shear_stiffness = 8.0 * params.effective_shear_modulus_Pa * contact_half_width;
  double normal = spring_normal;
  if (params.normal_damping_ratio > 0.0) {
    normal += 2.0 * params.normal_damping_ratio * std::sqrt(normal_tangent_stiffness) *
              state.sqrt_effective_mass * state.approach_speed_m_per_s;
    if (params.dashpot_tension_cutoff) normal = std::max(normal, 0.0);
  }
  const Vec trial = state.shear_force_N_per_m -
                    shear_stiffness * state.time_step_s * state.tangential_velocity_m_per_s;
  const CappedShearOf<Vec> shear = coulomb_cap(trial, params.friction * spring_normal);
  Vec shear_total = shear.force_N_per_m;
  if (params.shear_damping_ratio > 0.0 && !shear.sliding) {
    shear_total -= (2.0 * params.shear_damping_ratio * std::sqrt(shear_stiffness) *
                    state.sqrt_effective_mass) *
                   state.tangential_velocity_m_per_s;
  }
  return {shear_total - normal * state.normal, shear.force_N_per_m, std::max(normal, 0.0),
          shear.sliding};
}

/// Model choice, made once per run.  The stiffness, friction and elastic constants come from
/// the materials; damping from DampingParams.
struct LinearModel {};
struct HertzMindlinModel {};
using ContactModel = std::variant<LinearModel, HertzMindlinModel>;

}  // namespace hgmf::dem
