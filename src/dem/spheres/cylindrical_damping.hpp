#pragma once
// Local damping in the round chamber's own components.  PFC's local damping acts on each
// degree of freedom of the global axes, F_d,i = -alpha |F_i| sign(v_i) for the three forces
// and the three moments (Itasca, PFC3D manual, "Theory and Background", local damping;
// Cundall 1987, "Distinct element models of rock and soil structure"): for alpha > 0 the
// result depends on the axes, so a sphere in a sector gets another damping force when the
// sector is turned about the chamber's axis, and a periodic sector's result depends a
// little on where its faces are.  Taking the components in the cylindrical frame at the
// sphere's azimuth (radial, axial, hoop), the same per-component law commutes with every
// turn about the axis: a turned sphere has the same components.  The moments and the spin
// take the same frame: a proper rotation turns an axial vector as it turns a polar one
// (meridian.hpp), so their cylindrical components are also what a turn keeps; a Cartesian
// form for them would break the symmetry again through the spin and friction.  On the axis
// (rho = 0) the frame is phi = 0's (meridian_point), the Cartesian one: values stay finite.
#include "core/vec3.hpp"
#include "dem/integrator.hpp"
#include "dem/spheres/meridian.hpp"

namespace hgmf::dem {

/// The components local damping acts on.
enum class LocalDampingFrame {
  cartesian,    ///< x, y, z (PFC's)
  cylindrical,  ///< radial, axial, hoop at the sphere's azimuth
};

/// A vector from its cylindrical components at an azimuth (the inverse of
/// cylindrical_components): radial e_rho + axial e_y + hoop e_phi.
[[nodiscard]] constexpr Vec3 from_cylindrical(const MeridianPoint& at,
                                              const CylindricalForce& c) noexcept {
  return {c.radial_N * at.cos_phi - c.hoop_N * at.sin_phi, c.axial_N,
          c.radial_N * at.sin_phi + c.hoop_N * at.cos_phi};
}

/// A force (or moment) plus its local damping force, component by component in the
/// cylindrical frame of `at` (velocity: the matching velocity or spin).
[[nodiscard]] inline Vec3 locally_damped_cylindrical(const double local_damping,
                                                     const MeridianPoint& at, const Vec3 force,
                                                     const Vec3 velocity) noexcept {
  const CylindricalForce f = cylindrical_components(at, force);
  const CylindricalForce v = cylindrical_components(at, velocity);
  return from_cylindrical(at, {locally_damped(local_damping, f.radial_N, v.radial_N),
                               locally_damped(local_damping, f.axial_N, v.axial_N),
                               locally_damped(local_damping, f.hoop_N, v.hoop_N)});
}

/// advance_particle with the local damping in `frame` (cartesian: advance_particle itself).
[[nodiscard]] inline ParticleMotionOf<Vec3, Vec3> advance_sphere(
    const IntegrationParamsOf<Vec3>& params, const LocalDampingFrame frame,
    const ParticleMotionOf<Vec3, Vec3>& now, const Vec3 force, const Vec3 torque,
    const double inv_mass, const double inv_inertia) noexcept {
  if (frame == LocalDampingFrame::cartesian || params.local_damping == 0.0) {
    return advance_particle(params, now, force, torque, inv_mass, inv_inertia);
  }
  const MeridianPoint at = meridian_point(now.position_m);
  IntegrationParamsOf<Vec3> undamped = params;
  undamped.local_damping = 0.0;
  return advance_particle(
      undamped, now,
      locally_damped_cylindrical(params.local_damping, at, force, now.velocity_m_per_s),
      locally_damped_cylindrical(params.local_damping, at, torque, now.spin_rad_per_s), inv_mass,
      inv_inertia);
}

}  // namespace hgmf::dem
