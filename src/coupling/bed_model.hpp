#pragma once
// The seam between the coupled run and its bed (docs/coupling.md, "The bed behind one
// seam"): everything the schemes, the force balance and the run's records ask of the bed,
// whichever bed it is: the planar slice of disks (slice_bed.hpp) or a sector of spheres
// (sector_bed.hpp).  One virtual call per coupling step and query; none per contact.
//
// Units: the sheet's side is the axisymmetric one.  Positions (r, z) and velocities of the
// sheet's granule-side face in; per FE node a ring load [N] (radial, axial: the load of the
// whole ring, what the shell's node takes) out; every force of the balance as a ring load
// of the whole part [N].
#include <cstddef>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "coupling/force_balance.hpp"

namespace hgmf::coupling {

/// Bead pressure on one element of the sheet's face (a row of pressure.csv; where the bed
/// meets the face at two mirror points, both are kept and pressure_Pa is their mean).
struct PressurePoint {
  double r_m = 0.0;
  double pressure_Pa = 0.0;
  double pressure_plus_r_Pa = 0.0;
  double pressure_minus_r_Pa = 0.0;
};

class BedModel {
 public:
  virtual ~BedModel() = default;
  BedModel() = default;
  BedModel(const BedModel&) = delete;
  BedModel& operator=(const BedModel&) = delete;

  /// Advances the bed by n_steps DEM steps.
  virtual void step(std::size_t n_steps) = 0;
  /// The same steps, for the steps of a stroke between two records: afterwards only the
  /// loads on the sheet and the tools need be current (sheet_ring_loads, measure_bed_forces,
  /// punch_y_m, punch_mean_stress_Pa); anything else is read after a step().  A bed that
  /// can skip writing the rest does (the slice: dem::StepOutput); the others step.
  virtual void step_for_loads(std::size_t n_steps) { step(n_steps); }
  /// The DEM step [s].
  [[nodiscard]] virtual double time_step_s() const = 0;
  /// Number of beads.
  [[nodiscard]] virtual std::size_t n_particles() const = 0;

  /// Height of the punch face [m].
  [[nodiscard]] virtual double punch_y_m() const = 0;
  /// Drives the punch down at this speed (0: holds it) [m/s].
  virtual void set_punch_speed(double down_m_per_s) = 0;
  /// The bed's mean axial stress on the punch face (for the inertial number) [Pa].
  [[nodiscard]] virtual double punch_mean_stress_Pa() const = 0;

  /// The sheet's granule-side face, node by node from the pole: positions (r, z) [m] and
  /// velocities [m/s] (zero: a frozen wall).
  virtual void set_sheet_face(std::span<const Vec2> positions_m,
                              std::span<const Vec2> velocities_m_per_s) = 0;
  /// The bed's load on each FE node over the last step, a ring load (radial, axial) [N]
  /// per node; `loads` is resized to the face's node count.
  virtual void sheet_ring_loads(std::vector<Vec2>& loads) const = 0;
  /// The bed's pressure on the face element by element, out to the chamber wall.
  [[nodiscard]] virtual std::vector<PressurePoint> sheet_pressure(int n_elements) const = 0;

  /// Mean unbalanced force over mean contact force [-] (infinite without contacts).
  [[nodiscard]] virtual double settling_ratio() const = 0;
  /// The bed's side of the axial balance over the last step: punch_N, bed_on_sheet_N,
  /// chamber_N and, where the bed has them, the planar slice's per-metre figures; the
  /// sheet's fields are left alone.
  virtual void measure_bed_forces(ForceBalance& balance) const = 0;
  /// The bed's weight as a ring load of the whole part [N].
  [[nodiscard]] virtual double weight_N(double gravity_m_per_s2) const = 0;
  /// Beads whose centre lies below height y_m.
  [[nodiscard]] virtual std::size_t beads_below(double y_m) const = 0;
  /// Kinetic energy of the beads the model holds [J, or J/m in the planar slice].
  [[nodiscard]] virtual double kinetic_energy() const = 0;
  /// Rebuilds the contact lists now (the run does so at every record point, checkpoint.hpp).
  virtual void rebuild_lists() = 0;
};

}  // namespace hgmf::coupling
