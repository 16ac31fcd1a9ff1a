#pragma once
// What a sphere system needs to resume bit for bit (the 3D twin of the 2D checkpoint's DEM
// part): the spheres in their stored order with their ids, the time and the time step, the
// walls' positions and velocities, and the springs of the three lists (the pair entries with
// their turns through the periodic faces, the plane-wall and revolved-wall entries).  It is
// taken right after a list rebuild (SphereSystem::capture_state refuses otherwise); the
// restore rebuilds the lists from the same positions, which gives the same entries in the
// same order (the list order depends only on the positions), and gives the springs back.
// The settings, materials and walls' profiles and materials are not in it: the system it is
// restored into is built with the same ones.  Units: m, m/s, rad/s, N, N m, s.
#include <cstdint>
#include <vector>

#include "core/vec2.hpp"
#include "core/vec3.hpp"
#include "dem/particle_store.hpp"

namespace hgmf::dem {

struct PlaneWallState {
  Vec3 point_m{};
  Vec3 velocity_m_per_s{};
};

/// A revolved wall's profile as it moved: a polyline's vertices and vertex velocities, the
/// rigid velocity, and an arc's centre (an arc has no vertices).
struct RevolvedWallState {
  std::vector<Vec2> vertices_m;
  std::vector<Vec2> vertex_velocity_m_per_s;
  Vec2 velocity_m_per_s{};
  Vec2 arc_centre_m{};
};

struct SphereSystemState {
  double time_s = 0.0;
  double time_step_s = 0.0;
  double neighbour_skin_m = 0.0;
  // The spheres in stored order.
  std::vector<ParticleId> id;
  std::vector<Vec3> position_m;
  std::vector<Vec3> velocity_m_per_s;  ///< half-step (leapfrog)
  std::vector<Vec3> angular_velocity_rad_per_s;
  std::vector<Vec3> force_N;  ///< of the last step (not needed to go on; kept for output)
  std::vector<Vec3> torque_N_m;
  std::vector<double> radius_m;
  std::vector<MaterialIndex> material;
  std::vector<PlaneWallState> plane_walls;
  std::vector<RevolvedWallState> revolved_walls;
  // The lists' springs in entry order.
  std::vector<Vec3> pair_springs_N;
  std::vector<std::int8_t> pair_turns;  ///< a check: the rebuilt list must find the same
  std::vector<Vec3> plane_wall_springs_N;
  std::vector<Vec3> revolved_wall_springs_N;

  [[nodiscard]] std::size_t n_spheres() const noexcept { return id.size(); }
};

}  // namespace hgmf::dem
