// A wall of revolution answers a sphere's contact with its 2D profile's, in the sphere's
// meridian plane, turned to the sphere's azimuth (revolved_wall.hpp).  Checked against
// closed forms (a cylinder, a flat face) and against a brute-force search of the 3D surface
// (a cone), which does not use the meridian reduction at all.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/spheres/revolved_wall.hpp"

namespace hgmf::dem {
namespace {

SphereWallMaterial test_material() { return {1e5, 4e4, 0.3, 7e10, 0.25}; }

Wall polyline(std::initializer_list<Vec2> vertices) {
  const std::vector<Vec2> v(vertices);
  return make_polyline_wall(v, WallMaterial{});
}

bool finite(const Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

TEST(RevolvedWall, CylinderPushesAlongTheSpheresRadius) {
  // The chamber: rho = R, 0 <= y <= H.  A sphere of radius r at (rho, phi, y) overlaps it by
  // r - (R - rho), along e_rho = (cos phi, 0, sin phi).
  const double R = 0.01;
  const Wall chamber = polyline({{R, 0.0}, {R, 0.02}});
  const double r = 1.5e-4;
  const double rho = R - 1.2e-4;
  const double phi = 0.7;
  const Vec3 centre{rho * std::cos(phi), 0.005, rho * std::sin(phi)};
  const RevolvedWallContact c = revolved_wall_contact(chamber, 0, centre, r);
  EXPECT_NEAR(c.overlap_m, r - (R - rho), 1e-18);
  EXPECT_NEAR(c.normal.x, std::cos(phi), 1e-15);
  EXPECT_NEAR(c.normal.y, 0.0, 1e-15);
  EXPECT_NEAR(c.normal.z, std::sin(phi), 1e-15);
  EXPECT_NEAR(c.parameter, 0.25, 1e-12);
  EXPECT_TRUE(c.owned);
}

TEST(RevolvedWall, ConeDistanceIsTheSurfacesOwn) {
  // A cone from (rho, y) = (0.002, 0) to (0.01, 0.006): the distance from a point to the
  // surface of revolution found by searching the surface itself (azimuth and generator
  // parameter, refined around the best sample down to 1e-14 m) must be the meridian
  // distance, and the direction to the point found the normal.
  const Vec2 a{0.002, 0.0};
  const Vec2 b{0.01, 0.006};
  const Wall cone = polyline({a, b});
  const double r = 1e-3;
  const Vec3 centre{0.004, 0.0035, 0.0031};
  const RevolvedWallContact c = revolved_wall_contact(cone, 0, centre, r);
  double best = std::numeric_limits<double>::max();
  Vec3 best_point{};
  double t0 = 0.5;
  double psi0 = pi;
  double span_t = 0.5;
  double span_psi = pi;
  for (int level = 0; level < 18; ++level) {
    const double t_centre = t0;
    const double psi_centre = psi0;
    for (int i = -20; i <= 20; ++i) {
      for (int j = -20; j <= 20; ++j) {
        const double t = std::clamp(t_centre + span_t * i / 20.0, 0.0, 1.0);
        const double psi = psi_centre + span_psi * j / 20.0;
        const double rho = a.x + t * (b.x - a.x);
        const Vec3 q{rho * std::cos(psi), a.y + t * (b.y - a.y), rho * std::sin(psi)};
        const double d = norm(q - centre);
        if (d < best) {
          best = d;
          best_point = q;
          t0 = t;
          psi0 = psi;
        }
      }
    }
    span_t /= 4.0;
    span_psi /= 4.0;
  }
  EXPECT_NEAR(r - c.overlap_m, best, 1e-12);
  const Vec3 towards = (best_point - centre) / best;
  EXPECT_NEAR(c.normal.x, towards.x, 1e-8);
  EXPECT_NEAR(c.normal.y, towards.y, 1e-8);
  EXPECT_NEAR(c.normal.z, towards.z, 1e-8);
}

TEST(RevolvedWall, OnTheAxisNothingIsNaN) {
  // A flat bottom crossing the axis: a sphere on the axis is pushed straight up.
  const Wall bottom = polyline({{0.0, 0.0}, {0.01, 0.0}});
  const RevolvedWallContact on_floor = revolved_wall_contact(bottom, 0, {0.0, 1e-4, 0.0}, 1.5e-4);
  EXPECT_NEAR(on_floor.overlap_m, 0.5e-4, 1e-18);
  EXPECT_EQ(on_floor.normal, (Vec3{0.0, -1.0, 0.0}));
  // A profile away from the axis (a ring) seen from a centre on it: finite (phi = 0 taken).
  const Wall ring = polyline({{1e-4, 0.0}, {1e-4, 1e-3}});
  const RevolvedWallContact c = revolved_wall_contact(ring, 0, {0.0, 5e-4, 0.0}, 1.5e-4);
  EXPECT_TRUE(finite(c.normal));
  EXPECT_TRUE(finite(c.wall_velocity_m_per_s));
  EXPECT_TRUE(std::isfinite(c.overlap_m));
  EXPECT_NEAR(c.overlap_m, 0.5e-4, 1e-18);
}

TEST(RevolvedWall, WallVelocityIsTurnedToTheAzimuth) {
  // An external polyline's vertex velocities (v_rho, v_y), interpolated along the segment,
  // then turned: (v_rho cos phi, v_y, v_rho sin phi).
  Wall sheet = polyline({{0.0, 0.0}, {0.01, 0.0}});
  sheet.drive = WallDrive::external;
  sheet.vertex_velocity_m_per_s = {{0.0, -0.1}, {0.02, -0.3}};
  const double phi = 0.4;
  const double rho = 0.0075;  // t = 0.75
  const RevolvedWallContact c =
      revolved_wall_contact(sheet, 0, {rho * std::cos(phi), 1e-4, rho * std::sin(phi)}, 1.5e-4);
  EXPECT_NEAR(c.parameter, 0.75, 1e-12);
  EXPECT_NEAR(c.wall_velocity_m_per_s.x, 0.015 * std::cos(phi), 1e-15);
  EXPECT_NEAR(c.wall_velocity_m_per_s.y, -0.25, 1e-15);
  EXPECT_NEAR(c.wall_velocity_m_per_s.z, 0.015 * std::sin(phi), 1e-15);
}

TEST(RevolvedWall, ConvexVertexCountsOnce) {
  // The punch's corner: a contact at the shared vertex of two segments belongs to one.
  const Wall punch = polyline({{0.0, 0.01}, {0.004, 0.01}, {0.004, 0.02}});
  const Vec3 beyond_corner{0.0041, 0.0099, 0.0};  // below and outside the corner
  const RevolvedWallContact first = revolved_wall_contact(punch, 0, beyond_corner, 1.5e-4);
  const RevolvedWallContact second = revolved_wall_contact(punch, 1, beyond_corner, 1.5e-4);
  EXPECT_GT(first.overlap_m, 0.0);
  EXPECT_EQ(first.owned + second.owned, 1);
}

TEST(RevolvedWall, RefusesWhatIsNotASurfaceOfRevolution) {
  EXPECT_THROW((void)make_revolved_wall(polyline({{-1e-3, 0.0}, {0.01, 0.0}}), test_material()),
               InputError);
  Wall moving = polyline({{0.0, 0.0}, {0.01, 0.0}});
  moving.drive = WallDrive::velocity;
  moving.velocity_m_per_s = {0.1, 0.0};
  EXPECT_THROW((void)make_revolved_wall(moving, test_material()), InputError);
  moving.velocity_m_per_s = {0.0, -0.1};
  EXPECT_NO_THROW((void)make_revolved_wall(moving, test_material()));
  Wall servo = polyline({{0.0, 0.0}, {0.01, 0.0}});
  servo.drive = WallDrive::servo;
  EXPECT_THROW((void)make_revolved_wall(servo, test_material()), InputError);
  // An arc through the far side of the axis; and one that stays right of it.
  const Arc crossing{{1e-3, 0.0}, 2e-3, 0.5 * pi, pi};
  EXPECT_THROW((void)make_revolved_wall(make_arc_wall(crossing, WallMaterial{}), test_material()),
               InputError);
  const Arc nose{{3e-3, 0.0}, 2e-3, 0.5 * pi, pi};
  const RevolvedWall wall =
      make_revolved_wall(make_arc_wall(nose, WallMaterial{}), test_material());
  EXPECT_EQ(wall.vertex_force.size(), 2U);
  EXPECT_EQ(wall.segment_force.size(), 1U);
}

}  // namespace
}  // namespace hgmf::dem
