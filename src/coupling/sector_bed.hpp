#pragma once
// A sector of spheres as the coupled run's bed (bed_model.hpp; docs/coupling.md, "The
// sector bed"): the round chamber's bed cut to 0 <= phi < Theta about the axis, every tool a
// surface of revolution of the planar slice's own profile (dem/spheres/revolved_wall.hpp).
// The axis is closed either by rotational periodic faces with a frictionless core of radius
// 2 d / Theta (periodic_sector.hpp), or, for the quadrant, by two frictionless mirror planes.
// Its forces are those of the sector's spheres [N]; a sector holds Theta / (2 pi) of the
// round bed, so every ring load is the sector's force times 2 pi / Theta
// (dem/spheres/sector_ring_loads.hpp).
#include <cstddef>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "coupling/bed_model.hpp"
#include "dem/spheres/sector_ring_loads.hpp"
#include "dem/spheres/sphere_system.hpp"

namespace hgmf::coupling {

/// What the sphere bed needs beyond the bed's own parameters (BedParameters: sizes, density,
/// friction, damping, gravity, time-step safety).  No case key sets them yet; the sphere
/// stiffnesses are forces per metre of overlap [N/m], not the planar bed's [N/m^2], and have
/// no default.
struct SectorBedParameters {
  enum class Axis {
    periodic_core,    ///< rotational periodic faces, a frictionless core r = 2 d / Theta
    mirror_quadrant,  ///< Theta = pi / 2 between two frictionless mirror planes
  };
  Axis axis = Axis::periodic_core;
  double sector_angle_rad{};  ///< Theta of the periodic sector, in (0, pi]; the quadrant: unread
  double particle_normal_stiffness_N_per_m{};  ///< body kn (a pair takes two in series)
  double particle_shear_stiffness_N_per_m{};
  /// The tools' stiffness (chamber, core, mirror planes, punch, sheet), with their
  /// frictions from BedParameters as in the slice.
  double wall_normal_stiffness_N_per_m{};
  double wall_shear_stiffness_N_per_m{};
  /// The volume (3D) porosity the under-compaction aims at (BedParameters::generation =
  /// under_compaction); the slice's bed_generation.target_porosity is an area porosity.
  double target_porosity{};
  /// The sphere system's threshold for threads (dem::SphereSettings): a numerical knob.
  std::size_t min_spheres_for_threads = dem::SphereSettings{}.min_spheres_for_threads;

  /// Theta of the bed: sector_angle_rad, or pi / 2 for the quadrant.
  [[nodiscard]] double angle_rad() const noexcept;
};

/// The ring loads the sector's walls take, summed over each group of walls [N]: radial,
/// axial and hoop parts, each scaled by 2 pi / Theta (the hoop part is what the sector
/// leaves unbalanced round the ring; a round bed has none).
struct SectorWallLoads {
  dem::RingLoad punch;
  dem::RingLoad sheet;
  dem::RingLoad chamber;  ///< the chamber wall with the holder's round and face, and the core
  /// The mirror planes' force (the quadrant) scaled as a ring load: x, y, z components.
  Vec3 mirror_planes_N{};
};

class SectorBed final : public BedModel {
 public:
  explicit SectorBed(const dem::SphereSettings& settings) : spheres(settings) {}

  dem::SphereSystem spheres;
  dem::MaterialIndex bed_material = 0;
  double sector_angle_rad = 0.0;  ///< Theta
  double chamber_radius_m = 0.0;
  double core_radius_m = 0.0;  ///< 0 for the quadrant
  /// Revolved walls: the chamber polyline (chamber wall, holder round and face) and the core.
  std::vector<std::size_t> chamber_walls;
  std::vector<std::size_t> mirror_planes;  ///< plane walls (quadrant only)
  std::size_t sheet_wall = 0;              ///< external polyline, vertex k = FE node k
  /// The punch face, a flat external polyline moved here as a rigid body (the sphere system
  /// keeps a rigid wall's velocity fixed once added; the staggered scheme stops the punch).
  std::size_t punch_wall = 0;
  bool has_punch = false;

  /// Puts the punch face at height y_m, from the axis to the chamber wall (once).
  void add_punch(double y_m, const dem::SphereWallMaterial& material);
  /// The punch's height and downward speed [m, m/s], saved in a checkpoint and put back.
  [[nodiscard]] double punch_speed_m_per_s() const noexcept { return punch_speed_m_per_s_; }
  void restore_punch(double y_m, double down_m_per_s);
  /// (2 pi / Theta): the ring load of a unit force of the sector [-].
  [[nodiscard]] double ring_scale() const noexcept;
  [[nodiscard]] SectorWallLoads wall_loads() const;
  /// What the beads themselves carry over the last step, as a ring load [N]: minus the sum
  /// of their net axial force (contacts and gravity) minus their weight, the share of the
  /// local damping and the inertia.  punch - sheet - chamber - this is 0 up to rounding
  /// when every wall's force is counted.
  [[nodiscard]] double carried_by_beads_N() const;

  void step(std::size_t n_steps) override;
  [[nodiscard]] double time_step_s() const override { return spheres.time_step_s(); }
  [[nodiscard]] std::size_t n_particles() const override { return spheres.spheres().size(); }
  [[nodiscard]] double punch_y_m() const override { return punch_y_m_; }
  void set_punch_speed(double down_m_per_s) override { punch_speed_m_per_s_ = down_m_per_s; }
  [[nodiscard]] double punch_mean_stress_Pa() const override;
  void set_sheet_face(std::span<const Vec2> positions_m,
                      std::span<const Vec2> velocities_m_per_s) override;
  void sheet_ring_loads(std::vector<Vec2>& loads) const override;
  [[nodiscard]] std::vector<PressurePoint> sheet_pressure(int n_elements) const override;
  [[nodiscard]] double settling_ratio() const override;
  void measure_bed_forces(ForceBalance& balance) const override;
  [[nodiscard]] double weight_N(double gravity_m_per_s2) const override;
  [[nodiscard]] std::size_t beads_below(double y_m) const override;
  [[nodiscard]] double kinetic_energy() const override { return spheres.kinetic_energy_J(); }
  void rebuild_lists() override { spheres.rebuild_lists(); }

 private:
  double punch_y_m_ = 0.0;
  double punch_speed_m_per_s_ = 0.0;  ///< downwards
  std::vector<Vec2> punch_vertices_m_;
  std::vector<Vec2> punch_velocities_m_per_s_;
  std::vector<Vec2> face_m_;  ///< scratch: the sheet's face with rho clamped to >= 0
};

}  // namespace hgmf::coupling
