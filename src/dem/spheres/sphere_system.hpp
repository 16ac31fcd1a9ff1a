#pragma once
// The 3D DEM of spheres: the composition of its stages into one step(), as DemSystem is for
// the 2D slice:
//   cell grid -> Verlet lists with a skin (when stale, history carried by id) -> pair and
//   wall contacts -> gather and integrate (leapfrog, local damping) -> wall motion.
// The contact laws, the damping and the integrator are the 2D engine's own text, templated
// on the vector type (contact_law.hpp, contact_history.hpp, damping.hpp, integrator.hpp).
// Units are 3D: N, N/m, kg (docs/dem.md, "Sphere engine").  Walls are infinite planes
// (plane_wall.hpp) and surfaces of revolution about the y axis (revolved_wall.hpp); the
// spheres may fill a sector 0 <= phi < Theta with rotational periodic faces
// (periodic_sector.hpp), brought back into it at each list rebuild.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "dem/contact_law.hpp"
#include "dem/damping.hpp"
#include "dem/spheres/cylindrical_damping.hpp"
#include "dem/spheres/periodic_sector.hpp"
#include "dem/spheres/plane_wall.hpp"
#include "dem/spheres/revolved_wall.hpp"
#include "dem/spheres/sphere_cell_grid.hpp"
#include "dem/spheres/sphere_contact_lists.hpp"
#include "dem/spheres/sphere_contact_parameters.hpp"
#include "dem/spheres/sphere_material.hpp"
#include "dem/spheres/sphere_store.hpp"
#include "dem/spheres/sphere_system_state.hpp"

namespace hgmf::dem {

/// The sphere system's settings.  No case key reads them yet; the physical ones have no
/// default (the caller sets them), the numerical knobs keep theirs.
struct SphereSettings {
  ContactModel contact_model = LinearModel{};
  DampingParams damping{};
  /// The components local damping acts on: PFC's Cartesian x, y, z, or (radial, axial,
  /// hoop) at each sphere's azimuth, which a turn about the chamber's axis keeps
  /// (cylindrical_damping.hpp).
  LocalDampingFrame local_damping_frame = LocalDampingFrame::cartesian;
  Vec3 gravity_m_per_s2{};
  /// [s]; 0 chooses recommended_time_step_s(time_step_safety) at the first step.
  double time_step_s = 0.0;
  double time_step_safety{};  ///< time step over sqrt(m_min / k_max), in (0, 1]
  /// Verlet skin [m]: pairs with a gap below it are listed.  0 picks 0.4 x the smallest
  /// radius at the first list build (as in 2D).
  double neighbour_skin_m = 0.0;
  /// Sort the spheres along the cell grid at each list build (memory locality): sphere
  /// indices change then, ids do not (SphereStore::index_of_id).
  bool reorder_for_locality = true;
  /// OpenMP threads; 0 = the OpenMP default.  Results do not depend on it.
  int n_threads = 0;
  /// Below this many spheres a step runs on one thread: a step synchronises the threads
  /// three times, which a small system does not repay (on a loaded machine a descheduled
  /// thread stalls every barrier).  The 2D engine's threshold (DemSettings); results are the
  /// same either way.
  std::size_t min_spheres_for_threads = 8000;
  /// Theta [rad] of a sector 0 <= phi < Theta about the y axis with rotational periodic
  /// faces, in (0, pi]; 0: no periodic faces.
  double periodic_sector_rad = 0.0;
};

class SphereSystem {
 public:
  /// Throws InputError for a periodic sector angle outside (0, pi] (other than 0).
  explicit SphereSystem(const SphereSettings& settings);

  /// Throws ParameterError<MaterialField> for an invalid material.
  MaterialIndex add_material(const SphereMaterial& material);
  [[nodiscard]] const std::vector<SphereMaterial>& materials() const noexcept { return materials_; }
  /// Replaces a material (a calibration's trial stiffness); the contact table is rebuilt at
  /// the next step.  Throws ParameterError<MaterialField> for an invalid material.
  void set_material(const MaterialIndex index, const SphereMaterial& material) {
    validate(material);
    materials_.at(index) = material;
    table_stale_ = true;
  }

  /// Throws InputError for an unknown material, a radius <= 0 or a non-finite state.
  ParticleId add_sphere(Vec3 position_m, double radius_m, MaterialIndex material,
                        Vec3 velocity_m_per_s = {}, Vec3 angular_velocity_rad_per_s = {});
  /// Throws ParameterError<MaterialField> for an invalid wall material, InputError for a
  /// plane not normal to the axis in a periodic sector (a turn would not map it onto itself).
  std::size_t add_wall(const PlaneWall& wall);
  [[nodiscard]] std::span<const PlaneWall> walls() const noexcept { return walls_; }
  /// Write access to a plane wall's motion (point, velocity), as a generation's platen needs;
  /// a move is seen by the lists' validity check.  Its material is not to change.
  [[nodiscard]] PlaneWall& edit_wall(const std::size_t wall) { return walls_.at(wall); }
  /// A wall of revolution (make_revolved_wall checked it).
  std::size_t add_revolved_wall(const RevolvedWall& wall);
  [[nodiscard]] std::span<const RevolvedWall> revolved_walls() const noexcept {
    return revolved_walls_;
  }
  /// Sets an external revolved wall's profile vertices (rho, y) and their velocities, as the
  /// coupled run does for the 2D sheet wall.  Throws InputError for another drive, a count
  /// that is not the profile's or a vertex at rho < 0.
  void set_revolved_wall_vertices(std::size_t wall, std::span<const Vec2> vertices_m,
                                  std::span<const Vec2> velocities_m_per_s);
  /// The periodic sector, if the settings ask for one.
  [[nodiscard]] const std::optional<PeriodicSector>& periodic_sector() const noexcept {
    return sector_;
  }

  /// Advances n_steps time steps.  Throws InputError without spheres, RunError when a
  /// position becomes non-finite (the state of that step is kept).
  void step(std::size_t n_steps = 1);

  [[nodiscard]] const SphereStore& spheres() const noexcept { return spheres_; }
  /// Write access to the spheres' state.  Marks the lists stale: the next step rebuilds
  /// them (the springs are carried over by id).
  [[nodiscard]] SphereStore& edit_spheres() noexcept {
    lists_stale_ = true;
    return spheres_;
  }
  [[nodiscard]] const SpherePairList& pair_contacts() const noexcept { return pairs_; }
  [[nodiscard]] const SphereWallList& wall_contacts() const noexcept { return wall_contacts_; }
  [[nodiscard]] const SphereWallList& revolved_wall_contacts() const noexcept {
    return revolved_contacts_;
  }

  [[nodiscard]] double time_s() const noexcept { return time_s_; }
  [[nodiscard]] double time_step_s() const noexcept { return settings_.time_step_s; }
  void set_time_step(double time_step_s) noexcept { settings_.time_step_s = time_step_s; }
  void set_n_threads(int n_threads) noexcept { settings_.n_threads = n_threads; }
  [[nodiscard]] const SphereSettings& settings() const noexcept { return settings_; }
  /// New damping (the contact table is rebuilt at the next step).
  void set_damping(const DampingParams& damping) noexcept {
    settings_.damping = damping;
    table_stale_ = true;
  }
  [[nodiscard]] double neighbour_skin_m() const noexcept { return settings_.neighbour_skin_m; }
  [[nodiscard]] std::size_t n_list_builds() const noexcept { return n_list_builds_; }

  /// safety x sqrt(m_min / k_max): the stiffest contact stiffness (pairs and walls, normal
  /// or shear) against the lightest sphere; a Hertz contact counts its tangent stiffness at
  /// an overlap of 1 % of the smallest radius (as in 2D).  [s]
  [[nodiscard]] double recommended_time_step_s(double safety) const;

  /// Kinetic energy (translation + rotation) with the leapfrog's half-step velocities [J].
  [[nodiscard]] double kinetic_energy_J() const;

  /// Rebuilds the lists now, keeping the contacts' springs; in a periodic sector it first
  /// brings every sphere back into the sector.  Throws RunError where a sphere is within
  /// reach of its own image.
  void rebuild_lists();

  /// The state to resume from (sphere_system_state.hpp).  Throws InputError unless it is
  /// taken right after a list rebuild, before any step or profile change (call
  /// rebuild_lists() first): the
  /// restore rebuilds the lists, and only then does the resumed run meet the same lists.
  [[nodiscard]] SphereSystemState capture_state() const;
  /// Puts a captured state into a system built with the same settings, materials and walls
  /// (holding no spheres, or as many as the state), then rebuilds the lists and gives the
  /// springs back: stepping on gives the bits of the run it was captured from.  Throws
  /// InputError, naming what differs, for a state of another system (sphere count, wall
  /// counts, a profile's vertex count, unknown materials, ids that are not a permutation) or
  /// values no run writes (non-finite, a radius or time step <= 0), and when the rebuilt
  /// lists do not have the saved entries; the system is then left as it was.
  void restore_state(const SphereSystemState& state);

 private:
  void prepare_first_step();
  void wrap_into_sector();
  [[nodiscard]] double wall_displacement_since_build_m() const;

  SphereSettings settings_;
  std::vector<SphereMaterial> materials_;
  SphereContactTable table_;
  bool table_stale_ = true;
  SphereStore spheres_;
  std::vector<PlaneWall> walls_;
  std::vector<Vec3> wall_point_at_build_m_;
  std::vector<RevolvedWall> revolved_walls_;
  std::vector<std::vector<Vec2>> profile_at_build_m_;  ///< vertices (an arc: its centre)
  std::optional<PeriodicSector> sector_;
  SectorImages images_;
  SphereCellGrid grid_;
  SpherePairList pairs_;
  SphereWallList wall_contacts_;
  SphereWallList revolved_contacts_;
  bool lists_stale_ = true;
  double max_displacement_m_ = 0.0;
  double time_s_ = 0.0;
  std::size_t n_list_builds_ = 0;
  /// A step or a profile set since the last list build (capture_state refuses then).
  bool changed_since_build_ = true;
};

}  // namespace hgmf::dem
