#pragma once
// The energy account of an explicit run (Belytschko, Liu & Moran, chapter 6, energy balance): every
// work term is the work done ON the sheet by that force, accumulated as
// dW = f^n . v^n dt with v^n the mean of the two half-step velocities, which makes the
// discrete balance of the central-difference scheme exact up to round-off when the kinetic
// energy is taken at the half step:
//   kinetic - kinetic_0 = external + contact_normal + friction + damping - internal.
namespace hgmf::fe {

struct EnergyAccount {
  double kinetic_J = 0.0;         ///< 1/2 m v^2 at the last half step (with rotary terms)
  double internal_J = 0.0;        ///< work of the internal forces: strain energy + plastic work
  double external_J = 0.0;        ///< work of pressure loads and of nodal forces set from outside
  double contact_normal_J = 0.0;  ///< work of the tools' normal (penalty) forces
  double friction_J = 0.0;        ///< work of the tools' friction forces (<= 0 when sliding)
  double damping_J = 0.0;         ///< work of the mass-proportional damping forces (<= 0)

  /// The balance residual; zero for a closed account.
  [[nodiscard]] double residual_J() const noexcept {
    return kinetic_J + internal_J - external_J - contact_normal_J - friction_J - damping_J;
  }
  /// The quasi-static check: kinetic over internal energy (should stay below a few %).
  [[nodiscard]] double kinetic_to_internal() const noexcept {
    return internal_J > 0.0 ? kinetic_J / internal_J : 0.0;
  }
};

}  // namespace hgmf::fe
