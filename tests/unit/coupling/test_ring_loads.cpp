// The planar-slice to axisymmetric conversion (coupling/ring_loads.hpp).
#include <gtest/gtest.h>

#include <vector>

#include "core/constants.hpp"
#include "coupling/ring_loads.hpp"

using namespace hgmf;
using namespace hgmf::coupling;

TEST(RingLoads, ForceAtRadiusIsTimesCircumference) {
  const Vec2 ring = ring_force_N({3.0, -2.0}, 0.04);
  EXPECT_DOUBLE_EQ(ring.x, 3.0 * 2.0 * pi * 0.04);
  EXPECT_DOUBLE_EQ(ring.y, -2.0 * 2.0 * pi * 0.04);
  EXPECT_EQ(ring_force_N({5.0, 5.0}, 0.0), (Vec2{0.0, 0.0}));
}

// A uniform pressure p on a strip from the axis to R, split between each segment's two
// vertices as the DEM splits a contact force (linearly), gives vertex forces whose ring
// loads add up to p pi R^2 exactly: segment [a, b] carries p (b - a), its ring loads
// p (b - a)/2 2 pi (a + b) = p pi (b^2 - a^2), and the sum telescopes.  So the conversion
// at the vertices loses nothing of the axial resultant, for any mesh.
TEST(RingLoads, UniformPressureGivesPressureTimesDiscArea) {
  const double pressure_Pa = 2.0e6;
  const double radius_m = 0.045;
  for (const int n_segments : {1, 7, 250}) {
    std::vector<Vec2> points;
    std::vector<Vec2> forces(static_cast<std::size_t>(n_segments) + 1, Vec2{});
    for (int k = 0; k <= n_segments; ++k)
      points.push_back({radius_m * k * k / (n_segments * n_segments), 0.0});
    for (int s = 0; s < n_segments; ++s) {
      const double length =
          points[static_cast<std::size_t>(s) + 1].x - points[static_cast<std::size_t>(s)].x;
      forces[static_cast<std::size_t>(s)].y -= 0.5 * pressure_Pa * length;
      forces[static_cast<std::size_t>(s) + 1].y -= 0.5 * pressure_Pa * length;
    }
    const Vec2 total = total_ring_force_N(forces, points);
    EXPECT_NEAR(total.y, -pressure_Pa * pi * radius_m * radius_m,
                1e-9 * pressure_Pa * radius_m * radius_m)
        << n_segments << " segments";
  }
}

// A point force anywhere on a segment, split linearly, has the ring load of the force at
// its own radius: (1-t) f 2 pi a + t f 2 pi b = f 2 pi (a + t (b - a)).
TEST(RingLoads, LinearSplitKeepsTheContactRadius) {
  const Vec2 force{0.0, -10.0};
  const double a = 0.010;
  const double b = 0.012;
  const double t = 0.3;
  const std::vector<Vec2> points{{a, 0.0}, {b, 0.0}};
  const std::vector<Vec2> split{(1.0 - t) * force, t * force};
  EXPECT_NEAR(total_ring_force_N(split, points).y, ring_force_N(force, a + t * (b - a)).y, 1e-12);
}

// The full section meets each ring twice (x = +r and x = -r): each point carries half its
// ring, so a uniform pressure over [-R, R] gives p pi R^2 as the half section's [0, R] does.
TEST(RingLoads, FullSectionCountsEachRingOnce) {
  const double pressure_Pa = 1.5e6;
  const double radius_m = 0.045;
  constexpr int n_half = 9;
  std::vector<Vec2> points;
  for (int k = -n_half; k <= n_half; ++k) points.push_back({radius_m * k / n_half, 0.0});
  std::vector<Vec2> forces(points.size(), Vec2{});
  for (std::size_t s = 0; s + 1 < points.size(); ++s) {
    const double length = points[s + 1].x - points[s].x;
    forces[s].y -= 0.5 * pressure_Pa * length;
    forces[s + 1].y -= 0.5 * pressure_Pa * length;
  }
  EXPECT_NEAR(total_ring_force_N(forces, points, SliceSection::full).y,
              -pressure_Pa * pi * radius_m * radius_m, 1e-9 * pressure_Pa * radius_m * radius_m);
  EXPECT_DOUBLE_EQ(slice_ring_force_N({0.0, 2.0}, -0.01, SliceSection::full).y,
                   0.5 * ring_force_N({0.0, 2.0}, 0.01).y);
  EXPECT_DOUBLE_EQ(slice_ring_force_N({0.0, 2.0}, 0.01, SliceSection::half).y,
                   ring_force_N({0.0, 2.0}, 0.01).y);
}

// The mean of two mirror points: the -r one's radial part is turned outwards like the +r
// one's, and the mean's axial ring load is the two points' ring loads with share 1/2.
TEST(RingLoads, MirrorMeanOfTheTwoSides) {
  const Vec2 plus{3.0, -10.0};    // outwards (+x) and down at x = +r
  const Vec2 minus{-5.0, -14.0};  // outwards (-x) and down at x = -r
  const Vec2 mean = mirror_mean(plus, minus);
  EXPECT_DOUBLE_EQ(mean.x, 4.0);
  EXPECT_DOUBLE_EQ(mean.y, -12.0);
  const double r = 0.02;
  EXPECT_DOUBLE_EQ(ring_force_N(mean, r).y,
                   slice_ring_force_N(plus, r, SliceSection::full).y +
                       slice_ring_force_N(minus, -r, SliceSection::full).y);
  // A perfect mirror gives back the one side.
  EXPECT_EQ(mirror_mean(plus, mirror_through_axis(plus)), plus);
}
