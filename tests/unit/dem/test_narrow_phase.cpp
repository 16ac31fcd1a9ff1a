// Narrow-phase geometry: closest points and overlaps.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "dem/narrow_phase.hpp"
#include "dem/wall.hpp"
#include "support/dem_defaults.hpp"

namespace hgmf::dem {
namespace {

TEST(NarrowPhase, SegmentClosestPointInteriorAndClamped) {
  const SegmentClosestPoint inside = closest_point_on_segment({0.5, 1.0}, {0, 0}, {2, 0});
  EXPECT_DOUBLE_EQ(inside.point.x, 0.5);
  EXPECT_DOUBLE_EQ(inside.parameter, 0.25);
  const SegmentClosestPoint beyond = closest_point_on_segment({3.0, 1.0}, {0, 0}, {2, 0});
  EXPECT_DOUBLE_EQ(beyond.point.x, 2.0);
  EXPECT_DOUBLE_EQ(beyond.parameter, 1.0);
}

TEST(NarrowPhase, DiskDiskOverlapAndNormal) {
  const ContactGeometry g = disk_disk_geometry({0, 0}, 1.0, {1.5, 0}, 1.0);
  EXPECT_DOUBLE_EQ(g.overlap_m, 0.5);
  EXPECT_DOUBLE_EQ(g.normal.x, 1.0);
}

TEST(NarrowPhase, ArcInsideRangeIsRadial) {
  const Arc arc{{0, 0}, 2.0, 0.0, 0.5 * pi};
  const SegmentClosestPoint c = closest_point_on_arc({1.0, 1.0}, arc);
  EXPECT_NEAR(c.point.x, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c.point.y, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c.parameter, 0.5, 1e-12);
}

TEST(NarrowPhase, ArcOutsideRangeTakesNearerEnd) {
  const Arc arc{{0, 0}, 2.0, 0.0, 0.5 * pi};
  const SegmentClosestPoint c = closest_point_on_arc({1.0, -1.0}, arc);
  EXPECT_NEAR(c.point.x, 2.0, 1e-12);
  EXPECT_NEAR(c.point.y, 0.0, 1e-12);
}

TEST(PolylineWall, ConvexVertexCountedOnce) {
  // A roof: (0,0) -> (1,1) -> (2,0).  A point straight above the apex touches only the
  // vertex; exactly one of the two segments may own that contact.
  const Vec2 vertices[] = {{0, 0}, {1, 1}, {2, 0}};
  const Wall wall = make_polyline_wall(vertices, hgmf::testing::chamber_wall_material());
  const Vec2 point{1.0, 1.5};
  int owners = 0;
  for (std::size_t s = 0; s < wall.n_segments(); ++s) {
    const WallPoint c = wall_closest_point(wall, s, point);
    if (wall_segment_owns_contact(wall, s, point, c.parameter)) ++owners;
  }
  EXPECT_EQ(owners, 1);
}

TEST(PolylineWall, ConcaveCornerTouchesBothSegments) {
  // A valley: a point inside near the bottom touches both flanks (two real contacts).
  const Vec2 vertices[] = {{0, 1}, {1, 0}, {2, 1}};
  const Wall wall = make_polyline_wall(vertices, hgmf::testing::chamber_wall_material());
  const Vec2 point{1.0, 0.3};
  int owners = 0;
  for (std::size_t s = 0; s < wall.n_segments(); ++s) {
    const WallPoint c = wall_closest_point(wall, s, point);
    if (wall_segment_owns_contact(wall, s, point, c.parameter)) ++owners;
  }
  EXPECT_EQ(owners, 2);
}

TEST(PolylineWall, VelocityIsInterpolatedAlongSegment) {
  const Vec2 vertices[] = {{0, 0}, {2, 0}};
  Wall wall = make_polyline_wall(vertices, hgmf::testing::chamber_wall_material());
  wall.vertex_velocity_m_per_s = {{0, 0}, {0, 2}};
  const WallPoint c = wall_closest_point(wall, 0, {0.5, 1.0});
  EXPECT_DOUBLE_EQ(c.velocity_m_per_s.y, 0.5);
}

}  // namespace
}  // namespace hgmf::dem
