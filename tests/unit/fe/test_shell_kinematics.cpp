#include "fe/shell_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"

namespace hgmf::fe {
namespace {

// A rigid rotation of an element about a point, with the directors turning by the same
// angle, strains nothing (co-rotational frame) except the hoop terms, which see the change
// of radius; rotating about a point on the axis at the element's own radius keeps the
// mid-point radius, so every increment must vanish.
TEST(ShellKinematics, RigidRotationInTheMeridianPlaneGivesNoMeridionalStrain) {
  // Large angles too, across +-pi, where the tangent angle wraps around.
  for (const double angle : {0.3, 1.5, 2.8, -2.8}) {
    const Vec2 a{0.010, 0.0}, b{0.012, 0.0};
    const ElementGeometry before = element_geometry(a, b);
    const Vec2 centre{0.011, 0.0};
    const auto rotate = [&](const Vec2 p) {
      const Vec2 d = p - centre;
      return centre + Vec2{d.x * std::cos(angle) - d.y * std::sin(angle),
                           d.x * std::sin(angle) + d.y * std::cos(angle)};
    };
    const ElementGeometry after = element_geometry(rotate(a), rotate(b));
    const ShellStrainIncrement increment = shell_strain_increment(before, after, angle, angle);
    EXPECT_NEAR(increment.membrane_meridional, 0.0, 1e-14) << angle;
    EXPECT_NEAR(increment.membrane_hoop, 0.0, 1e-14) << angle;
    EXPECT_NEAR(increment.curvature_meridional_per_m, 0.0, 1e-12) << angle;
    EXPECT_NEAR(increment.transverse_shear, 0.0, 1e-14) << angle;
  }
}

TEST(ShellKinematics, StretchGivesLogarithmicStrains) {
  const ElementGeometry before = element_geometry({0.010, 0.0}, {0.012, 0.0});
  const ElementGeometry after = element_geometry({0.011, 0.0}, {0.0136, 0.0});
  const ShellStrainIncrement increment = shell_strain_increment(before, after, 0.0, 0.0);
  EXPECT_NEAR(increment.membrane_meridional, std::log(0.0026 / 0.002), 1e-14);
  EXPECT_NEAR(increment.membrane_hoop, std::log(0.0123 / 0.011), 1e-14);
}

TEST(ShellKinematics, PlateBendingCurvaturesAreKirchhoffs) {
  // theta = dw/dr: for w = c r^2 / 2, theta = c r, so k_s = -w'' = -c and
  // k_theta = -w' / r = -c (classical plate curvatures, equal for a paraboloid).
  const double c = 0.5;
  const Vec2 a{0.010, 0.0}, b{0.012, 0.0};
  const ElementGeometry geometry = element_geometry(a, b);
  const double small = 1e-6;  // a small increment of the same shape
  const ShellStrainIncrement increment =
      shell_strain_increment(geometry, geometry, small * c * a.x, small * c * b.x);
  EXPECT_NEAR(increment.curvature_meridional_per_m / small, -c, 1e-9);
  EXPECT_NEAR(increment.curvature_hoop_per_m / small, -c, 1e-9);
}

TEST(ShellKinematics, InternalForcesAreWorkConjugateToTheStrainRates) {
  // For arbitrary resultants and nodal velocities, f . v must equal
  // A (N_s d_s + N_t d_t + M_s k_s + M_t k_t + Q g) with the one-point rates.
  const Vec2 a{0.020, 0.001}, b{0.0215, 0.0017};
  const ElementGeometry geometry = element_geometry(a, b);
  StressResultants resultants;
  resultants.membrane_meridional_N_per_m = 3.0e5;
  resultants.membrane_hoop_N_per_m = -1.2e5;
  resultants.moment_meridional_N = 12.0;
  resultants.moment_hoop_N = -7.0;
  resultants.transverse_shear_N_per_m = 4.0e3;
  const ElementNodalForces forces = element_internal_forces(geometry, resultants);
  const Vec2 va{0.3, -0.2}, vb{-0.1, 0.5};
  const double wa = 2.0, wb = -3.0;
  const double dt = 1e-9;
  const ElementGeometry after = element_geometry(a + va * dt, b + vb * dt);
  const ShellStrainIncrement increment = shell_strain_increment(geometry, after, wa * dt, wb * dt);
  const double area = 2.0 * pi * geometry.mid_radius_m * geometry.length_m;
  const double stress_power =
      area *
      (resultants.membrane_meridional_N_per_m * increment.membrane_meridional +
       resultants.membrane_hoop_N_per_m * increment.membrane_hoop +
       resultants.moment_meridional_N * increment.curvature_meridional_per_m +
       resultants.moment_hoop_N * increment.curvature_hoop_per_m +
       resultants.transverse_shear_N_per_m * increment.transverse_shear) /
      dt;
  const double nodal_power = dot(forces.force_a_N, va) + dot(forces.force_b_N, vb) +
                             forces.moment_a_N_m * wa + forces.moment_b_N_m * wb;
  // The increments are exact finite differences, the forces their first-order linearisation:
  // they differ by the second-order stretch of the rotating chord, (dv.n)^2 dt / (2 L dv.t),
  // 3e-6 of the membrane term here.
  EXPECT_NEAR(nodal_power / stress_power, 1.0, 1e-5);
}

TEST(ShellKinematics, NodeAreaSharesSumToTheRingArea) {
  const NodeAreaShares shares = node_area_shares(0.0, 0.002, 0.002);
  EXPECT_NEAR(shares.node_a_m2 + shares.node_b_m2, 2.0 * pi * 0.001 * 0.002, 1e-18);
  // The axis node takes the disc up to the mid-point: pi (L/2)^2.
  EXPECT_NEAR(shares.node_a_m2, pi * 0.001 * 0.001, 1e-18);
}

TEST(ShellKinematics, AngleChangeDoesNotJumpAcrossPi) {
  EXPECT_NEAR(angle_change_rad(pi - 0.01, -pi + 0.01), 0.02, 1e-12);
  EXPECT_NEAR(angle_change_rad(-pi + 0.01, pi - 0.01), -0.02, 1e-12);
}

}  // namespace
}  // namespace hgmf::fe
