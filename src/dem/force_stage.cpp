#include "dem/force_stage.hpp"

#include <algorithm>
#include <cmath>

#include "dem/contact_history.hpp"

namespace hgmf::dem {

namespace {

// Per-law glue between the material tables and the pure contact functions.
struct LinearKernel {
  const ContactParameterTable& table;
  ContactResult pair(const std::size_t mi, const std::size_t mj, double /*radius_i*/,
                     double /*radius_j*/, const ContactKinematics& state) const noexcept {
    return linear_pfc_contact(table.linear_pair(mi, mj), state);
  }
  ContactResult wall(const std::size_t mi, double /*radius*/, const WallMaterial& wall_material,
                     const ContactKinematics& state) const noexcept {
    return linear_pfc_contact(linear_wall_params(table.materials[mi], wall_material, table.damping),
                              state);
  }
};

struct HertzKernel {
  const ContactParameterTable& table;
  ContactResult pair(const std::size_t mi, const std::size_t mj, const double radius_i,
                     const double radius_j, const ContactKinematics& state) const noexcept {
    HertzMindlinParams params = table.hertz_pair(mi, mj);
    params.effective_radius_m = radius_i * radius_j / (radius_i + radius_j);
    return hertz_mindlin_contact(params, state);
  }
  ContactResult wall(const std::size_t mi, const double radius, const WallMaterial& wall_material,
                     const ContactKinematics& state) const noexcept {
    return hertz_mindlin_contact(
        hertz_wall_params(table.materials[mi], wall_material, radius, table.damping), state);
  }
};

template <class Kernel>
void pair_loop(const Kernel kernel, const ParticleStore& particles, const double time_step_s,
               const int n_threads, PairList& list) {
  const std::size_t n = particles.size();
  const Vec2* const position = particles.position_m.data();
  const Vec2* const velocity = particles.velocity_m_per_s.data();
  const double* const spin = particles.spin_rad_per_s.data();
  const double* const radius = particles.radius_m.data();
  const double* const mass = particles.mass_kg_per_m.data();
  const MaterialIndex* const material = particles.material.data();
  const std::uint32_t* const offset = list.offset.data();
  const std::uint32_t* const partner = list.partner.data();
  Vec2* const shear = list.shear_N_per_m.data();
  Vec2* const force = list.force_N_per_m.data();
  double* const normal_force = list.normal_force_N_per_m.data();
  double* const torque_i = list.torque_i_N.data();
  double* const torque_j = list.torque_j_N.data();
#pragma omp parallel for schedule(static) num_threads(n_threads)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 xi = position[i];
    const Vec2 vi = velocity[i];
    const double wi = spin[i];
    const double ri = radius[i];
    for (std::uint32_t e = offset[i]; e < offset[i + 1]; ++e) {
      const std::uint32_t j = partner[e];
      const Vec2 offset_ij = position[j] - xi;
      const double reach = ri + radius[j];
      const double distance2 = norm2(offset_ij);
      if (distance2 >= reach * reach) {
        shear[e] = Vec2{};  // contact lost: its history ends
        force[e] = Vec2{};
        normal_force[e] = 0.0;
        torque_i[e] = 0.0;
        torque_j[e] = 0.0;
        continue;
      }
      const double distance = std::sqrt(distance2);
      const Vec2 normal = offset_ij / distance;
      const double overlap = reach - distance;
      // Contact point in the middle of the overlap (PFC): lever arms r - delta/2.
      const double arm_i = ri - 0.5 * overlap;
      const double arm_j = radius[j] - 0.5 * overlap;
      const Vec2 relative = vi - velocity[j] + (wi * arm_i + spin[j] * arm_j) * perp(normal);
      const double approach = dot(relative, normal);
      const double mi = mass[i];
      const double mj = mass[j];
      const ContactKinematics state{overlap,
                                    normal,
                                    approach,
                                    relative - approach * normal,
                                    mi * mj / (mi + mj),
                                    rotate_shear_into_tangent_plane(shear[e], normal),
                                    time_step_s};
      const ContactResult result = kernel.pair(material[i], material[j], ri, radius[j], state);
      shear[e] = result.shear_force_N_per_m;
      force[e] = result.force_on_i_N_per_m;
      normal_force[e] = result.normal_force_N_per_m;
      const double lever = cross(normal, result.force_on_i_N_per_m);
      torque_i[e] = arm_i * lever;
      torque_j[e] = arm_j * lever;
    }
  }
}

template <class Kernel>
void wall_loop(const Kernel kernel, const ParticleStore& particles, const double time_step_s,
               const int n_threads, const std::span<const Wall> walls, WallContactList& list) {
  const std::size_t m = list.n_entries();
#pragma omp parallel for schedule(static) num_threads(n_threads)
  for (std::size_t e = 0; e < m; ++e) {
    const std::uint32_t p = list.particle[e];
    const Wall& wall = walls[list.wall[e]];
    const Vec2 centre = particles.position_m[p];
    const double radius = particles.radius_m[p];
    const WallPoint closest = wall_closest_point(wall, list.segment[e], centre);
    const ContactGeometry geometry = disk_point_geometry(centre, radius, closest.point_m);
    list.contact_point_m[e] = closest.point_m;
    list.parameter[e] = closest.parameter;
    if (!wall.active || geometry.overlap_m <= 0.0 ||
        !wall_segment_owns_contact(wall, list.segment[e], centre, closest.parameter)) {
      list.shear_N_per_m[e] = Vec2{};
      list.force_N_per_m[e] = Vec2{};
      list.normal_force_N_per_m[e] = 0.0;
      list.torque_N[e] = 0.0;
      continue;
    }
    const Vec2 normal = geometry.normal;
    const double arm = radius - 0.5 * geometry.overlap_m;
    const Vec2 relative = particles.velocity_m_per_s[p] +
                          particles.spin_rad_per_s[p] * arm * perp(normal) -
                          closest.velocity_m_per_s;
    const double approach = dot(relative, normal);
    const ContactKinematics state{geometry.overlap_m,
                                  normal,
                                  approach,
                                  relative - approach * normal,
                                  particles.mass_kg_per_m[p],
                                  rotate_shear_into_tangent_plane(list.shear_N_per_m[e], normal),
                                  time_step_s};
    const ContactResult result = kernel.wall(particles.material[p], radius, wall.material, state);
    list.shear_N_per_m[e] = result.shear_force_N_per_m;
    list.force_N_per_m[e] = result.force_on_i_N_per_m;
    list.normal_force_N_per_m[e] = result.normal_force_N_per_m;
    list.torque_N[e] = arm * cross(normal, result.force_on_i_N_per_m);
  }
}

void accumulate_wall_results(const WallContactList& list, const std::span<Wall> walls) {
  for (Wall& wall : walls) {
    wall.force_N_per_m = {};
    wall.n_contacts = 0;
    wall.segment_force_N_per_m.assign(wall.n_segments(), Vec2{});
    wall.vertex_force_N_per_m.assign(wall.shape == WallShape::arc ? 2 : wall.vertices_m.size(),
                                     Vec2{});
  }
  for (std::size_t e = 0; e < list.n_entries(); ++e) {
    if (list.normal_force_N_per_m[e] <= 0.0 && list.force_N_per_m[e] == Vec2{}) continue;
    Wall& wall = walls[list.wall[e]];
    const Vec2 on_wall = -list.force_N_per_m[e];
    const std::size_t s = list.segment[e];
    const double t = list.parameter[e];
    wall.force_N_per_m += on_wall;
    ++wall.n_contacts;
    wall.segment_force_N_per_m[s] += on_wall;
    wall.vertex_force_N_per_m[s] += (1.0 - t) * on_wall;
    wall.vertex_force_N_per_m[s + 1] += t * on_wall;
  }
}

}  // namespace

void compute_pair_forces(const ContactModel& model, const ContactParameterTable& table,
                         const ParticleStore& particles, const double time_step_s,
                         const int n_threads, PairList& list) {
  std::visit(
      [&](const auto& chosen) {
        using Chosen = std::decay_t<decltype(chosen)>;
        if constexpr (std::is_same_v<Chosen, LinearModel>) {
          pair_loop(LinearKernel{table}, particles, time_step_s, n_threads, list);
        } else {
          pair_loop(HertzKernel{table}, particles, time_step_s, n_threads, list);
        }
      },
      model);
}

void compute_wall_forces(const ContactModel& model, const ContactParameterTable& table,
                         const ParticleStore& particles, const double time_step_s,
                         const int n_threads, const std::span<Wall> walls, WallContactList& list) {
  std::visit(
      [&](const auto& chosen) {
        using Chosen = std::decay_t<decltype(chosen)>;
        if constexpr (std::is_same_v<Chosen, LinearModel>) {
          wall_loop(LinearKernel{table}, particles, time_step_s, n_threads, walls, list);
        } else {
          wall_loop(HertzKernel{table}, particles, time_step_s, n_threads, walls, list);
        }
      },
      model);
  accumulate_wall_results(list, walls);
}

}  // namespace hgmf::dem
