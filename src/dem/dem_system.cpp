#include "dem/dem_system.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/thread_count.hpp"
#include "dem/force_stage.hpp"

namespace hgmf::dem {

double estimated_bytes_per_particle() noexcept {
  // Peak resident memory of `hgmf run` rises by 0.6 - 1.2 kB per particle (the small
  // coupled case with 2,032, 8,288 and 23,272 particles: 34.6, 38.5, 56.2 MB; docs/dem.md,
  // "Memory"); the vectors grow by doubling, so a bed just past a doubling holds up to
  // twice its need.  1.5 kB covers that with the stage files' text buffers.
  return 1500.0;
}

void validate(const DemSettings& settings) {
  using Field = DemSettingsField;
  const auto require = [](const bool ok, const Field field, const std::string& what) {
    if (!ok) throw ParameterError<Field>(field, what);
  };
  const DampingParams& damping = settings.damping;
  require(damping.local_damping >= 0.0 && damping.local_damping < 1.0, Field::local_damping,
          fmt::format("the local damping must be in [0, 1), got {}", damping.local_damping));
  require(damping.normal_damping_ratio >= 0.0 && damping.normal_damping_ratio < 1.0,
          Field::normal_damping_ratio,
          fmt::format("the normal damping ratio must be in [0, 1), got {}",
                      damping.normal_damping_ratio));
  require(damping.shear_damping_ratio >= 0.0 && damping.shear_damping_ratio < 1.0,
          Field::shear_damping_ratio,
          fmt::format("the shear damping ratio must be in [0, 1), got {}",
                      damping.shear_damping_ratio));
  require(std::isfinite(settings.gravity_m_per_s2.x) && std::isfinite(settings.gravity_m_per_s2.y),
          Field::gravity, "the gravity is not finite");
  require(settings.time_step_safety > 0.0 && settings.time_step_safety <= 1.0,
          Field::time_step_safety,
          fmt::format("the time-step safety must be in (0, 1], got {}", settings.time_step_safety));
}

DemSystem::DemSystem(const DemSettings& settings) : settings_(settings) {}

MaterialIndex DemSystem::add_material(const Material& material) {
  materials_.push_back(material);
  table_stale_ = true;
  return static_cast<MaterialIndex>(materials_.size() - 1);
}

void DemSystem::set_material(const MaterialIndex index, const Material& material) {
  materials_.at(index) = material;
  table_stale_ = true;
}

void DemSystem::set_damping(const DampingParams& damping) {
  settings_.damping = damping;
  table_stale_ = true;
}

ParticleId DemSystem::add_particle(const Vec2 position_m, const double radius_m,
                                   const MaterialIndex material, const Vec2 velocity_m_per_s,
                                   const double spin_rad_per_s) {
  if (material >= materials_.size()) throw InputError("add_particle: unknown material index");
  if (!(radius_m > 0.0)) throw InputError("add_particle: the radius must be positive");
  lists_stale_ = true;
  return particles_.add(position_m, radius_m, materials_[material].density_kg_per_m3, material,
                        velocity_m_per_s, spin_rad_per_s);
}

WallId DemSystem::add_wall(Wall wall) {
  walls_.push_back(std::move(wall));
  lists_stale_ = true;
  return walls_.size() - 1;
}

void DemSystem::remove_wall(const WallId id) {
  walls_.at(id).active = false;
  walls_.at(id).force_N_per_m = {};
  lists_stale_ = true;
}

void DemSystem::set_wall_vertices(const WallId id, const std::span<const Vec2> positions_m,
                                  const std::span<const Vec2> velocities_m_per_s) {
  Wall& target = walls_.at(id);
  if (target.shape != WallShape::polyline || positions_m.size() != target.vertices_m.size() ||
      velocities_m_per_s.size() != target.vertices_m.size()) {
    throw InputError("set_wall_vertices: a polyline wall and one position and velocity per vertex");
  }
  std::copy(positions_m.begin(), positions_m.end(), target.vertices_m.begin());
  std::copy(velocities_m_per_s.begin(), velocities_m_per_s.end(),
            target.vertex_velocity_m_per_s.begin());
}

double DemSystem::recommended_time_step_s(const double safety) const {
  if (particles_.size() == 0) throw InputError("recommended_time_step_s: no particles");
  const double min_mass =
      *std::min_element(particles_.mass_kg_per_m.begin(), particles_.mass_kg_per_m.end());
  const double min_radius =
      *std::min_element(particles_.radius_m.begin(), particles_.radius_m.end());
  double max_stiffness = 0.0;
  const bool hertz = std::holds_alternative<HertzMindlinModel>(settings_.contact_model);
  const double reference_overlap = 0.01 * min_radius;
  const auto hertz_stiffness = [&](const HertzMindlinParams& params, const double radius) {
    const double half_width = std::sqrt(radius * reference_overlap);
    return std::max(2.0 * params.effective_modulus_Pa, 8.0 * params.effective_shear_modulus_Pa) *
           half_width;
  };
  for (const Material& a : materials_) {
    for (const Material& b : materials_) {
      if (hertz) {
        max_stiffness = std::max(
            max_stiffness, hertz_stiffness(hertz_pair_params(a, b, settings_.damping), min_radius));
      } else {
        const LinearContactParams params = linear_pair_params(a, b, settings_.damping);
        max_stiffness = std::max(
            {max_stiffness, params.normal_stiffness_N_per_m2, params.shear_stiffness_N_per_m2});
      }
    }
    for (const Wall& w : walls_) {
      if (!w.active) continue;
      if (hertz) {
        max_stiffness = std::max(
            max_stiffness,
            hertz_stiffness(hertz_wall_params(a, w.material, min_radius, settings_.damping),
                            min_radius));
      } else {
        const LinearContactParams params = linear_wall_params(a, w.material, settings_.damping);
        max_stiffness = std::max(
            {max_stiffness, params.normal_stiffness_N_per_m2, params.shear_stiffness_N_per_m2});
      }
    }
  }
  return safety * std::sqrt(min_mass / max_stiffness);
}

void DemSystem::prepare_first_step() {
  if (table_stale_) {
    table_ = make_contact_parameter_table(materials_, settings_.damping);
    table_stale_ = false;
  }
  if (settings_.time_step_s <= 0.0) {
    // No default safety (DemSettings comes from the case): a zero one would stall.
    if (!(settings_.time_step_safety > 0.0 && settings_.time_step_safety <= 1.0))
      throw InputError(fmt::format("DEM settings: the time-step safety must be in (0, 1], got {}",
                                   settings_.time_step_safety));
    settings_.time_step_s = recommended_time_step_s(settings_.time_step_safety);
  }
  if (settings_.neighbour_skin_m <= 0.0 && particles_.size() > 0) {
    settings_.neighbour_skin_m =
        0.4 * *std::min_element(particles_.radius_m.begin(), particles_.radius_m.end());
  }
}

int DemSystem::step_threads() const {
  return particles_.size() < settings_.min_particles_for_threads
             ? 1
             : resolved_thread_count(settings_.n_threads);
}

void DemSystem::rebuild_lists() {
  // After a step that wrote only the walls' results the store's state is an older step's:
  // the bodies hold the current one.
  if (!everything_written_) publish_particle_state(pairs_, particles_);
  prepare_first_step();
  const int threads = step_threads();
  const double skin = settings_.neighbour_skin_m;
  double max_radius = 0.0;
  for (const double r : particles_.radius_m) max_radius = std::max(max_radius, r);
  const std::vector<ParticleId> old_ids = particles_.id;
  build_cell_grid(particles_.position_m, 2.0 * max_radius + skin, grid_);
  if (settings_.reorder_for_locality) {
    // New index k holds the particle listed k-th by the grid: cells become contiguous
    // runs of indices, so neighbours are near each other in memory.
    const std::vector<std::uint32_t> new_to_old = grid_.particles;
    particles_.permute(new_to_old, threads);
    for (std::size_t k = 0; k < grid_.particles.size(); ++k) {
      grid_.particles[k] = static_cast<std::uint32_t>(k);
    }
  }
  // Built into the spare list, whose arrays keep their capacity from an earlier build.
  build_pair_list(particles_, grid_, skin, spare_pairs_, threads);
  transfer_pair_history(pairs_, old_ids, particles_, spare_pairs_, threads);
  std::swap(pairs_, spare_pairs_);
  // The last step's sums stay what net_particle_force_N_per_m reports until the next step.
  pairs_.chunk_net_force_N_per_m = spare_pairs_.chunk_net_force_N_per_m;
  WallContactList new_walls;
  build_wall_list(particles_, grid_, walls_, skin, new_walls);
  transfer_wall_history(wall_contacts_, old_ids, particles_, new_walls);
  wall_contacts_ = std::move(new_walls);

  particles_.position_at_build_m = particles_.position_m;
  wall_vertices_at_build_.resize(walls_.size());
  arc_centre_at_build_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    wall_vertices_at_build_[w] = walls_[w].vertices_m;
    arc_centre_at_build_[w] = walls_[w].arc.centre_m;
  }
  max_displacement_m_ = 0.0;
  lists_stale_ = false;
  ++n_list_builds_;
}

void DemSystem::rebuild_lists_with_springs(const std::span<const double> pair_springs_N_per_m,
                                           const std::span<const Vec2> wall_springs_N_per_m) {
  rebuild_lists();
  if (pairs_.shear_N_per_m.size() != pair_springs_N_per_m.size() ||
      wall_contacts_.shear_N_per_m.size() != wall_springs_N_per_m.size()) {
    throw InputError(
        "the saved contact springs do not match the neighbour lists rebuilt from the saved "
        "positions (another state)");
  }
  std::copy(pair_springs_N_per_m.begin(), pair_springs_N_per_m.end(), pairs_.shear_N_per_m.begin());
  std::copy(wall_springs_N_per_m.begin(), wall_springs_N_per_m.end(),
            wall_contacts_.shear_N_per_m.begin());
}

double DemSystem::wall_displacement_since_build_m() const {
  double largest2 = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& current = walls_[w];
    if (!current.active) continue;
    if (current.shape == WallShape::arc) {
      largest2 = std::max(largest2, norm2(current.arc.centre_m - arc_centre_at_build_[w]));
      continue;
    }
    const std::vector<Vec2>& reference = wall_vertices_at_build_[w];
    for (std::size_t k = 0; k < current.vertices_m.size(); ++k) {
      largest2 = std::max(largest2, norm2(current.vertices_m[k] - reference[k]));
    }
  }
  return std::sqrt(largest2);
}

void DemSystem::require_everything_written(const char* what) const {
  if (!everything_written_) {
    throw std::logic_error(fmt::format(
        "DemSystem::{} after a step that wrote only the walls' results and the net force "
        "(StepOutput::walls_and_net_force): step once with StepOutput::everything first",
        what));
  }
}

void DemSystem::step(const std::size_t n_steps, const StepOutput output) {
  if (particles_.size() == 0) throw InputError("DemSystem::step: no particles");
  prepare_first_step();
  const int threads = step_threads();
  const double dt = settings_.time_step_s;
  const double skin = settings_.neighbour_skin_m;
  for (std::size_t s = 0; s < n_steps; ++s) {
    if (table_stale_) prepare_first_step();
    // A list stays valid while no pair can have closed its gap by a skin: two particles
    // approach by at most twice the largest displacement, a particle and a wall by the
    // sum of the two largest displacements.
    bool rebuild = lists_stale_ || wall_vertices_at_build_.size() != walls_.size();
    if (!rebuild) {
      rebuild = 2.0 * max_displacement_m_ >= skin ||
                max_displacement_m_ + wall_displacement_since_build_m() >= skin;
    }
    if (rebuild) {
      // The steps since the call began kept the state in the bodies; the rebuild reads the
      // store.
      if (s > 0) publish_particle_state(pairs_, particles_);
      rebuild_lists();
    }
    for (Wall& w : walls_) {
      if (w.active) update_wall_velocity(w);
    }
    const double max_displacement2 = compute_forces_and_integrate(
        settings_.contact_model, table_,
        {settings_.gravity_m_per_s2, settings_.damping.local_damping, dt}, threads,
        s + 1 == n_steps && output == StepOutput::everything, particles_, pairs_, walls_,
        wall_contacts_);
    max_displacement_m_ = std::sqrt(max_displacement2);
    for (Wall& w : walls_) {
      if (w.active) advance_rigid_wall(w, dt);
    }
    time_s_ += dt;
    if (!std::isfinite(max_displacement_m_)) {
      publish_particle_state(pairs_, particles_);
      throw RunError(
          "DEM diverged (non-finite particle position) at t = " + std::to_string(time_s_) + " s");
    }
  }
  if (n_steps > 0) everything_written_ = output == StepOutput::everything;
}

Vec2 DemSystem::net_particle_force_N_per_m() const noexcept {
  Vec2 sum{};
  if (pairs_.chunk_net_force_N_per_m.empty()) {
    for (const Vec2 force : particles_.force_N_per_m) sum += force;
    return sum;
  }
  for (const Vec2 chunk : pairs_.chunk_net_force_N_per_m) sum += chunk;
  return sum;
}

double DemSystem::settling_ratio() const {
  require_everything_written("settling_ratio()");
  double unbalanced = 0.0;
  for (const Vec2 force : particles_.force_N_per_m) unbalanced += norm(force);
  double contact = 0.0;
  std::size_t n_contacts = 0;
  for (std::size_t e = 0; e < pairs_.n_entries(); ++e) {
    if (pairs_.normal_force_N_per_m[e] > 0.0) {
      contact += norm(pairs_.force_N_per_m[e]);
      ++n_contacts;
    }
  }
  for (std::size_t e = 0; e < wall_contacts_.n_entries(); ++e) {
    if (wall_contacts_.normal_force_N_per_m[e] > 0.0) {
      contact += norm(wall_contacts_.force_N_per_m[e]);
      ++n_contacts;
    }
  }
  if (n_contacts == 0 || contact == 0.0) return std::numeric_limits<double>::infinity();
  return (unbalanced / static_cast<double>(particles_.size())) /
         (contact / static_cast<double>(n_contacts));
}

double DemSystem::kinetic_energy_J_per_m() const {
  require_everything_written("kinetic_energy_J_per_m()");
  double energy = 0.0;
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    energy += 0.5 * particles_.mass_kg_per_m[p] * norm2(particles_.velocity_m_per_s[p]) +
              0.5 / particles_.inv_inertia[p] * particles_.spin_rad_per_s[p] *
                  particles_.spin_rad_per_s[p];
  }
  return energy;
}

std::size_t run_until_settled(DemSystem& system, const double ratio, const std::size_t max_steps,
                              const std::size_t check_every) {
  const std::size_t chunk = std::max<std::size_t>(check_every, 1);
  std::size_t steps = 0;
  while (steps < max_steps) {
    const std::size_t n = std::min(chunk, max_steps - steps);
    system.step(n);
    steps += n;
    if (system.settling_ratio() < ratio) break;
  }
  return steps;
}

}  // namespace hgmf::dem
