// Zone names of the part (coupling/fracture_zone.hpp) for points of the default tooling:
// die face from r = 44.83 mm, fillet down to (40, -3.71) mm, cone at 15 degrees below.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/fracture_zone.hpp"
#include "support/fe_defaults.hpp"

using namespace hgmf;
using namespace hgmf::coupling;

namespace {
const ZoneGeometry geometry = zone_geometry(hgmf::testing::tooling());
const double degree = std::acos(-1.0) / 180.0;
}  // namespace

TEST(FractureZone, Names) {
  EXPECT_EQ(zone_name(PartZone::bottom), "bottom");
  EXPECT_EQ(zone_name(PartZone::bottom_fillet), "bottom-fillet");
  EXPECT_EQ(zone_name(PartZone::cone), "cone");
  EXPECT_EQ(zone_name(PartZone::die_fillet), "die-fillet");
  EXPECT_EQ(zone_name(PartZone::flange), "flange");
}

TEST(FractureZone, GeometryOfTheDefaultTooling) {
  EXPECT_NEAR(geometry.face_start_radius_m, 0.04483, 1e-5);
  EXPECT_NEAR(geometry.fillet_cone_tangent_point_m.x, 0.040, 1e-9);
  EXPECT_NEAR(geometry.fillet_cone_tangent_point_m.y, -0.00371, 1e-5);
}

TEST(FractureZone, FlangeOnTheDieFace) {
  EXPECT_EQ(classify_zone(geometry, {0.050, 0.0005}, 0.0), PartZone::flange);
  EXPECT_EQ(classify_zone(geometry, {0.045, 0.0005}, 0.0), PartZone::flange);
}

TEST(FractureZone, DieFilletBetweenFaceAndCone) {
  // Mid-surface 0.5 mm off the fillet at 45 degrees round it.
  const double angle = 45.0 * degree;
  const Vec2 centre{0.04483, -0.005};
  const Vec2 point = centre + (0.005 + 0.0005) * Vec2{-std::sin(angle), std::cos(angle)};
  EXPECT_EQ(classify_zone(geometry, point, -45.0 * degree), PartZone::die_fillet);
}

TEST(FractureZone, ConeWallWithinContactDistance) {
  // 20 mm down the cone wall, the mid-surface 0.5 mm inside it.
  const double a = 15.0 * degree;
  const Vec2 on_wall =
      geometry.fillet_cone_tangent_point_m + 0.020 * Vec2{-std::sin(a), -std::cos(a)};
  const Vec2 inside = on_wall - 0.0005 * Vec2{std::cos(a), -std::sin(a)};
  EXPECT_EQ(classify_zone(geometry, inside, -75.0 * degree), PartZone::cone);
}

TEST(FractureZone, BottomAndBottomFilletAwayFromTheWall) {
  EXPECT_EQ(classify_zone(geometry, {0.002, -0.030}, -2.0 * degree), PartZone::bottom);
  EXPECT_EQ(classify_zone(geometry, {0.025, -0.028}, -40.0 * degree), PartZone::bottom_fillet);
  // A steep free span far from the wall is a bend, not the bottom.
  EXPECT_EQ(classify_zone(geometry, {0.030, -0.010}, 30.0 * degree), PartZone::bottom_fillet);
}

TEST(FractureZone, EarlyPoleIsTheBottomNotTheFillet) {
  // H = 3.75 mm: the pole's mid-surface is above the fillet's tangent point (z = -3.71 mm) but
  // far from every tool, and flat.
  EXPECT_EQ(classify_zone(geometry, {0.0005, -0.00325}, 0.0), PartZone::bottom);
  EXPECT_EQ(classify_zone(geometry, {0.015, -0.0030}, -12.0 * degree), PartZone::bottom_fillet);
}

TEST(FractureZone, FreeSpanNearTheFilletIsNotOnIt) {
  // 3 mm inside the fillet's arc: not touching it.
  const Vec2 centre{0.04483, -0.005};
  const double angle = 60.0 * degree;
  const Vec2 point = centre + (0.005 - 0.003) * Vec2{-std::sin(angle), std::cos(angle)};
  EXPECT_NE(classify_zone(geometry, point, -60.0 * degree), PartZone::die_fillet);
}
