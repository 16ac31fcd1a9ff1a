// The SIMD packs of the sphere-plane stage (sphere_wall_packs.hpp) give every entry the bits
// of the scalar evaluation: here the scalar one is written out from the public pieces (the
// plane's gap and the kinematics of sphere_force_stage.cpp, rotate_shear_into_tangent_plane,
// linear_pfc_contact) and compared, entry by entry, bit for bit, on spheres scattered about
// a corner of three planes (one tilted, one moving) with random velocities, spins and
// springs (sticking and sliding contacts, springs that turned a little and a lot, spheres off
// their planes), two sphere materials and two wall materials, with and without the
// dashpot's tension cut-off; and with springs so small that no pack takes the cap's branch.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/contact_history.hpp"
#include "dem/contact_law.hpp"
#include "dem/random.hpp"
#include "dem/simd.hpp"
#include "dem/spheres/plane_wall.hpp"
#include "dem/spheres/sphere_contact_lists.hpp"
#include "dem/spheres/sphere_contact_parameters.hpp"
#include "dem/spheres/sphere_store.hpp"
#include "dem/spheres/sphere_wall_packs.hpp"

namespace hgmf::dem {
namespace {

struct WallEntryResult {
  Vec3 shear_N, force_N, torque_N_m;
  double normal_force_N = 0.0;
};

// The scalar wall stage's arithmetic for one plane entry (sphere_force_stage.cpp).
WallEntryResult scalar_plane_entry(const SphereContactTable& table, const SphereStore& s,
                                   const std::vector<PlaneWall>& planes, const double dt,
                                   const SphereWallList& list, const std::size_t e) {
  const std::uint32_t p = list.sphere[e];
  const PlaneWall& wall = planes[list.wall[e]];
  const double radius = s.radius_m[p];
  const double overlap = radius - plane_distance_m(wall, s.position_m[p]);
  if (!(overlap > 0.0)) return {};
  const Vec3 normal = -wall.unit_normal;
  const double arm = radius - 0.5 * overlap;
  const Vec3 relative = s.velocity_m_per_s[p] +
                        cross(arm * s.angular_velocity_rad_per_s[p], normal) -
                        wall.velocity_m_per_s;
  const double approach = dot(relative, normal);
  const SphereContactKinematics state{overlap,
                                      normal,
                                      approach,
                                      relative - approach * normal,
                                      std::sqrt(s.mass_kg[p]),
                                      rotate_shear_into_tangent_plane(list.shear_N[e], normal),
                                      dt};
  const SphereContactResult result =
      linear_pfc_contact(table.linear_walls[s.material[p] * table.n_walls + list.wall[e]], state);
  return {result.shear_force_N_per_m, result.force_on_i_N_per_m,
          arm * cross(normal, result.force_on_i_N_per_m), result.normal_force_N_per_m};
}

void expect_same_bits(const Vec3 a, const Vec3 b, const std::size_t e) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.x), std::bit_cast<std::uint64_t>(b.x)) << "entry " << e;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.y), std::bit_cast<std::uint64_t>(b.y)) << "entry " << e;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.z), std::bit_cast<std::uint64_t>(b.z)) << "entry " << e;
}

// large_springs: springs up to 5 N, tilted out of the tangent plane (the cap and the exact
// rescaling in many packs); otherwise below 1e-9 N and tangent (no pack slides or rescales).
void check_plane_packs_against_scalar(const bool tension_cutoff, const bool large_springs) {
  Random random(31);
  const std::vector<SphereMaterial> materials{{1e5, 4e4, 0.3, 2600.0, 5e10, 0.25},
                                              {2e5, 6e4, 0.2, 7800.0, 2e11, 0.3}};
  const std::vector<SphereWallMaterial> wall_materials{{3e5, 1e5, 0.25, 2e11, 0.3},
                                                       {1e5, 5e4, 0.1, 7e10, 0.33}};
  std::vector<PlaneWall> planes{
      make_plane_wall({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, wall_materials[0]),
      make_plane_wall({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, wall_materials[1]),
      make_plane_wall({0.0, 0.0, 2e-3}, {0.2, -0.3, -1.0}, wall_materials[0])};
  planes[0].velocity_m_per_s = {0.0, 0.01, 0.0};
  SphereStore spheres;
  // 300 spheres within 0.4 mm of the corner's planes, some behind their surface.
  for (int k = 0; k < 300; ++k) {
    const double radius = 1.3e-4 + 3e-5 * random.uniform();
    const auto material = static_cast<MaterialIndex>(k % 2);
    const Vec3 position{-1e-4 + 2.2e-3 * random.uniform(), -1e-4 + 2.2e-3 * random.uniform(),
                        -1e-4 + 2.2e-3 * random.uniform()};
    const Vec3 velocity{0.4 * random.uniform() - 0.2, 0.4 * random.uniform() - 0.2,
                        0.4 * random.uniform() - 0.2};
    const Vec3 spin{1000.0 * random.uniform() - 500.0, 1000.0 * random.uniform() - 500.0,
                    1000.0 * random.uniform() - 500.0};
    (void)spheres.add(position, radius, materials[material].density_kg_per_m3, material, velocity,
                      spin);
  }
  SphereWallList list;
  build_sphere_wall_list(spheres, planes, 1e-4, list);
  ASSERT_GT(list.n_entries(), 8 * SimdDouble::size());
  for (std::size_t e = 0; e < list.n_entries(); ++e) {
    const double a = random.uniform() - 0.5;
    const double b = random.uniform() - 0.5;
    switch (e % 4) {
      case 0:
        list.shear_N[e] = {};
        break;
      case 1:
        list.shear_N[e] = large_springs ? Vec3{2e-3 * a, 0.0, 2e-3 * b} : Vec3{1e-10 * a, 0.0, 0.0};
        break;
      case 2:
        list.shear_N[e] = large_springs ? Vec3{10.0 * a, 1.0, 10.0 * b} : Vec3{0.0, 0.0, 1e-10 * b};
        break;
      default:
        list.shear_N[e] = large_springs ? Vec3{0.0, 2e-2 * a, 0.0} : Vec3{};
        break;
    }
  }
  // One material per wall, in the walls' order, as SphereSystem builds its table: the
  // table's rows are material x wall.
  std::vector<SphereWallMaterial> material_of_each_wall;
  for (const PlaneWall& plane : planes) material_of_each_wall.push_back(plane.material);
  const SphereContactTable table = make_sphere_contact_table(
      materials, material_of_each_wall, DampingParams{0.0, 0.3, 0.2, tension_cutoff});
  const double dt = 1e-7;
  SphereWallList packed = list;
  const std::size_t n_packed =
      evaluate_linear_plane_wall_packs(table, spheres, planes, dt, 2, packed);
  EXPECT_EQ(n_packed, list.n_entries() - list.n_entries() % SimdDouble::size());
  std::size_t touching = 0;
  std::size_t sliding = 0;
  std::size_t packs_sticking = 0;  // packs with no touching lane that slides
  std::size_t sliding_before = 0;
  for (std::size_t e = 0; e < n_packed; ++e) {
    if (e % SimdDouble::size() == 0) sliding_before = sliding;
    const WallEntryResult one = scalar_plane_entry(table, spheres, planes, dt, list, e);
    SCOPED_TRACE(::testing::Message() << "entry " << e << " wall " << list.wall[e]);
    expect_same_bits(packed.shear_N[e], one.shear_N, e);
    expect_same_bits(packed.force_N[e], one.force_N, e);
    expect_same_bits(packed.torque_N_m[e], one.torque_N_m, e);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(packed.normal_force_N[e]),
              std::bit_cast<std::uint64_t>(one.normal_force_N));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(packed.parameter[e]), std::bit_cast<std::uint64_t>(0.0));
    touching += one.normal_force_N > 0.0;
    sliding += one.normal_force_N > 0.0 && norm2(one.shear_N) < norm2(list.shear_N[e]) * 0.99;
    packs_sticking += e % SimdDouble::size() == SimdDouble::size() - 1 && sliding == sliding_before;
  }
  // The sample covers what it should: contacts and gaps, sliding contacts, and (small
  // springs) most packs without one, which skip the cap.
  EXPECT_GT(touching, n_packed / 8);
  EXPECT_LT(touching, n_packed);
  if (large_springs) {
    EXPECT_GT(sliding, 5U);
  } else {
    EXPECT_GT(packs_sticking, n_packed / SimdDouble::size() / 2);
  }
}

TEST(SphereWallPacks, GiveTheScalarBitsWithTensionCutoff) {
  check_plane_packs_against_scalar(true, true);
}

TEST(SphereWallPacks, GiveTheScalarBitsWithoutTensionCutoff) {
  check_plane_packs_against_scalar(false, true);
}

TEST(SphereWallPacks, GiveTheScalarBitsWhenNoLaneSlides) {
  check_plane_packs_against_scalar(true, false);
}

}  // namespace
}  // namespace hgmf::dem
