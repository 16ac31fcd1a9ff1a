#pragma once
// The composition of the DEM stages into one step() (style R3):
//   cell grid -> Verlet lists (when stale) -> pair forces -> wall forces -> gather and
//   integrate -> wall motion.
// Everything a caller needs from outside (adding particles and walls, driving walls,
// setting the deformable polyline's vertices, reading forces) goes through this class.
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "dem/cell_list.hpp"
#include "dem/contact_law.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/damping.hpp"
#include "dem/material.hpp"
#include "dem/neighbour_lists.hpp"
#include "dem/particle_store.hpp"
#include "dem/wall.hpp"

namespace hgmf::dem {

using WallId = std::size_t;

/// The system's settings.  What the case sets has no default (io builds it:
/// bed.contact_model, bed.local_damping, bed.viscous_damping_ratio, bed.gravity,
/// bed.time_step_safety); the numerical knobs below keep theirs.
struct DemSettings {
  ContactModel contact_model = LinearModel{};
  DampingParams damping{};
  Vec2 gravity_m_per_s2{};
  /// [s]; 0 chooses recommended_time_step_s(time_step_safety) at the first step.
  double time_step_s = 0.0;
  double time_step_safety{};  ///< time step over sqrt(m_min / k_max), in (0, 1]
  /// Verlet skin [m]: pairs with a gap below it are listed.  0 picks 0.4 x the smallest
  /// radius at the first list build.
  double neighbour_skin_m = 0.0;
  /// Sort particles along the cell grid at each list build (memory locality).  Particle
  /// indices change then; ids do not.
  bool reorder_for_locality = true;
  /// OpenMP threads; 0 = the OpenMP default.  Results do not depend on it.
  int n_threads = 0;
  /// Below this many particles a step runs on one thread.  A step synchronises the threads
  /// twice; with the SIMD pair loop 8,000 particles take about 0.2 ms a step on one core, so
  /// a smaller bed gains little from threads, and on a loaded machine (a thread descheduled
  /// at each barrier) it loses up to a hundredfold.  Results are the same either way.
  std::size_t min_particles_for_threads = 8000;
};

/// Memory a bed takes per particle in a coupled run [bytes]: the particle store, the
/// neighbour and wall-contact lists with their histories, the cell grid, the checkpoint and
/// the stage files' buffers, measured (docs/dem.md, "Memory").  For estimates before a bed
/// is made (coupling::estimate_bed).
[[nodiscard]] double estimated_bytes_per_particle() noexcept;

/// The fields of DemSettings that come from the case, as validate() names them.
enum class DemSettingsField {
  local_damping,
  normal_damping_ratio,
  shear_damping_ratio,
  gravity,
  time_step_safety,
  count
};

/// Throws ParameterError<DemSettingsField> for a damping outside [0, 1), non-finite gravity
/// or a time-step safety outside (0, 1].
void validate(const DemSettings& settings);

/// What a step() call leaves current after its last step.
enum class StepOutput {
  /// Everything: the particles' state and net forces, the entries' forces, the walls.
  everything,
  /// Only what a coupled run reads after every step: the walls' results (forces, per
  /// segment and per vertex; wall_contacts()) and net_particle_force_N_per_m().  The rest is
  /// not written (5-9 % of a coupled step on one thread, docs/dem.md): until a step with
  /// `everything`, particles(), edit_particles(), pair_contacts(), settling_ratio() and
  /// kinetic_energy_J_per_m() throw std::logic_error rather than answer from an older step.
  walls_and_net_force,
};

class DemSystem {
 public:
  /// The first step throws hgmf::InputError (no key: io validated the case's settings) for
  /// a time-step safety outside (0, 1] when no time step is given.
  explicit DemSystem(const DemSettings& settings = {});

  MaterialIndex add_material(const Material& material);
  /// Changes a material's parameters (calibration runs); takes effect at the next step.
  void set_material(MaterialIndex index, const Material& material);
  [[nodiscard]] const std::vector<Material>& materials() const noexcept { return materials_; }

  ParticleId add_particle(Vec2 position_m, double radius_m, MaterialIndex material,
                          Vec2 velocity_m_per_s = {}, double spin_rad_per_s = 0.0);
  WallId add_wall(Wall wall);
  /// Deactivates a wall (its id stays valid; it exerts no force any more).
  void remove_wall(WallId id);
  [[nodiscard]] Wall& wall(WallId id) { return walls_.at(id); }
  [[nodiscard]] const Wall& wall(WallId id) const { return walls_.at(id); }
  [[nodiscard]] std::span<const Wall> walls() const noexcept { return walls_; }
  [[nodiscard]] std::size_t n_walls() const noexcept { return walls_.size(); }
  /// Sets a deformable (drive = external) polyline wall's vertex positions and velocities
  /// for the next step.  Sizes must match the wall's vertex count.
  void set_wall_vertices(WallId id, std::span<const Vec2> positions_m,
                         std::span<const Vec2> velocities_m_per_s);

  /// Advances n_steps time steps; `output` says what the last one writes (StepOutput).  The
  /// motion is the same bit for bit whatever it writes.
  void step(std::size_t n_steps = 1, StepOutput output = StepOutput::everything);

  /// The particles after the last step (throws std::logic_error after a step that wrote
  /// only StepOutput::walls_and_net_force).
  [[nodiscard]] const ParticleStore& particles() const {
    require_everything_written("particles()");
    return particles_;
  }
  /// The particles' fixed properties (count, radius, mass, inertia, material, id) at any
  /// time; their state and forces may be an earlier step's (particles() is the checked view).
  [[nodiscard]] const ParticleStore& particle_properties() const noexcept { return particles_; }
  /// Write access to the particle state (positions, velocities...).  Marks the neighbour
  /// lists stale, so the next step rebuilds them.
  [[nodiscard]] ParticleStore& edit_particles() {
    require_everything_written("edit_particles()");
    lists_stale_ = true;
    return particles_;
  }
  [[nodiscard]] const PairList& pair_contacts() const {
    require_everything_written("pair_contacts()");
    return pairs_;
  }
  [[nodiscard]] const WallContactList& wall_contacts() const noexcept { return wall_contacts_; }

  [[nodiscard]] double time_s() const noexcept { return time_s_; }
  [[nodiscard]] double time_step_s() const noexcept { return settings_.time_step_s; }
  void set_time_step(double time_step_s) noexcept { settings_.time_step_s = time_step_s; }
  [[nodiscard]] const DemSettings& settings() const noexcept { return settings_; }
  void set_damping(const DampingParams& damping);
  void set_gravity(Vec2 gravity_m_per_s2) noexcept {
    settings_.gravity_m_per_s2 = gravity_m_per_s2;
  }
  void set_n_threads(int n_threads) noexcept { settings_.n_threads = n_threads; }
  [[nodiscard]] double neighbour_skin_m() const noexcept { return settings_.neighbour_skin_m; }
  [[nodiscard]] std::size_t n_list_builds() const noexcept { return n_list_builds_; }

  /// safety x sqrt(m_min / k_max): the stiffest contact stiffness (pairs and walls, normal
  /// or shear) against the lightest particle (a Hertz contact uses its tangent stiffness at
  /// an overlap of 1 % of the smallest radius).  [s]
  [[nodiscard]] double recommended_time_step_s(double safety) const;

  /// The sum of the particles' net forces (contacts, walls and gravity, without the local
  /// damping) at the last step, whatever it wrote [N/m]: summed in
  /// chunks of net_force_chunk particles in index order, then chunk by chunk, by the force
  /// stage, so the same bits for any thread count, and read without touching every
  /// particle's force (which the step's threads have just written).  Before any step, the
  /// sum of particles().force_N_per_m.
  [[nodiscard]] Vec2 net_particle_force_N_per_m() const noexcept;

  /// Settling measure: mean unbalanced force over mean contact force (both over the last
  /// step).  A bed in equilibrium tends to 0; +infinity when there is no contact.
  [[nodiscard]] double settling_ratio() const;

  /// Total kinetic energy per metre of depth (translation + rotation) [J/m], with the
  /// half-step velocities of the leapfrog.
  [[nodiscard]] double kinetic_energy_J_per_m() const;

  /// Rebuilds the neighbour lists now (also reorders the particles if so set).
  void rebuild_lists();

  /// Rebuilds the lists from the current positions and gives their entries the shear springs
  /// (contact history) of a saved state, in list order: what a checkpoint of this system
  /// saved right after its own rebuild at the same positions and walls
  /// (pair_contacts().shear_N_per_m, wall_contacts().shear_N_per_m).  Throws InputError if
  /// the rebuilt lists do not have the saved sizes (another state).
  void rebuild_lists_with_springs(std::span<const double> pair_springs_N_per_m,
                                  std::span<const Vec2> wall_springs_N_per_m);

 private:
  void prepare_first_step();
  /// Throws std::logic_error naming `what` when the last step did not write everything.
  void require_everything_written(const char* what) const;
  /// The threads a step (and a list build) runs on: one for small systems.
  [[nodiscard]] int step_threads() const;
  [[nodiscard]] double wall_displacement_since_build_m() const;

  DemSettings settings_;
  std::vector<Material> materials_;
  ContactParameterTable table_;
  bool table_stale_ = true;
  ParticleStore particles_;
  std::vector<Wall> walls_;
  std::vector<std::vector<Vec2>> wall_vertices_at_build_;
  std::vector<Vec2> arc_centre_at_build_;
  CellGrid grid_;
  PairList pairs_;
  PairList spare_pairs_;  ///< the previous build's list, reused by the next build
  WallContactList wall_contacts_;
  bool lists_stale_ = true;
  /// Whether the last step wrote StepOutput::everything (or none has run).
  bool everything_written_ = true;
  double max_displacement_m_ = 0.0;
  double time_s_ = 0.0;
  std::size_t n_list_builds_ = 0;
};

/// "Run until settled": steps until settling_ratio() < ratio (checked every check_every
/// steps) or max_steps are done.  Returns the steps taken.
std::size_t run_until_settled(DemSystem& system, double ratio, std::size_t max_steps,
                              std::size_t check_every = 100);

}  // namespace hgmf::dem
