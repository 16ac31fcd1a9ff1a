#include "dem/spheres/sphere_wall_packs.hpp"

#include <cstdint>

#include "core/vec3.hpp"
#include "dem/simd.hpp"
#include "dem/spheres/sphere_packs.hpp"

namespace hgmf::dem {

namespace {

using namespace packs;

void evaluate_plane_pack(const SphereContactTable& table, const SphereStore& s,
                         const std::span<const PlaneWall> planes, const double dt,
                         const std::size_t first, SphereWallList& list) {
  const std::uint32_t* const sphere = list.sphere.data() + first;
  const std::uint32_t* const wall = list.wall.data() + first;
  // The lanes' contact parameters: linear_walls[a n_walls + w], a the sphere's material.
  std::uint32_t row[width];
  for (std::size_t k = 0; k < width; ++k) {
    row[k] = static_cast<std::uint32_t>(s.material[sphere[k]] * table.n_walls + wall[k]);
  }
  const LinearLawPack law = linear_law_pack(table.linear_walls, row, false);
  const auto plane_vector = [&](Vec3 PlaneWall::*member) {
    return Vec3Pack{gather(wall, [&](const std::uint32_t w) { return (planes[w].*member).x; }),
                    gather(wall, [&](const std::uint32_t w) { return (planes[w].*member).y; }),
                    gather(wall, [&](const std::uint32_t w) { return (planes[w].*member).z; })};
  };
  const Vec3Pack unit_normal = plane_vector(&PlaneWall::unit_normal);

  // PlaneGeometry and evaluate_walls of sphere_force_stage.cpp.
  const SimdDouble radius = gather(sphere, [&](const std::uint32_t p) { return s.radius_m[p]; });
  const SimdDouble overlap =
      radius - dot(gather(sphere, s.position_m) - plane_vector(&PlaneWall::point_m), unit_normal);
  const SimdMask touching = overlap > 0.0;
  const Vec3Pack normal{-unit_normal.x, -unit_normal.y, -unit_normal.z};
  const SimdDouble arm = radius - 0.5 * overlap;
  const Vec3Pack relative =
      (gather(sphere, s.velocity_m_per_s) +
       cross(scaled(gather(sphere, s.angular_velocity_rad_per_s), arm), normal)) -
      plane_vector(&PlaneWall::velocity_m_per_s);
  const SimdDouble approach = dot(relative, normal);
  const Vec3Pack tangential = relative - scaled(normal, approach);
  const SimdDouble sqrt_mass =
      sqrt_of(gather(sphere, [&](const std::uint32_t p) { return s.mass_kg[p]; }));
  const Vec3Pack shear = rotate_shear(load(list.shear_N.data() + first), normal);
  const LinearResultPack result =
      linear_pfc_pack(law, overlap, normal, approach, tangential, sqrt_mass, shear, dt, touching);

  const Vec3Pack zero{};
  SimdDouble(0.0).copy_to(list.parameter.data() + first, stdx::element_aligned);
  store(select(touching, result.spring, zero), list.shear_N.data() + first);
  store(select(touching, result.force, zero), list.force_N.data() + first);
  dem::select(touching, max_with_zero(result.normal_force), SimdDouble(0.0))
      .copy_to(list.normal_force_N.data() + first, stdx::element_aligned);
  store(select(touching, scaled(cross(normal, result.force), arm), zero),
        list.torque_N_m.data() + first);
}

#undef HGMF_INLINE

}  // namespace

std::size_t evaluate_linear_plane_wall_packs(const SphereContactTable& table,
                                             const SphereStore& spheres,
                                             const std::span<const PlaneWall> planes,
                                             const double time_step_s, const int n_threads,
                                             SphereWallList& list) {
  const auto n_packs = static_cast<std::int64_t>(list.n_entries() / width);
  // Wall contacts are few (the boundary layer): threads pay off only for many of them.
#pragma omp parallel for schedule(static) num_threads(n_threads) if (n_packs > 512)
  for (std::int64_t pack = 0; pack < n_packs; ++pack) {
    evaluate_plane_pack(table, spheres, planes, time_step_s, static_cast<std::size_t>(pack) * width,
                        list);
  }
  return static_cast<std::size_t>(n_packs) * width;
}

}  // namespace hgmf::dem
