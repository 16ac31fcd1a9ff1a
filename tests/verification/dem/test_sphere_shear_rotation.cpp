// The shear spring of a sphere contact turns with the contact frame (Luding 2008, eq. 17;
// contact_history.hpp).  Two touching spheres, their shear spring first loaded by a
// prescribed tangential sliding, are then turned as one rigid body about their common
// centre: positions R(t) x_0, velocities W x x, both spins W.  In a rigid motion the contact
// point's relative velocity is zero, v_i - v_j + (a_i w_i + a_j w_j) x n = W x (x_i - x_j + d n)
// = 0 (a_i + a_j = d, the distance of the centres), so the spring gets no increment: it must
// keep its magnitude, stay in the tangent plane and, when W is normal to the line of centres
// (a pure tilt of the normal), turn by R(t) itself.  The state is prescribed before every
// step (SphereSystem::edit_spheres), which rebuilds the lists each step: the spring is
// carried across a thousand rebuilds too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/constants.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

constexpr double radius = 1.5e-4;
constexpr double overlap = 1e-6;  // Fn = 5e4 N/m x 1e-6 m = 0.05 N, Coulomb cap 0.025 N

/// Rodrigues' rotation of v by `angle` about the unit `axis`.
Vec3 rotate(const Vec3 v, const Vec3 axis, const double angle) {
  return std::cos(angle) * v + std::sin(angle) * cross(axis, v) +
         (1.0 - std::cos(angle)) * dot(axis, v) * axis;
}

struct Turned {
  Vec3 shear_before_N;
  Vec3 shear_after_N;
  Vec3 normal_after;
};

Turned load_then_turn(const Vec3 axis, const double total_angle) {
  SphereSettings settings = sphere_testing::quiet_settings();
  SphereSystem system(settings);
  SphereMaterial material = sphere_testing::sphere_material();
  material.friction = 0.5;
  const MaterialIndex m = system.add_material(material);
  const double half = radius - 0.5 * overlap;
  const Vec3 x0{-half, 0.0, 0.0};
  system.add_sphere(x0, radius, m);
  system.add_sphere(-x0, radius, m);
  const double dt = system.recommended_time_step_s(0.2);
  system.set_time_step(dt);
  const auto prescribe = [&](const Vec3 position_0, const Vec3 velocity_0, const Vec3 velocity_1,
                             const Vec3 spin) {
    SphereStore& s = system.edit_spheres();  // by id: a rebuild may reorder the spheres
    const std::uint32_t a = s.index_of_id[0];
    const std::uint32_t b = s.index_of_id[1];
    s.position_m[a] = position_0;
    s.position_m[b] = -position_0;
    s.velocity_m_per_s[a] = velocity_0;
    s.velocity_m_per_s[b] = velocity_1;
    s.angular_velocity_rad_per_s[a] = spin;
    s.angular_velocity_rad_per_s[b] = spin;
  };
  // The spring's force on sphere 0 (the list keeps it on the entry's owner).
  const auto shear_on_0 = [&] {
    const SpherePairList& pairs = system.pair_contacts();
    const Vec3 on_owner = pairs.shear_N.at(0);
    return pairs.owner.at(0) == system.spheres().index_of_id[0] ? on_owner : -on_owner;
  };
  // Load: sphere 1 slides along z past sphere 0 by 5e-7 m in 100 steps (spring 2e4 N/m x
  // 5e-7 m = 0.01 N, below the cap).
  const double slide_speed = 5e-7 / (100 * dt);
  for (int s = 0; s < 100; ++s) {
    prescribe(x0, {}, {0.0, 0.0, slide_speed}, {});
    system.step();
  }
  const Vec3 before = shear_on_0();
  // Turn: a rigid rotation by total_angle in 1000 steps.
  const int n_steps = 1000;
  const double rate = total_angle / (n_steps * dt);
  const Vec3 spin = rate * axis;
  for (int s = 1; s <= n_steps; ++s) {
    const Vec3 position_0 = rotate(x0, axis, rate * s * dt);
    prescribe(position_0, cross(spin, position_0), cross(spin, -position_0), spin);
    system.step();
  }
  const Vec3 last_0 = rotate(x0, axis, total_angle);
  return {before, shear_on_0(), -last_0 / norm(last_0)};
}

TEST(SphereShearRotation, SpringTurnsWithATiltedContact) {
  // W normal to the line of centres (x): the normal tilts, no twist about it.
  const Vec3 axis = Vec3{0.0, 3.0, 4.0} / 5.0;
  const Turned turned = load_then_turn(axis, 0.5 * pi);
  const double magnitude = norm(turned.shear_before_N);
  ASSERT_NEAR(magnitude, 0.01, 1e-4);  // loaded as planned (2e4 N/m x 5e-7 m)
  // Each step rescales exactly to the old length: only rounding accumulates (1000 steps of
  // a few ulp each): 1e-12 relative is a generous bound.  It stays in the tangent plane.
  EXPECT_NEAR(norm(turned.shear_after_N), magnitude, 1e-12 * magnitude);
  EXPECT_NEAR(dot(turned.shear_after_N, turned.normal_after), 0.0, 1e-12 * magnitude);
  // Its direction follows R(t): projecting onto the new tangent plane turns the part of the
  // spring along the tilt by the tilt angle e times cos(e), so each step's direction errs by
  // at most e^2 / 2 and N steps by theta^2 / (2N) = (pi/2)^2 / 2000 = 1.2e-3 rad.
  const Vec3 expected = rotate(turned.shear_before_N, axis, 0.5 * pi);
  EXPECT_LT(norm(turned.shear_after_N - expected), 1.3e-3 * magnitude);
}

TEST(SphereShearRotation, SpringKeepsItsMagnitudeUnderAnyRigidRotation) {
  // A general axis: part tilt of the normal, part spin about it (the twist, which the
  // rotation rule leaves out, contact_history.hpp; it turns the spring's direction within
  // the tangent plane, never its magnitude).
  const Vec3 axis = Vec3{2.0, 1.0, 2.0} / 3.0;
  const Turned turned = load_then_turn(axis, 0.5 * pi);
  const double magnitude = norm(turned.shear_before_N);
  EXPECT_NEAR(norm(turned.shear_after_N), magnitude, 1e-12 * magnitude);
  EXPECT_NEAR(dot(turned.shear_after_N, turned.normal_after), 0.0, 1e-12 * magnitude);
}

}  // namespace
}  // namespace hgmf::dem
