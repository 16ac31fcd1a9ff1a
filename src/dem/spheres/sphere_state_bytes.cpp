#include "dem/spheres/sphere_state_bytes.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"

namespace hgmf::dem {

// The per-sphere arrays of double triples are written as vectors of Vec3 (three doubles, no
// padding), the scalars one by one: no struct with padding bytes is written.
void write_sphere_state(ByteWriter& out, const SphereSystemState& state) {
  out.pod(sphere_state_format_version);
  out.pod(state.time_s);
  out.pod(state.time_step_s);
  out.pod(state.neighbour_skin_m);
  out.vec(state.id);
  out.vec(state.position_m);
  out.vec(state.velocity_m_per_s);
  out.vec(state.angular_velocity_rad_per_s);
  out.vec(state.force_N);
  out.vec(state.torque_N_m);
  out.vec(state.radius_m);
  out.vec(state.material);
  out.pod(static_cast<std::uint64_t>(state.plane_walls.size()));
  for (const PlaneWallState& w : state.plane_walls) {
    out.pod(w.point_m);
    out.pod(w.velocity_m_per_s);
  }
  out.pod(static_cast<std::uint64_t>(state.revolved_walls.size()));
  for (const RevolvedWallState& w : state.revolved_walls) {
    out.vec(w.vertices_m);
    out.vec(w.vertex_velocity_m_per_s);
    out.pod(w.velocity_m_per_s);
    out.pod(w.arc_centre_m);
  }
  out.vec(state.pair_springs_N);
  out.vec(state.pair_turns);
  out.vec(state.plane_wall_springs_N);
  out.vec(state.revolved_wall_springs_N);
}

SphereSystemState read_sphere_state(ByteReader& in) {
  const auto version = in.pod<std::uint32_t>();
  if (version != sphere_state_format_version) {
    throw InputError(
        fmt::format("the saved sphere state has layout version {}, this build reads version {}",
                    version, sphere_state_format_version));
  }
  SphereSystemState state;
  state.time_s = in.pod<double>();
  state.time_step_s = in.pod<double>();
  state.neighbour_skin_m = in.pod<double>();
  state.id = in.vec<ParticleId>();
  state.position_m = in.vec<Vec3>();
  state.velocity_m_per_s = in.vec<Vec3>();
  state.angular_velocity_rad_per_s = in.vec<Vec3>();
  state.force_N = in.vec<Vec3>();
  state.torque_N_m = in.vec<Vec3>();
  state.radius_m = in.vec<double>();
  state.material = in.vec<MaterialIndex>();
  // Each wall takes at least its fixed bytes: a count beyond what is left is damage.
  const auto n_planes = in.pod<std::uint64_t>();
  for (std::uint64_t w = 0; w < n_planes; ++w) {
    PlaneWallState plane;
    plane.point_m = in.pod<Vec3>();
    plane.velocity_m_per_s = in.pod<Vec3>();
    state.plane_walls.push_back(plane);
  }
  const auto n_revolved = in.pod<std::uint64_t>();
  for (std::uint64_t w = 0; w < n_revolved; ++w) {
    RevolvedWallState wall;
    wall.vertices_m = in.vec<Vec2>();
    wall.vertex_velocity_m_per_s = in.vec<Vec2>();
    wall.velocity_m_per_s = in.pod<Vec2>();
    wall.arc_centre_m = in.pod<Vec2>();
    state.revolved_walls.push_back(std::move(wall));
  }
  state.pair_springs_N = in.vec<Vec3>();
  state.pair_turns = in.vec<std::int8_t>();
  state.plane_wall_springs_N = in.vec<Vec3>();
  state.revolved_wall_springs_N = in.vec<Vec3>();
  return state;
}

}  // namespace hgmf::dem
