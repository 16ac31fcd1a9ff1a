#include "dem/spheres/sphere_system.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "core/errors.hpp"
#include "core/thread_count.hpp"
#include "dem/spheres/sphere_force_stage.hpp"

namespace hgmf::dem {

namespace {
bool finite(const Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// What locates a profile: its vertices, or an arc's centre.
std::vector<Vec2> profile_points(const Wall& profile) {
  return profile.shape == WallShape::arc ? std::vector<Vec2>{profile.arc.centre_m}
                                         : profile.vertices_m;
}
}  // namespace

SphereSystem::SphereSystem(const SphereSettings& settings) : settings_(settings) {
  if (settings_.periodic_sector_rad != 0.0) {
    sector_ = make_periodic_sector(settings_.periodic_sector_rad);
  }
}

MaterialIndex SphereSystem::add_material(const SphereMaterial& material) {
  validate(material);
  materials_.push_back(material);
  table_stale_ = true;
  return static_cast<MaterialIndex>(materials_.size() - 1);
}

ParticleId SphereSystem::add_sphere(const Vec3 position_m, const double radius_m,
                                    const MaterialIndex material, const Vec3 velocity_m_per_s,
                                    const Vec3 angular_velocity_rad_per_s) {
  if (material >= materials_.size()) throw InputError("add_sphere: unknown material index");
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    throw InputError("add_sphere: the radius must be positive and finite");
  }
  if (!finite(position_m) || !finite(velocity_m_per_s) || !finite(angular_velocity_rad_per_s)) {
    throw InputError("add_sphere: the position and velocities must be finite");
  }
  lists_stale_ = true;
  return spheres_.add(position_m, radius_m, materials_[material].density_kg_per_m3, material,
                      velocity_m_per_s, angular_velocity_rad_per_s);
}

std::size_t SphereSystem::add_wall(const PlaneWall& wall) {
  validate(wall.material);
  // A turn about the axis maps a plane onto itself only if it is normal to the axis.
  if (sector_ && (wall.unit_normal.x != 0.0 || wall.unit_normal.z != 0.0)) {
    throw InputError(
        "add_wall: in a periodic sector a plane wall must be normal to the axis (y); use a "
        "revolved wall");
  }
  walls_.push_back(wall);
  table_stale_ = true;
  lists_stale_ = true;
  return walls_.size() - 1;
}

std::size_t SphereSystem::add_revolved_wall(const RevolvedWall& wall) {
  // Checked again: a RevolvedWall is a plain struct the caller may have edited.
  revolved_walls_.push_back(
      make_revolved_wall(wall.profile, wall.material, wall.profile.particle_side));
  table_stale_ = true;
  lists_stale_ = true;
  return revolved_walls_.size() - 1;
}

void SphereSystem::set_revolved_wall_vertices(const std::size_t wall,
                                              const std::span<const Vec2> vertices_m,
                                              const std::span<const Vec2> velocities_m_per_s) {
  if (wall >= revolved_walls_.size()) throw InputError("set_revolved_wall_vertices: no such wall");
  Wall& profile = revolved_walls_[wall].profile;
  if (profile.drive != WallDrive::external || profile.shape != WallShape::polyline) {
    throw InputError("set_revolved_wall_vertices: the wall is not an external polyline");
  }
  if (vertices_m.size() != profile.vertices_m.size() ||
      velocities_m_per_s.size() != profile.vertices_m.size()) {
    throw InputError("set_revolved_wall_vertices: the vertex count must stay the profile's");
  }
  for (const Vec2 v : vertices_m) {
    if (!(v.x >= 0.0) || !std::isfinite(v.y)) {
      throw InputError("set_revolved_wall_vertices: vertices must be finite, at rho >= 0");
    }
  }
  changed_since_build_ = true;
  profile.vertices_m.assign(vertices_m.begin(), vertices_m.end());
  profile.vertex_velocity_m_per_s.assign(velocities_m_per_s.begin(), velocities_m_per_s.end());
}

double SphereSystem::recommended_time_step_s(const double safety) const {
  if (spheres_.size() == 0) throw InputError("recommended_time_step_s: no spheres");
  const double min_mass = *std::min_element(spheres_.mass_kg.begin(), spheres_.mass_kg.end());
  const double min_radius = *std::min_element(spheres_.radius_m.begin(), spheres_.radius_m.end());
  const bool hertz = std::holds_alternative<HertzMindlinModel>(settings_.contact_model);
  const double reference_overlap = 0.01 * min_radius;
  // The tangent stiffnesses dFn/d delta = 2 E* sqrt(R* delta) and kt = 8 G* sqrt(R* delta).
  const auto hertz_stiffness = [&](const HertzMindlinParams& params, const double radius) {
    const double half_width = std::sqrt(radius * reference_overlap);
    return std::max(2.0 * params.effective_modulus_Pa, 8.0 * params.effective_shear_modulus_Pa) *
           half_width;
  };
  const auto linear_stiffness = [](const LinearContactParams& params) {
    return std::max(params.normal_stiffness_N_per_m2, params.shear_stiffness_N_per_m2);
  };
  double max_stiffness = 0.0;
  for (const SphereMaterial& a : materials_) {
    for (const SphereMaterial& b : materials_) {
      max_stiffness = std::max(
          max_stiffness,
          hertz ? hertz_stiffness(sphere_hertz_pair_params(a, b, settings_.damping), min_radius)
                : linear_stiffness(sphere_linear_pair_params(a, b, settings_.damping)));
    }
    const auto wall_stiffness = [&](const SphereWallMaterial& wall) {
      return hertz
                 ? hertz_stiffness(sphere_hertz_wall_params(a, wall, settings_.damping), min_radius)
                 : linear_stiffness(sphere_linear_wall_params(a, wall, settings_.damping));
    };
    for (const PlaneWall& w : walls_) {
      max_stiffness = std::max(max_stiffness, wall_stiffness(w.material));
    }
    for (const RevolvedWall& w : revolved_walls_) {
      max_stiffness = std::max(max_stiffness, wall_stiffness(w.material));
    }
  }
  return safety * std::sqrt(min_mass / max_stiffness);
}

void SphereSystem::prepare_first_step() {
  if (table_stale_) {
    std::vector<SphereWallMaterial> wall_materials;
    for (const PlaneWall& w : walls_) wall_materials.push_back(w.material);
    for (const RevolvedWall& w : revolved_walls_) wall_materials.push_back(w.material);
    table_ = make_sphere_contact_table(materials_, wall_materials, settings_.damping);
    table_stale_ = false;
  }
  if (settings_.time_step_s <= 0.0) {
    if (!(settings_.time_step_safety > 0.0 && settings_.time_step_safety <= 1.0)) {
      throw InputError(
          fmt::format("sphere DEM settings: the time-step safety must be in (0, 1], "
                      "got {}",
                      settings_.time_step_safety));
    }
    settings_.time_step_s = recommended_time_step_s(settings_.time_step_safety);
  }
  if (settings_.neighbour_skin_m <= 0.0 && spheres_.size() > 0) {
    settings_.neighbour_skin_m =
        0.4 * *std::min_element(spheres_.radius_m.begin(), spheres_.radius_m.end());
  }
}

void SphereSystem::wrap_into_sector() {
  const PeriodicSector& sector = *sector_;
  std::vector<std::int8_t> wraps(spheres_.size(), 0);
  bool any = false;
  for (std::size_t p = 0; p < spheres_.size(); ++p) {
    const int w = turns_into_sector(sector, spheres_.position_m[p]);
    if (w == 0) continue;
    const AxialTurn turn = sector.turn(w);
    spheres_.position_m[p] = turn(spheres_.position_m[p]);
    spheres_.velocity_m_per_s[p] = turn(spheres_.velocity_m_per_s[p]);
    spheres_.angular_velocity_rad_per_s[p] = turn(spheres_.angular_velocity_rad_per_s[p]);
    wraps[p] = static_cast<std::int8_t>(w);
    any = true;
  }
  // The old lists' entries index the spheres as they stand (spheres added since the last
  // build come after them), so every entry finds its spheres' wraps.
  if (!any) return;
  SphereWallList* const wall_lists[] = {&wall_contacts_, &revolved_contacts_};
  turn_history_with_wraps(sector, wraps, pairs_, wall_lists);
}

void SphereSystem::rebuild_lists() {
  if (spheres_.size() == 0) throw InputError("SphereSystem::rebuild_lists: no spheres");
  prepare_first_step();
  const double skin = settings_.neighbour_skin_m;
  const double max_radius = *std::max_element(spheres_.radius_m.begin(), spheres_.radius_m.end());
  const PeriodicSector* const sector = sector_ ? &*sector_ : nullptr;
  if (sector != nullptr) wrap_into_sector();
  const std::vector<ParticleId> old_ids = spheres_.id;
  build_sphere_cell_grid(spheres_.position_m, 2.0 * max_radius + skin, grid_);
  if (settings_.reorder_for_locality) {
    // New index k holds the sphere listed k-th by the grid: a cell's spheres become a
    // contiguous run of indices, so neighbours are near each other in memory.
    const std::vector<std::uint32_t> new_to_old = grid_.spheres;
    spheres_.permute(new_to_old);
    for (std::size_t k = 0; k < grid_.spheres.size(); ++k) {
      grid_.spheres[k] = static_cast<std::uint32_t>(k);
    }
  }
  SpherePairList new_pairs;
  if (sector != nullptr) {
    // The images of the spheres near a face join the search, binned with the spheres.
    make_sector_images(*sector, spheres_.position_m, 2.0 * max_radius + skin, images_);
    build_sphere_cell_grid(images_.position_m, 2.0 * max_radius + skin, grid_);
    build_sphere_pair_list(spheres_, grid_, skin, new_pairs, sector, &images_);
  } else {
    build_sphere_pair_list(spheres_, grid_, skin, new_pairs);
  }
  transfer_sphere_pair_history(pairs_, old_ids, spheres_, new_pairs, sector);
  pairs_ = std::move(new_pairs);
  SphereWallList new_walls;
  build_sphere_wall_list(spheres_, walls_, skin, new_walls);
  transfer_sphere_wall_history(wall_contacts_, old_ids, spheres_, new_walls);
  wall_contacts_ = std::move(new_walls);
  SphereWallList new_revolved;
  build_sphere_revolved_wall_list(spheres_, revolved_walls_, skin, new_revolved);
  transfer_sphere_wall_history(revolved_contacts_, old_ids, spheres_, new_revolved);
  revolved_contacts_ = std::move(new_revolved);
  spheres_.position_at_build_m = spheres_.position_m;
  wall_point_at_build_m_.clear();
  for (const PlaneWall& w : walls_) wall_point_at_build_m_.push_back(w.point_m);
  profile_at_build_m_.clear();
  for (const RevolvedWall& w : revolved_walls_) {
    profile_at_build_m_.push_back(profile_points(w.profile));
  }
  max_displacement_m_ = 0.0;
  lists_stale_ = false;
  changed_since_build_ = false;
  ++n_list_builds_;
}

double SphereSystem::wall_displacement_since_build_m() const {
  // A sphere and a plane approach by at most the plane's move along its normal; a sphere
  // and a revolved wall by at most the largest move of a profile vertex (the profile between
  // two vertices moves by no more than they do).
  double displacement = 0.0;
  for (std::size_t w = 0; w < walls_.size() && w < wall_point_at_build_m_.size(); ++w) {
    displacement = std::max(
        displacement,
        std::abs(dot(walls_[w].point_m - wall_point_at_build_m_[w], walls_[w].unit_normal)));
  }
  for (std::size_t w = 0; w < revolved_walls_.size() && w < profile_at_build_m_.size(); ++w) {
    const std::vector<Vec2> now = profile_points(revolved_walls_[w].profile);
    for (std::size_t k = 0; k < now.size() && k < profile_at_build_m_[w].size(); ++k) {
      displacement = std::max(displacement, norm(now[k] - profile_at_build_m_[w][k]));
    }
  }
  return displacement;
}

void SphereSystem::step(const std::size_t n_steps) {
  if (spheres_.size() == 0) throw InputError("SphereSystem::step: no spheres");
  prepare_first_step();
  const int threads = spheres_.size() < settings_.min_spheres_for_threads
                          ? 1
                          : resolved_thread_count(settings_.n_threads);
  const PeriodicSector* const sector = sector_ ? &*sector_ : nullptr;
  for (std::size_t s = 0; s < n_steps; ++s) {
    if (table_stale_) prepare_first_step();
    const double dt = settings_.time_step_s;
    const double skin = settings_.neighbour_skin_m;
    // A list stays valid while no gap can have closed by a skin: two spheres approach by at
    // most twice the largest displacement, a sphere and a wall by its displacement plus the
    // wall's.
    if (lists_stale_ || wall_point_at_build_m_.size() != walls_.size() ||
        profile_at_build_m_.size() != revolved_walls_.size() || 2.0 * max_displacement_m_ >= skin ||
        max_displacement_m_ + wall_displacement_since_build_m() >= skin) {
      rebuild_lists();
    }
    for (RevolvedWall& w : revolved_walls_) update_wall_velocity(w.profile);
    const double max_displacement2 = step_sphere_forces_and_motion(
        settings_.contact_model, table_,
        {settings_.gravity_m_per_s2, settings_.damping.local_damping, dt},
        settings_.local_damping_frame, threads, sector, {walls_, revolved_walls_}, spheres_,
        {pairs_, wall_contacts_, revolved_contacts_});
    max_displacement_m_ = std::sqrt(max_displacement2);
    for (PlaneWall& w : walls_) w.point_m += dt * w.velocity_m_per_s;
    for (RevolvedWall& w : revolved_walls_) advance_rigid_wall(w.profile, dt);
    time_s_ += dt;
    changed_since_build_ = true;
    if (!std::isfinite(max_displacement_m_)) {
      throw RunError(
          fmt::format("sphere DEM diverged (non-finite sphere position) at t = {} s", time_s_));
    }
  }
}

double SphereSystem::kinetic_energy_J() const {
  double energy = 0.0;
  for (std::size_t p = 0; p < spheres_.size(); ++p) {
    energy +=
        0.5 * spheres_.mass_kg[p] * norm2(spheres_.velocity_m_per_s[p]) +
        0.5 / spheres_.inv_inertia_per_kg_m2[p] * norm2(spheres_.angular_velocity_rad_per_s[p]);
  }
  return energy;
}

}  // namespace hgmf::dem
