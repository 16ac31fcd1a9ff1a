#pragma once
// The loads a sector's contact forces stand for.  A sector of angle Theta about the axis
// holds Theta / (2 pi) of the round bed; a force f a wall takes from the sector's spheres
// at a profile vertex stands for the ring load f 2 pi / Theta there, whatever the radius
// (the sector's spheres at radius r already are the ring's share Theta r of its length 2 pi
// r).  The radial and axial parts are the ring's meridian load (what an axisymmetric
// shell's node takes); the hoop parts of a real ring cancel round it, so the hoop part is
// reported apart, scaled the same way, as a measure of what the sector left unbalanced.
#include <span>
#include <vector>

#include "dem/spheres/meridian.hpp"

namespace hgmf::dem {

/// The ring load at one profile vertex [N].
struct RingLoad {
  double radial_N = 0.0;
  double axial_N = 0.0;
  double hoop_N = 0.0;  ///< the sector's hoop force scaled as the others; 0 for a round bed
};

/// 2 pi / Theta: how many sectors make the ring.  Throws InputError for Theta outside
/// (0, 2 pi].
[[nodiscard]] double rings_per_sector(double sector_angle_rad);

/// f 2 pi / Theta per vertex.  Throws InputError for Theta outside (0, 2 pi].
[[nodiscard]] std::vector<RingLoad> sector_ring_loads(
    std::span<const CylindricalForce> vertex_force_N, double sector_angle_rad);

}  // namespace hgmf::dem
