#pragma once
// ParaView files of the round bed's spheres: the sector's spheres as points with a vertex
// each (VTK PolyData, written by vtk_writer.hpp's write_vtp), and copies of them round the
// chamber's axis (the y axis) so that a sector can be seen as the whole bed: for a periodic
// sector of angle Theta, n = round(2 pi / Theta) copies turned by k Theta; for a sector
// closed by mirror planes (a quadrant, a half), its reflections across them.  Each point
// carries `copy` (0: the simulated sphere itself), so a user can hide the copies with a
// threshold on it.
//
// Coordinates are the sphere engine's own 3D ones [m]: azimuth phi = atan2(z, x), a turn by
// a taking (x, z) to (x cos a - z sin a, x sin a + z cos a).  Velocities and forces turn and
// reflect as the positions do; an angular velocity is an axial vector: it turns as they do,
// and a reflection R takes it to det(R) R w = -R w.
//
// The helpers take plain arrays, as the 2D helpers of vtk_writer.hpp do; sphere_arrays_of
// reads them off a SphereSystem.
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "dem/spheres/sphere_system.hpp"
#include "io/vtk_writer.hpp"

namespace hgmf::io::vtk {

/// The spheres [m, m/s, rad/s, N]: three values per sphere for the vectors, one for the
/// radius and the id.
struct SphereArrays {
  std::span<const double> position_m;
  std::span<const double> radius_m;
  std::span<const double> velocity_m_per_s;
  std::span<const double> angular_velocity_rad_per_s;
  std::span<const double> force_N;
  std::span<const std::int64_t> id;
};

/// The copies drawn round the axis: either turns (n_turns copies by k turn_rad, k = 0 ..
/// n_turns - 1) or reflections (every combination of the reflections across the mirror
/// planes through the axis, given by their horizontal unit normals (n_x, n_z): one plane,
/// 2 copies; two perpendicular planes, 4), not both.
struct SectorCopies {
  int n_turns = 1;
  double turn_rad = 0.0;
  std::vector<std::array<double, 2>> mirror_normals_xz;
};

/// The copies of a periodic sector of angle Theta in (0, pi]: round(2 pi / Theta) turns by
/// Theta (where Theta does not divide 2 pi the last copy overlaps the first).
/// std::invalid_argument for another angle.
[[nodiscard]] SectorCopies periodic_sector_copies(double sector_rad);
/// The reflections across the given mirror planes (a half: {(0, 1)}, the plane z = 0; a
/// quadrant: {(0, 1), (1, 0)}; normalised here).  std::invalid_argument for more than two, a
/// zero normal or two planes that are not perpendicular.
[[nodiscard]] SectorCopies mirror_plane_copies(std::span<const std::array<double, 2>> normals_xz);

/// The spheres and their copies as points with a vertex each, copy by copy (copy c's sphere
/// k is point c n + k); point data radius_m, velocity_m_per_s (3), angular_velocity_rad_per_s
/// (3), force_N (3) in `precision`, id (Int64) and copy (Int32).  Coordinates stay Float64.
/// std::invalid_argument for arrays of different lengths or invalid copies.
[[nodiscard]] PolyData sphere_polydata(const SphereArrays& spheres, const SectorCopies& copies = {},
                                       ScalarType precision = ScalarType::float64);

/// A sphere system's arrays, flattened, in stored order (SphereArrays views them).
struct SphereArrayStorage {
  std::vector<double> position_m, radius_m, velocity_m_per_s, angular_velocity_rad_per_s, force_N;
  std::vector<std::int64_t> id;

  [[nodiscard]] SphereArrays view() const noexcept {
    return {position_m, radius_m, velocity_m_per_s, angular_velocity_rad_per_s, force_N, id};
  }
};
[[nodiscard]] SphereArrayStorage sphere_arrays_of(const dem::SphereSystem& system);
/// The same from the spheres alone (a stage's copy of them).
[[nodiscard]] SphereArrayStorage sphere_arrays_of(const dem::SphereStore& spheres);

/// The copies a system's periodic sector asks for; none without one (a sector closed by
/// mirror planes names its planes: mirror_plane_copies).
[[nodiscard]] SectorCopies sector_copies_of(const dem::SphereSystem& system);

}  // namespace hgmf::io::vtk
