#pragma once
// Kinematics and internal forces of the 2-node axisymmetric shell element (in the spirit
// of ABAQUS SAX1, Theory Manual, axisymmetric shell elements), written as
// pure functions of value types.  See docs/fe.md for the derivation.
//
// Frame: r (radial) is x, z (axial) is y of Vec2.  An element runs from node a to node b
// along the meridian; t = (b - a) / L is its unit tangent at angle phi to the r axis and
// n = perp(t) = (-sin phi, cos phi) its unit normal (the "upper" face is on +n).  Each
// node carries a rotation theta of its director, positive anticlockwise in the r-z plane,
// so that for a flat plate theta = dw/dr.
//
// One integration point along the element (reduced integration, as SAX1): membrane
// (meridional and hoop), bending (meridional and hoop curvature) and transverse shear are
// all evaluated at the element mid-point.  Reduced integration of the 2-node
// shear-flexible element is what removes shear locking (Hughes, Taylor & Kanoknukulchai
// 1977; Belytschko, Liu & Moran, Nonlinear Finite Elements, chapter 9); with five strain
// measures for six nodal freedoms and one rigid mode (axial translation) it has no
// spurious zero-energy mode.
//
// The formulation is co-rotational: stresses are kept in the element's own
// (meridional, hoop) frame, which turns with the element, and strain increments are
// computed from the change of the element's geometry over a step, so that large rigid
// rotations produce no strain.  Membrane increments are logarithmic (ln of stretch
// ratios), exact for any step size.
#include <cmath>

#include "core/constants.hpp"
#include "core/vec2.hpp"

namespace hgmf::fe {

/// Geometry of one element in its current configuration.
struct ElementGeometry {
  double length_m = 0.0;      ///< chord length L [m]
  double mid_radius_m = 0.0;  ///< radius of the mid-point, r_m [m]
  double angle_rad = 0.0;     ///< angle phi of the tangent to the r axis [rad]
  Vec2 tangent{1.0, 0.0};     ///< unit tangent t (from node a to node b)
  Vec2 normal{0.0, 1.0};      ///< unit normal n = perp(t)
};

[[nodiscard]] inline ElementGeometry element_geometry(const Vec2 node_a_m,
                                                      const Vec2 node_b_m) noexcept {
  ElementGeometry geometry;
  const Vec2 chord = node_b_m - node_a_m;
  geometry.length_m = norm(chord);
  geometry.mid_radius_m = 0.5 * (node_a_m.x + node_b_m.x);
  geometry.angle_rad = std::atan2(chord.y, chord.x);
  geometry.tangent = chord / geometry.length_m;
  geometry.normal = perp(geometry.tangent);
  return geometry;
}

/// The angle turned from `before` to `after`, in (-pi, pi], without wrap-around jumps.
[[nodiscard]] inline double angle_change_rad(const double before_rad,
                                             const double after_rad) noexcept {
  double change = after_rad - before_rad;
  if (change > pi) change -= 2.0 * pi;
  if (change <= -pi) change += 2.0 * pi;
  return change;
}

/// Generalised strain increments of the mid-surface over one step.  The strain increment
/// at distance zeta from the mid-surface along the director is
///   d_e11(zeta) = membrane_meridional + zeta * curvature_meridional,
///   d_e22(zeta) = membrane_hoop       + zeta * curvature_hoop.
struct ShellStrainIncrement {
  double membrane_meridional = 0.0;         ///< ln(L1 / L0)
  double membrane_hoop = 0.0;               ///< ln(r1 / r0) of the mid-point
  double curvature_meridional_per_m = 0.0;  ///< -(d_theta_b - d_theta_a) / L
  double curvature_hoop_per_m = 0.0;        ///< -d_theta_mid cos(phi) / r
  double transverse_shear = 0.0;            ///< d_phi - d_theta_mid (engineering)
};

/// Strain increments between the geometry at the start (`before`) and the end (`after`)
/// of a step, given the nodal director rotations over the step.  Curvature denominators
/// use the mid-step geometry (second-order accurate in the step).
/// Derivation (flat-plate check): with theta = dw/dr, the fibre at zeta has
/// e_r = -zeta w'' and e_theta = -zeta w' / r, the classical Kirchhoff plate strains.
[[nodiscard]] inline ShellStrainIncrement shell_strain_increment(
    const ElementGeometry& before, const ElementGeometry& after,
    const double rotation_increment_a_rad, const double rotation_increment_b_rad) noexcept {
  ShellStrainIncrement increment;
  const double length_mid_m = 0.5 * (before.length_m + after.length_m);
  const double radius_mid_m = 0.5 * (before.mid_radius_m + after.mid_radius_m);
  const double angle_mid_rad =
      before.angle_rad + 0.5 * angle_change_rad(before.angle_rad, after.angle_rad);
  const double rotation_mid_rad = 0.5 * (rotation_increment_a_rad + rotation_increment_b_rad);
  increment.membrane_meridional = std::log(after.length_m / before.length_m);
  increment.membrane_hoop = std::log(after.mid_radius_m / before.mid_radius_m);
  increment.curvature_meridional_per_m =
      -(rotation_increment_b_rad - rotation_increment_a_rad) / length_mid_m;
  increment.curvature_hoop_per_m = -rotation_mid_rad * std::cos(angle_mid_rad) / radius_mid_m;
  increment.transverse_shear =
      angle_change_rad(before.angle_rad, after.angle_rad) - rotation_mid_rad;
  return increment;
}

/// Stress resultants per unit length of the mid-surface, in the element frame.
struct StressResultants {
  double membrane_meridional_N_per_m = 0.0;  ///< N_s = integral of sigma_11 over thickness
  double membrane_hoop_N_per_m = 0.0;        ///< N_theta
  double moment_meridional_N = 0.0;          ///< M_s = integral of sigma_11 zeta [N m / m]
  double moment_hoop_N = 0.0;                ///< M_theta [N m / m]
  double transverse_shear_N_per_m = 0.0;     ///< Q
};

/// Internal nodal forces of the whole ring (the full 2 pi circumference): the transpose of
/// the one-point strain-rate operator B applied to the resultants, times the ring area
/// A = 2 pi r L.  Forces in N, moments in N m.  Power: f_a.v_a + f_b.v_b + m_a w_a + m_b w_b
/// = A (N_s d_s + N_theta d_theta + M_s k_s + M_theta k_theta + Q g) for any nodal velocities.
struct ElementNodalForces {
  Vec2 force_a_N;
  Vec2 force_b_N;
  double moment_a_N_m = 0.0;
  double moment_b_N_m = 0.0;
};

[[nodiscard]] inline ElementNodalForces element_internal_forces(
    const ElementGeometry& geometry, const StressResultants& resultants) noexcept {
  const double area_m2 = 2.0 * pi * geometry.mid_radius_m * geometry.length_m;
  const double inverse_length = 1.0 / geometry.length_m;
  const double inverse_two_radius = 0.5 / geometry.mid_radius_m;
  const Vec2 membrane =
      geometry.tangent * (resultants.membrane_meridional_N_per_m * inverse_length) +
      geometry.normal * (resultants.transverse_shear_N_per_m * inverse_length);
  const Vec2 hoop{resultants.membrane_hoop_N_per_m * inverse_two_radius, 0.0};
  const double moment_common = -resultants.moment_hoop_N * geometry.tangent.x * inverse_two_radius -
                               0.5 * resultants.transverse_shear_N_per_m;
  const double moment_meridional = resultants.moment_meridional_N * inverse_length;
  ElementNodalForces forces;
  forces.force_a_N = (hoop - membrane) * area_m2;
  forces.force_b_N = (hoop + membrane) * area_m2;
  forces.moment_a_N_m = (moment_meridional + moment_common) * area_m2;
  forces.moment_b_N_m = (-moment_meridional + moment_common) * area_m2;
  return forces;
}

/// Weights that share a quantity distributed uniformly per unit area over the element's
/// ring among its two nodes: each node takes the ring area between itself and the element's
/// mid-point, 2 pi (L/2) (3 r_a + r_b) / 4 and 2 pi (L/2) (r_a + 3 r_b) / 4 [m^2].  Used for
/// lumped mass, rotary inertia and pressure loads.
///
/// Why not the row sums of the consistent matrix, 2 pi L (2 r_a + r_b) / 6: the one-point
/// internal forces transmit the membrane force across the element's mid-point, so a node's
/// load must be that of the area up to the mid-points for a uniform membrane state to be in
/// equilibrium.  At the axis the row sum gives the pole node pi L^2 / 3 instead of the
/// pi L^2 / 4 that the cut at L/2 carries, which makes the first element of a pressurised
/// dome a third steeper than the sphere (N_s = 2 p R / 3 instead of p R / 2); with the
/// tributary areas a uniformly stressed sphere is in exact discrete equilibrium.
struct NodeAreaShares {
  double node_a_m2 = 0.0;
  double node_b_m2 = 0.0;
};

[[nodiscard]] inline NodeAreaShares node_area_shares(const double radius_a_m,
                                                     const double radius_b_m,
                                                     const double length_m) noexcept {
  const double factor = pi * length_m / 4.0;
  return {factor * (3.0 * radius_a_m + radius_b_m), factor * (radius_a_m + 3.0 * radius_b_m)};
}

/// Upper bound of the highest natural frequency of one element with lumped mass [rad/s]:
/// the membrane bound 2 c / L of a bar chain (Belytschko et al., chapter 6) with the hoop
/// stiffness added, c^2 = E / (rho (1 - nu^2)): omega^2 = c^2 (4 / L^2 + 1 / r_o^2) with
/// r_o the element's outer node radius.  (The hoop term of a node at radius r is c^2 / r^2;
/// next to the axis the node at r = L carries it, the axis node is held radially.)  With
/// rotary inertia scaled as in `rotary_inertia_per_area_kg` the transverse shear and
/// rotational modes stay below it.
[[nodiscard]] inline double element_max_frequency_rad_per_s(
    const double length_m, const double outer_radius_m, const double plate_modulus_Pa,
    const double density_kg_per_m3) noexcept {
  const double wave_speed_squared = plate_modulus_Pa / density_kg_per_m3;
  return std::sqrt(wave_speed_squared *
                   (4.0 / (length_m * length_m) + 1.0 / (outer_radius_m * outer_radius_m)));
}

/// Rotary inertia per unit area [kg]: rho t^3 / 12 for a thick element, scaled up to
/// rho t L^2 / 12 when the element is longer than thick so that the rotational modes
/// (frequency^2 = 12 k G / (rho max(t, L)^2)) never set the time step (the scaled rotary
/// inertia of Hughes & Liu and of Belytschko-Lin-Tsay shells; it changes only dynamic
/// rotational inertia, which is negligible for thin shells).
[[nodiscard]] inline double rotary_inertia_per_area_kg(const double density_kg_per_m3,
                                                       const double thickness_m,
                                                       const double length_m) noexcept {
  const double lever_m = thickness_m > length_m ? thickness_m : length_m;
  return density_kg_per_m3 * thickness_m * lever_m * lever_m / 12.0;
}

}  // namespace hgmf::fe
