#include "dem/spheres/sphere_system.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "core/errors.hpp"
#include "dem/spheres/sphere_force_stage.hpp"

namespace hgmf::dem {

namespace {
bool finite(const Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

SphereSystem::SphereSystem(const SphereSettings& settings) : settings_(settings) {}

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
  walls_.push_back(wall);
  table_stale_ = true;
  lists_stale_ = true;
  return walls_.size() - 1;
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
    for (const PlaneWall& w : walls_) {
      max_stiffness = std::max(
          max_stiffness,
          hertz ? hertz_stiffness(sphere_hertz_wall_params(a, w.material, settings_.damping),
                                  min_radius)
                : linear_stiffness(sphere_linear_wall_params(a, w.material, settings_.damping)));
    }
  }
  return safety * std::sqrt(min_mass / max_stiffness);
}

void SphereSystem::prepare_first_step() {
  if (table_stale_) {
    std::vector<SphereWallMaterial> wall_materials;
    for (const PlaneWall& w : walls_) wall_materials.push_back(w.material);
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

void SphereSystem::rebuild_lists() {
  if (spheres_.size() == 0) throw InputError("SphereSystem::rebuild_lists: no spheres");
  prepare_first_step();
  const double skin = settings_.neighbour_skin_m;
  const double max_radius = *std::max_element(spheres_.radius_m.begin(), spheres_.radius_m.end());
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
  build_sphere_pair_list(spheres_, grid_, skin, new_pairs);
  transfer_sphere_pair_history(pairs_, old_ids, spheres_, new_pairs);
  pairs_ = std::move(new_pairs);
  SphereWallList new_walls;
  build_sphere_wall_list(spheres_, walls_, skin, new_walls);
  transfer_sphere_wall_history(wall_contacts_, old_ids, spheres_, new_walls);
  wall_contacts_ = std::move(new_walls);
  spheres_.position_at_build_m = spheres_.position_m;
  wall_point_at_build_m_.clear();
  for (const PlaneWall& w : walls_) wall_point_at_build_m_.push_back(w.point_m);
  max_displacement_m_ = 0.0;
  lists_stale_ = false;
  ++n_list_builds_;
}

void SphereSystem::step(const std::size_t n_steps) {
  if (spheres_.size() == 0) throw InputError("SphereSystem::step: no spheres");
  prepare_first_step();
  const int threads = spheres_.size() < settings_.min_spheres_for_threads ? 1
                      : settings_.n_threads > 0                           ? settings_.n_threads
                                                                          : omp_get_max_threads();
  for (std::size_t s = 0; s < n_steps; ++s) {
    if (table_stale_) prepare_first_step();
    const double dt = settings_.time_step_s;
    const double skin = settings_.neighbour_skin_m;
    // A list stays valid while no gap can have closed by a skin: two spheres approach by at
    // most twice the largest displacement, a sphere and a plane by its displacement plus
    // the plane's along its normal.
    double wall_displacement = 0.0;
    for (std::size_t w = 0; w < walls_.size() && w < wall_point_at_build_m_.size(); ++w) {
      wall_displacement = std::max(
          wall_displacement,
          std::abs(dot(walls_[w].point_m - wall_point_at_build_m_[w], walls_[w].unit_normal)));
    }
    if (lists_stale_ || wall_point_at_build_m_.size() != walls_.size() ||
        2.0 * max_displacement_m_ >= skin || max_displacement_m_ + wall_displacement >= skin) {
      rebuild_lists();
    }
    const double max_displacement2 = step_sphere_forces_and_motion(
        settings_.contact_model, table_,
        {settings_.gravity_m_per_s2, settings_.damping.local_damping, dt}, threads, walls_,
        spheres_, pairs_, wall_contacts_);
    max_displacement_m_ = std::sqrt(max_displacement2);
    for (PlaneWall& w : walls_) w.point_m += dt * w.velocity_m_per_s;
    time_s_ += dt;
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
