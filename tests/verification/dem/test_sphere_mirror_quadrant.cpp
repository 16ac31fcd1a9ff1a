// A quadrant closed by two mirror planes (docs/dem.md, "The axis", way (a)): the planes
// phi = 0 and phi = 90 deg are frictionless plane walls, rigid in effect (a stiffness 1e6
// times the beads').  Reference: the whole round bed made of the quadrant's spheres and their
// three mirror images, in the same chamber, with no planes.  A sphere and its mirror image
// touch along the plane's normal with no slip between them (their contact points move
// alike along the plane, by symmetry), so the image pushes like a frictionless rigid wall:
// the pair's stiffness kn/2 at twice the wall overlap is kn at the overlap, and the
// dashpots agree the same way.  The quadrant's spheres must then move as their originals
// in the full bed, to the planes' compliance (1e-6) and the rounding the contact network
// amplifies.  Beads near the axis touch both planes: the pole is loaded.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/random.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

constexpr double radius = 1.5e-4;
constexpr double chamber = 2.2e-3;

SphereSystem quadrant_bed(const bool mirrored_copies) {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.neighbour_skin_m = 1.5e-5;
  settings.damping = {0.3, 0.2, 0.2, true};  // local damping is mirror-symmetric too
  settings.gravity_m_per_s2 = {0.0, -2e4, 0.0};
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  const SphereWallMaterial walls = sphere_testing::sphere_wall_material(0.3);
  (void)system.add_revolved_wall(
      make_revolved_wall(make_segment_wall({0.0, 0.0}, {chamber, 0.0}, {}), walls));
  (void)system.add_revolved_wall(
      make_revolved_wall(make_segment_wall({chamber, 0.0}, {chamber, 0.01}, {}), walls));
  if (!mirrored_copies) {
    SphereWallMaterial mirror = walls;
    mirror.normal_stiffness_N_per_m *= 1e6;
    mirror.friction = 0.0;
    (void)system.add_wall(make_plane_wall({}, {0.0, 0.0, 1.0}, mirror));
    (void)system.add_wall(make_plane_wall({}, {1.0, 0.0, 0.0}, mirror));
  }
  // A square lattice in x and z, 1e-5 r closer than a diameter, columns of four layers, a
  // random jiggle; the first spheres 1e-5 r into both planes.
  Random random(3);
  const double spacing = 2.0 * radius * (1.0 - 1e-5);
  std::vector<Vec3> x, v, w;
  for (int layer = 0; layer < 4; ++layer) {
    for (int i = 0; i < 8; ++i) {
      for (int k = 0; k < 8; ++k) {
        const Vec3 p{0.5 * spacing + i * spacing, radius * (1.0 + 1.99998 * layer),
                     0.5 * spacing + k * spacing};
        if (std::hypot(p.x, p.z) + radius > chamber) continue;
        x.push_back(p);
        v.push_back({random.uniform(-1e-3, 1e-3), random.uniform(-1e-3, 1e-3),
                     random.uniform(-1e-3, 1e-3)});
        w.push_back(
            {random.uniform(-5.0, 5.0), random.uniform(-5.0, 5.0), random.uniform(-5.0, 5.0)});
      }
    }
  }
  for (std::size_t p = 0; p < x.size(); ++p) system.add_sphere(x[p], radius, m, v[p], w[p]);
  if (mirrored_copies) {
    // Mirror in z = 0 and x = 0: positions and velocities flip that component, angular
    // velocities (axial vectors) the two others.
    for (const Vec3 flip : {Vec3{1, 1, -1}, Vec3{-1, 1, 1}, Vec3{-1, 1, -1}}) {
      const auto polar = [&](const Vec3 a) {
        return Vec3{flip.x * a.x, flip.y * a.y, flip.z * a.z};
      };
      const double det = flip.x * flip.y * flip.z;
      for (std::size_t p = 0; p < x.size(); ++p) {
        system.add_sphere(polar(x[p]), radius, m, polar(v[p]), det * polar(w[p]));
      }
    }
  }
  return system;
}

TEST(SphereMirrorQuadrant, MirrorPlanesActAsTheMirroredBed) {
  SphereSystem quadrant = quadrant_bed(false);
  SphereSystem full = quadrant_bed(true);
  const std::size_t n = quadrant.spheres().size();
  ASSERT_EQ(full.spheres().size(), 4 * n);
  full.set_time_step(quadrant.recommended_time_step_s(0.2));
  quadrant.set_time_step(quadrant.recommended_time_step_s(0.2));
  // Both planes carry load through the run (contacts summed over the steps: measured about
  // 1,500 each, five spheres at a time).
  std::size_t plane_contacts[2] = {0, 0};
  for (int step = 0; step < 300; ++step) {
    quadrant.step(1);
    full.step(1);
    for (std::size_t w = 0; w < 2; ++w) plane_contacts[w] += quadrant.walls()[w].n_contacts;
  }
  EXPECT_GT(plane_contacts[0], 300U);
  EXPECT_GT(plane_contacts[1], 300U);
  const SphereStore& a = quadrant.spheres();
  const SphereStore& b = full.spheres();
  double max_speed = 0.0;
  for (std::size_t k = 0; k < n; ++k) max_speed = std::max(max_speed, norm(a.velocity_m_per_s[k]));
  ASSERT_GT(max_speed, 1e-3);
  // The planes' compliance (1e-6 of the contact stiffness) and the amplified rounding:
  // measured 5e-14 m and 2.4e-7 of the largest speed after 300 steps; bounds 1e-10 m and
  // 1e-5.  (Mirror planes with the beads' friction instead give 0.2 of the largest speed.)
  for (std::size_t id = 0; id < n; ++id) {
    const Vec3 pa = a.position_m[a.index_of_id[id]];
    const Vec3 pb = b.position_m[b.index_of_id[id]];
    EXPECT_NEAR(norm(pa - pb), 0.0, 1e-10) << "sphere " << id;
    const Vec3 va = a.velocity_m_per_s[a.index_of_id[id]];
    const Vec3 vb = b.velocity_m_per_s[b.index_of_id[id]];
    EXPECT_NEAR(norm(va - vb), 0.0, 1e-5 * max_speed) << "sphere " << id;
  }
  // The bottom carries a quarter of the full bed's load.
  const double full_load = full.revolved_walls()[0].force.axial_N;
  EXPECT_NEAR(quadrant.revolved_walls()[0].force.axial_N, 0.25 * full_load,
              1e-5 * std::abs(full_load));
}

}  // namespace
}  // namespace hgmf::dem
