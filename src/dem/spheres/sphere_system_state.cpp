// SphereSystem::capture_state and restore_state (sphere_system_state.hpp): the 2D coupled
// run's checkpoint scheme (DemSystem::rebuild_lists_with_springs) for the sphere engine.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/errors.hpp"
#include "dem/spheres/sphere_system.hpp"

namespace hgmf::dem {

namespace {

bool finite(const Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
template <class T>
bool all_finite(const std::vector<T>& values) {
  return std::all_of(values.begin(), values.end(), [](const T& v) { return finite(v); });
}

[[noreturn]] void refuse(const std::string& why) {
  throw InputError("cannot restore the sphere state: " + why);
}

// The checks that need no list: the state against itself and against the system's build.
void check_fits(const SphereSystemState& state, const std::size_t n_spheres_now,
                const std::size_t n_materials, const std::span<const PlaneWall> planes,
                const std::span<const RevolvedWall> revolved) {
  const std::size_t n = state.n_spheres();
  if (n == 0) refuse("it holds no spheres");
  for (const std::size_t size :
       {state.position_m.size(), state.velocity_m_per_s.size(),
        state.angular_velocity_rad_per_s.size(), state.force_N.size(), state.torque_N_m.size(),
        state.radius_m.size(), state.material.size()}) {
    if (size != n) refuse("its sphere arrays have different lengths");
  }
  if (n_spheres_now != 0 && n_spheres_now != n) {
    refuse(fmt::format("it holds {} spheres, the system {} (another bed)", n, n_spheres_now));
  }
  std::vector<bool> seen(n, false);
  for (const ParticleId id : state.id) {
    if (id >= n || seen[id]) refuse("the sphere ids are not a permutation of 0 .. n - 1");
    seen[id] = true;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!(state.radius_m[k] > 0.0) || !std::isfinite(state.radius_m[k])) {
      refuse(fmt::format("sphere {} has the radius {} m", state.id[k], state.radius_m[k]));
    }
    if (state.material[k] >= n_materials) {
      refuse(fmt::format("sphere {} has material {}, the system has {} materials", state.id[k],
                         state.material[k], n_materials));
    }
  }
  if (!all_finite(state.position_m) || !all_finite(state.velocity_m_per_s) ||
      !all_finite(state.angular_velocity_rad_per_s) || !all_finite(state.force_N) ||
      !all_finite(state.torque_N_m)) {
    refuse("a sphere's position, velocity, spin, force or torque is not finite");
  }
  if (!(state.time_step_s > 0.0) || !std::isfinite(state.time_step_s) ||
      !(state.neighbour_skin_m > 0.0) || !std::isfinite(state.neighbour_skin_m) ||
      !std::isfinite(state.time_s)) {
    refuse("its time, time step or skin is not a run's (finite, the step and skin > 0)");
  }
  if (state.plane_walls.size() != planes.size()) {
    refuse(fmt::format("it has {} plane walls, the system {}", state.plane_walls.size(),
                       planes.size()));
  }
  for (const PlaneWallState& w : state.plane_walls) {
    if (!finite(w.point_m) || !finite(w.velocity_m_per_s)) refuse("a plane wall is not finite");
  }
  if (state.revolved_walls.size() != revolved.size()) {
    refuse(fmt::format("it has {} revolved walls, the system {}", state.revolved_walls.size(),
                       revolved.size()));
  }
  for (std::size_t w = 0; w < revolved.size(); ++w) {
    const RevolvedWallState& saved = state.revolved_walls[w];
    const Wall& profile = revolved[w].profile;
    const std::size_t n_vertices = profile.shape == WallShape::arc ? 0 : profile.vertices_m.size();
    if (saved.vertices_m.size() != n_vertices ||
        saved.vertex_velocity_m_per_s.size() != profile.vertex_velocity_m_per_s.size()) {
      refuse(fmt::format("revolved wall {} has {} profile vertices, the system's {}", w,
                         saved.vertices_m.size(), n_vertices));
    }
    if (!all_finite(saved.vertices_m) || !all_finite(saved.vertex_velocity_m_per_s) ||
        !finite(saved.velocity_m_per_s) || !finite(saved.arc_centre_m)) {
      refuse(fmt::format("revolved wall {} is not finite", w));
    }
    if (std::any_of(saved.vertices_m.begin(), saved.vertices_m.end(),
                    [](const Vec2 v) { return v.x < 0.0; })) {
      refuse(fmt::format("revolved wall {} has a vertex at rho < 0", w));
    }
  }
  if (state.pair_turns.size() != state.pair_springs_N.size()) {
    refuse("its pair springs and turns have different lengths");
  }
  if (!all_finite(state.pair_springs_N) || !all_finite(state.plane_wall_springs_N) ||
      !all_finite(state.revolved_wall_springs_N)) {
    refuse("a contact spring is not finite");
  }
}

}  // namespace

SphereSystemState SphereSystem::capture_state() const {
  if (lists_stale_ || changed_since_build_) {
    throw InputError(
        "SphereSystem::capture_state: the state must be taken right after a list rebuild "
        "(call rebuild_lists() first): a resumed run rebuilds its lists and must meet the "
        "same ones");
  }
  SphereSystemState state;
  state.time_s = time_s_;
  state.time_step_s = settings_.time_step_s;
  state.neighbour_skin_m = settings_.neighbour_skin_m;
  state.id = spheres_.id;
  state.position_m = spheres_.position_m;
  state.velocity_m_per_s = spheres_.velocity_m_per_s;
  state.angular_velocity_rad_per_s = spheres_.angular_velocity_rad_per_s;
  state.force_N = spheres_.force_N;
  state.torque_N_m = spheres_.torque_N_m;
  state.radius_m = spheres_.radius_m;
  state.material = spheres_.material;
  for (const PlaneWall& w : walls_) state.plane_walls.push_back({w.point_m, w.velocity_m_per_s});
  for (const RevolvedWall& w : revolved_walls_) {
    state.revolved_walls.push_back(
        {w.profile.shape == WallShape::arc ? std::vector<Vec2>{} : w.profile.vertices_m,
         w.profile.vertex_velocity_m_per_s, w.profile.velocity_m_per_s, w.profile.arc.centre_m});
  }
  state.pair_springs_N = pairs_.shear_N;
  state.pair_turns = pairs_.turns;
  state.plane_wall_springs_N = wall_contacts_.shear_N;
  state.revolved_wall_springs_N = revolved_contacts_.shear_N;
  return state;
}

void SphereSystem::restore_state(const SphereSystemState& state) {
  check_fits(state, spheres_.size(), materials_.size(), walls_, revolved_walls_);
  // Built on a copy and swapped in at the end: a refused state leaves the system as it was.
  SphereSystem restored = *this;
  SphereStore spheres;
  for (std::size_t k = 0; k < state.n_spheres(); ++k) {
    const MaterialIndex m = state.material[k];
    // The mass and inertia from the radius and density, as add_sphere computes them.
    (void)spheres.add(state.position_m[k], state.radius_m[k], materials_[m].density_kg_per_m3, m,
                      state.velocity_m_per_s[k], state.angular_velocity_rad_per_s[k]);
    spheres.force_N[k] = state.force_N[k];
    spheres.torque_N_m[k] = state.torque_N_m[k];
  }
  spheres.id = state.id;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    spheres.index_of_id[spheres.id[k]] = static_cast<std::uint32_t>(k);
  }
  restored.spheres_ = std::move(spheres);
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    restored.walls_[w].point_m = state.plane_walls[w].point_m;
    restored.walls_[w].velocity_m_per_s = state.plane_walls[w].velocity_m_per_s;
  }
  for (std::size_t w = 0; w < revolved_walls_.size(); ++w) {
    const RevolvedWallState& saved = state.revolved_walls[w];
    Wall& profile = restored.revolved_walls_[w].profile;
    if (profile.shape != WallShape::arc) profile.vertices_m = saved.vertices_m;
    profile.vertex_velocity_m_per_s = saved.vertex_velocity_m_per_s;
    profile.velocity_m_per_s = saved.velocity_m_per_s;
    profile.arc.centre_m = saved.arc_centre_m;
  }
  restored.settings_.time_step_s = state.time_step_s;
  restored.settings_.neighbour_skin_m = state.neighbour_skin_m;
  restored.time_s_ = state.time_s;
  // No history to carry: the springs come from the state.
  restored.pairs_ = {};
  restored.wall_contacts_ = {};
  restored.revolved_contacts_ = {};
  restored.rebuild_lists();
  // Taken right after a rebuild, the spheres were in the sector and in the grid's order, so
  // the rebuild neither wraps nor reorders them and lists the same entries.
  if (restored.spheres_.id != state.id) {
    refuse("the rebuild reordered the spheres (the state was not taken right after a rebuild)");
  }
  if (restored.pairs_.n_entries() != state.pair_springs_N.size() ||
      restored.pairs_.turns != state.pair_turns ||
      restored.wall_contacts_.n_entries() != state.plane_wall_springs_N.size() ||
      restored.revolved_contacts_.n_entries() != state.revolved_wall_springs_N.size()) {
    refuse(
        "the saved contact springs do not match the lists rebuilt from the saved positions "
        "(another state, or other settings)");
  }
  restored.pairs_.shear_N = state.pair_springs_N;
  restored.wall_contacts_.shear_N = state.plane_wall_springs_N;
  restored.revolved_contacts_.shear_N = state.revolved_wall_springs_N;
  *this = std::move(restored);
}

}  // namespace hgmf::dem
