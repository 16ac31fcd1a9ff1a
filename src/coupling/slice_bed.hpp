#pragma once
// The planar slice of disks as the coupled run's bed (bed_model.hpp): the half section
// (axis to chamber wall, a frictionless symmetry wall on the axis) or the full one (wall to
// wall).  Its forces are per metre of depth; ring_loads.hpp turns them into the ring loads
// of the axisymmetric part.
#include <optional>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "coupling/bed_model.hpp"
#include "coupling/ring_loads.hpp"
#include "dem/dem_system.hpp"

namespace hgmf::coupling {

/// A polyline of the half section (x >= 0, its first vertex on the axis) over the whole
/// section: itself (half), or its mirror image through the axis walked towards the axis,
/// then itself, the axis vertex shared (full).  Positions and velocities alike (both mirror
/// as (x, y) -> (-x, y)).  The one place where the full section's geometry is made.
void across_section(SliceSection section, std::span<const Vec2> half, std::vector<Vec2>& whole);

class SliceBed final : public BedModel {
 public:
  explicit SliceBed(const dem::DemSettings& settings) : dem(settings) {}

  dem::DemSystem dem;
  dem::MaterialIndex bed_material = 0;
  SliceSection section = SliceSection::half;
  std::optional<dem::WallId> axis_wall;  ///< the symmetry wall (half section only)
  /// Chamber wall, holder round and holder face: at x = +R, and in the full section its
  /// mirror image at x = -R.
  std::vector<dem::WallId> chamber_walls;
  dem::WallId punch_wall = 0;
  /// The sheet's face: FE node k is vertex sheet_axis_vertex + k (x = +r) and, in the full
  /// section, also vertex sheet_axis_vertex - k (x = -r).
  dem::WallId sheet_wall = 0;
  std::size_t sheet_axis_vertex = 0;
  double chamber_radius_m = 0.0;

  /// The slice's width: the chamber radius (half section) or diameter (full) [m].
  [[nodiscard]] double slice_width_m() const noexcept {
    return section == SliceSection::full ? 2.0 * chamber_radius_m : chamber_radius_m;
  }
  /// The sheet wall's segment of element `element` on side +1 (x = +r) or -1 (x = -r, full
  /// section only; the half section has side +1 only).
  [[nodiscard]] std::size_t sheet_wall_segment(int element, int side) const;
  /// The bed's ring load on one node of the sheet [N].
  [[nodiscard]] Vec2 ring_load_on_node(std::size_t node) const;

  void step(std::size_t n_steps) override { dem.step(n_steps); }
  void step_for_loads(std::size_t n_steps) override {
    dem.step(n_steps, dem::StepOutput::walls_and_net_force);
  }
  [[nodiscard]] double time_step_s() const override { return dem.time_step_s(); }
  [[nodiscard]] std::size_t n_particles() const override {
    return dem.particle_properties().size();
  }
  [[nodiscard]] double punch_y_m() const override;
  void set_punch_speed(double down_m_per_s) override;
  [[nodiscard]] double punch_mean_stress_Pa() const override;
  void set_sheet_face(std::span<const Vec2> positions_m,
                      std::span<const Vec2> velocities_m_per_s) override;
  void sheet_ring_loads(std::vector<Vec2>& loads) const override;
  [[nodiscard]] std::vector<PressurePoint> sheet_pressure(int n_elements) const override;
  [[nodiscard]] double settling_ratio() const override { return dem.settling_ratio(); }
  void measure_bed_forces(ForceBalance& balance) const override;
  [[nodiscard]] double weight_N(double gravity_m_per_s2) const override;
  [[nodiscard]] std::size_t beads_below(double y_m) const override;
  [[nodiscard]] double kinetic_energy() const override { return dem.kinetic_energy_J_per_m(); }
  void rebuild_lists() override { dem.rebuild_lists(); }

 private:
  /// The slice's weight per metre [N/m], computed again only when the particles or gravity
  /// change (the force balance asks for it every step).
  [[nodiscard]] double slice_weight_N_per_m() const;

  mutable double slice_weight_N_per_m_ = 0.0;
  mutable std::size_t weighed_particles_ = 0;
  mutable double weighed_gravity_ = 0.0;
  std::vector<Vec2> face_across_axis_m_;  ///< scratch: the sheet's face over the slice's width
  std::vector<Vec2> face_velocity_across_axis_m_per_s_;
};

}  // namespace hgmf::coupling
