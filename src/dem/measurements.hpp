#pragma once
// What a user reads from the bed: wall pressure sensors, measurement circles and the
// contact list with forces (force-chain pictures).  All values are 2D, per metre of depth.
#include <cstddef>
#include <vector>

#include "core/vec2.hpp"
#include "dem/dem_system.hpp"

namespace hgmf::dem {

/// A window on a wall: from arc length start_m to end_m along the wall (from its first
/// vertex; for an arc from its start angle).
struct WallSensor {
  WallId wall = 0;
  double start_m = 0.0;
  double end_m = 0.0;
};

struct SensorReading {
  double normal_force_N_per_m = 0.0;  ///< sum of the contact normal forces in the window
  Vec2 force_N_per_m{};               ///< sum of the contact forces on the wall in the window
  double pressure_Pa = 0.0;           ///< normal force / window length
};

[[nodiscard]] SensorReading read_sensor(const DemSystem& system, const WallSensor& sensor);

/// Arc length along a wall of a point given by segment and parameter [m].
[[nodiscard]] double wall_arc_length_at(const Wall& wall, std::size_t segment, double parameter);

struct MeasurementCircle {
  Vec2 centre_m{};
  double radius_m = 0.0;
};

struct CircleMeasurement {
  /// Average stress, compression positive [Pa]: sigma_ij = (1 - n) / sum(A_p) *
  /// sum_p sum_c (x_c - x_p)_i (-F_c)_j over the particles whose centre is inside (Love-Weber
  /// average, the PFC measurement-circle formula with compression taken positive).
  double stress_xx_Pa = 0.0;
  double stress_xy_Pa = 0.0;
  double stress_yx_Pa = 0.0;
  double stress_yy_Pa = 0.0;
  double porosity = 0.0;             ///< 1 - (particle area inside the circle) / circle area
  double coordination_number = 0.0;  ///< contacts per particle (centres inside), walls included
  std::size_t n_particles = 0;
};

[[nodiscard]] CircleMeasurement measure_circle(const DemSystem& system,
                                               const MeasurementCircle& circle);

/// Area of the intersection of two disks [m^2] (lens formula).
[[nodiscard]] double disk_intersection_area(double radius_a_m, double radius_b_m,
                                            double distance_m) noexcept;

/// One contact of the last step, for force-chain pictures.
struct ContactRecord {
  ParticleId particle = 0;
  bool with_wall = false;
  std::size_t other = 0;  ///< the other particle's id, or the wall id
  Vec2 centre_m{};        ///< this particle's centre
  Vec2 other_point_m{};   ///< the other particle's centre, or the wall contact point
  Vec2 force_N_per_m{};   ///< force on `particle`
  double normal_force_N_per_m = 0.0;
};

[[nodiscard]] std::vector<ContactRecord> contact_list(const DemSystem& system);

}  // namespace hgmf::dem
