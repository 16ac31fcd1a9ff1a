#pragma once
// The round bed's sector: 0 <= phi < Theta about the y axis, with rotational periodic faces.
// A sphere that leaves through one face enters through the other turned by -/+Theta about
// the axis (position, velocity and angular velocity); a sphere near a face meets the
// partners beyond it as their images, turned by +/-Theta.  A list entry records which image
// it uses as a number of turns s in {-1, 0, +1}: the owner sees the partner at R(s Theta)
// x_partner (meridian.hpp, AxialTurn).  The spheres are brought back into the sector at a
// list rebuild (SphereSystem), so between two rebuilds a sphere may stand out of the sector
// by less than the skin, its contacts through the images listed at the build.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/constants.hpp"
#include "core/vec3.hpp"
#include "dem/spheres/meridian.hpp"

namespace hgmf::dem {

struct PeriodicSector {
  double angle_rad = 0.0;  ///< Theta, in (0, pi]
  AxialTurn forward{};     ///< R(+Theta)
  /// The turn R(s Theta) for s in {-1, 0, +1}.
  [[nodiscard]] AxialTurn turn(const int s) const noexcept {
    return s == 0 ? AxialTurn{} : (s > 0 ? forward : forward.inverse());
  }
  /// The one spelling of a number of turns: for Theta = pi, R(-Theta) = R(+Theta) and turns
  /// are counted modulo 2 (0 or +1); otherwise s itself (only -1, 0, +1 are images).
  [[nodiscard]] int normalised(const int s) const noexcept {
    return angle_rad == pi ? ((s % 2) + 2) % 2 : s;
  }
};

/// Throws InputError for Theta outside (0, pi]: beyond pi a sphere near the axis could meet
/// two images of the same partner, which the lists do not hold.
[[nodiscard]] PeriodicSector make_periodic_sector(double angle_rad);

/// The radius of the frictionless core that closes a periodic sector's axis: the smallest
/// at which the sector's arc, r Theta, is two bead diameters wide, 2 d / Theta [m].  Spheres
/// outside it never reach their own images (docs/dem.md, "The axis").
[[nodiscard]] constexpr double sector_core_radius_m(const PeriodicSector& sector,
                                                    const double bead_diameter_m) noexcept {
  return 2.0 * bead_diameter_m / sector.angle_rad;
}

/// The turns s that bring a point back into the sector: +1 for phi < 0, -1 for phi >= Theta,
/// else 0 (phi = atan2(z, x); a point on the axis is inside).
[[nodiscard]] int turns_into_sector(const PeriodicSector& sector, Vec3 point_m) noexcept;

/// Distance from a point to the face phi = 0 (face 0) or phi = Theta (face 1), each a
/// half-plane bounded by the axis [m].
[[nodiscard]] double distance_to_face_m(const PeriodicSector& sector, Vec3 point_m,
                                        int face) noexcept;

/// The spheres and their images across the faces, as the pair search sees them: the first
/// n_spheres positions are the spheres', then one image per sphere within `reach` of a face
/// (two if within reach of both), turned by s: R(+Theta) x for a sphere near face 0 (it
/// appears beyond face Theta), R(-Theta) x for one near face Theta.
struct SectorImages {
  std::size_t n_spheres = 0;
  std::vector<Vec3> position_m;       ///< n_spheres + n_images
  std::vector<std::uint32_t> source;  ///< per image: the sphere it is an image of
  std::vector<std::int8_t> turns;     ///< per image: s
};
void make_sector_images(const PeriodicSector& sector, std::span<const Vec3> positions_m,
                        double reach_m, SectorImages& images);

}  // namespace hgmf::dem
