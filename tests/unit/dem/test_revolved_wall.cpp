// A wall of revolution answers a sphere's contact with its 2D profile's, in the sphere's
// meridian plane, turned to the sphere's azimuth (revolved_wall.hpp).  Checked against
// closed forms (a cylinder, a flat face) and against a brute-force search of the 3D surface
// (a cone), which does not use the meridian reduction at all.  A one-sided wall pushes a
// centre that has passed its profile back (r + depth), and is the two-sided wall elsewhere.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/spheres/revolved_wall.hpp"

namespace hgmf::dem {
namespace {

/// `profile` with its spheres on `side` (a one-sided wall).
Wall sided(Wall profile, const ProfileSide side) {
  profile.particle_side = side;
  return profile;
}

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

// The core of a periodic sector, rho = r_core walked upwards, its spheres on the right.  A
// centre pushed a depth d past the profile (rho = r_core - d): the two-sided wall measures
// the distance d and so gives the overlap r - d with the normal towards the profile line,
// outwards, which pushes the sphere on inwards (the limit of a two-sided wall, as of the 2D
// segment wall); the one-sided wall gives r + d, the normal into the core.
TEST(RevolvedWall, OneSidedWallPushesBackACentrePastItsProfile) {
  const double core = 2e-3;
  const Wall profile = polyline({{core, 0.0}, {core, 0.02}});
  const double r = 1.5e-4;
  const double phi = 0.2;
  const Vec3 e_rho{std::cos(phi), 0.0, std::sin(phi)};
  for (const double depth : {0.3 * r, 1.5 * r}) {
    SCOPED_TRACE(depth / r);
    const Vec3 centre = (core - depth) * e_rho + Vec3{0.0, 0.005, 0.0};
    const RevolvedWallContact two_sided = revolved_wall_contact(profile, 0, centre, r);
    EXPECT_NEAR(two_sided.overlap_m, r - depth, 1e-18);
    EXPECT_NEAR(dot(two_sided.normal, e_rho), 1.0, 1e-15);
    const RevolvedWallContact one_sided =
        revolved_wall_contact(sided(profile, ProfileSide::right), 0, centre, r);
    EXPECT_NEAR(one_sided.overlap_m, r + depth, 1e-18);
    EXPECT_NEAR(dot(one_sided.normal, e_rho), -1.0, 1e-15);
    EXPECT_NEAR(one_sided.normal.y, 0.0, 1e-15);
    EXPECT_EQ(one_sided.parameter, two_sided.parameter);
    EXPECT_TRUE(one_sided.owned);
    // Walked the other way the same spheres are on its left.
    const Wall downwards = polyline({{core, 0.02}, {core, 0.0}});
    EXPECT_NEAR(revolved_wall_contact(sided(downwards, ProfileSide::left), 0, centre, r).overlap_m,
                r + depth, 1e-18);
  }
  // Exactly on the profile: the overlap is r, the normal into the core.
  const RevolvedWallContact on_line =
      revolved_wall_contact(sided(profile, ProfileSide::right), 0, {core, 0.005, 0.0}, r);
  EXPECT_EQ(on_line.overlap_m, r);
  EXPECT_EQ(on_line.normal, (Vec3{-1.0, 0.0, 0.0}));
}

// In front of the profile, and beyond its end vertices (a centre that went round the top of
// the core, not through it), a one-sided wall is the two-sided one bit for bit: runs where no
// centre passes a profile keep their results.
TEST(RevolvedWall, OneSidedWallIsTheTwoSidedOneInFrontAndPastItsEnds) {
  // Up the core, then out and up along (1, 2): the spheres on the right, at rho > 2 mm and
  // below the second segment.
  const Wall profile = polyline({{2e-3, 0.0}, {2e-3, 0.01}, {3e-3, 0.012}});
  const double r = 1.5e-4;
  struct Probe {
    Vec2 point;
    std::size_t segment;
  };
  const Probe probes[] = {
      {{2.1e-3, 0.004}, 0},  {{2.0001e-3, 0.009}, 0}, {{2.3e-3, 5e-4}, 0},  // in front
      {{1.95e-3, -1e-4}, 0}, {{1.9e-3, 0.0101}, 0},  // inside the core, past its ends
      {{2.3e-3, 0.0105}, 1}, {{2.9e-3, 0.0115}, 1},  // in front
      {{3.1e-3, 0.0121}, 1}, {{2.1e-3, 0.004}, 1},    {{0.0, 0.003}, 1}};  // past its ends
  for (const Probe& probe : probes) {
    const Vec2 p = probe.point;
    SCOPED_TRACE(testing::Message() << p.x << ", " << p.y << ", segment " << probe.segment);
    const Vec3 centre{p.x * std::cos(0.3), p.y, p.x * std::sin(0.3)};
    const RevolvedWallContact two_sided = revolved_wall_contact(profile, probe.segment, centre, r);
    const RevolvedWallContact one_sided =
        revolved_wall_contact(sided(profile, ProfileSide::right), probe.segment, centre, r);
    EXPECT_EQ(one_sided.overlap_m, two_sided.overlap_m);
    EXPECT_EQ(one_sided.normal, two_sided.normal);
    EXPECT_EQ(one_sided.owned, two_sided.owned);
    EXPECT_EQ(one_sided.parameter, two_sided.parameter);
  }
}

// A profile that turns back by more than a right angle (a blade's edge: down the face x = 4
// mm, then up and out along (2, 1)), the spheres on its right (x < 4 mm, and below the
// second segment).  A centre below the blade, beyond the face's line but in front of the
// second segment, is on the spheres' side: the face takes it as a two-sided wall does.  One
// inside the blade is behind both and pushed back out through the face.
TEST(RevolvedWall, OneSidedWallKnowsTheSpheresSideOfABladesEdge) {
  const Wall blade = polyline({{4e-3, 2e-3}, {4e-3, 1e-3}, {6e-3, 2e-3}});
  const double r = 1.5e-4;
  const Vec3 under{4.3e-3, 1.1e-3, 0.0};
  EXPECT_EQ(revolved_wall_contact(sided(blade, ProfileSide::right), 0, under, r).overlap_m,
            revolved_wall_contact(blade, 0, under, r).overlap_m);
  const Vec3 inside{4.3e-3, 1.5e-3, 0.0};
  const RevolvedWallContact c =
      revolved_wall_contact(sided(blade, ProfileSide::right), 0, inside, r);
  EXPECT_NEAR(c.overlap_m, r + 0.3e-3, 1e-18);
  EXPECT_EQ(c.normal, (Vec3{1.0, 0.0, 0.0}));
}

// An arc, counter-clockwise: its left side is the circle's inside.  A punch nose (the
// spheres outside, on its right) with a centre inside the circle, a depth d from it: r + d,
// the normal towards the arc's centre; a fillet (the spheres inside, on its left) with a
// centre outside: r + d, the normal away from it.
TEST(RevolvedWall, OneSidedArcKnowsItsInsideFromItsOutside) {
  const Arc nose_arc{{3e-3, 0.0}, 2e-3, 0.5 * pi, pi};  // the left half of the circle
  const Wall nose = make_arc_wall(nose_arc, WallMaterial{});
  const double r = 1.5e-4;
  const double d = 1e-4;
  const Vec3 inside{3e-3 - (2e-3 - d), 0.0, 0.0};  // at the angle pi, a depth d inside
  const RevolvedWallContact pushed_out =
      revolved_wall_contact(sided(nose, ProfileSide::right), 0, inside, r);
  EXPECT_NEAR(pushed_out.overlap_m, r + d, 1e-18);
  EXPECT_NEAR(pushed_out.normal.x, 1.0, 1e-15);
  EXPECT_NEAR(revolved_wall_contact(nose, 0, inside, r).overlap_m, r - d, 1e-18);
  EXPECT_EQ(revolved_wall_contact(sided(nose, ProfileSide::left), 0, inside, r).overlap_m,
            revolved_wall_contact(nose, 0, inside, r).overlap_m);
  const Vec3 outside{3e-3 - (2e-3 + d), 0.0, 0.0};
  const RevolvedWallContact pushed_in =
      revolved_wall_contact(sided(nose, ProfileSide::left), 0, outside, r);
  EXPECT_NEAR(pushed_in.overlap_m, r + d, 1e-18);
  EXPECT_NEAR(pushed_in.normal.x, -1.0, 1e-15);
  EXPECT_EQ(revolved_wall_contact(sided(nose, ProfileSide::right), 0, outside, r).overlap_m,
            revolved_wall_contact(nose, 0, outside, r).overlap_m);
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
  EXPECT_EQ(wall.profile.particle_side, ProfileSide::both);
  EXPECT_EQ(
      make_revolved_wall(make_arc_wall(nose, WallMaterial{}), test_material(), ProfileSide::right)
          .profile.particle_side,
      ProfileSide::right);
}

}  // namespace
}  // namespace hgmf::dem
