#pragma once
// The 3D reference bench's bed (bench/README.md, "The 3D reference bench"): equal spheres of
// 0.3125 mm (the 2D bench's middle size) packed dense in a closed box, 7.5 x 7.5 mm across
// and as high as the solid fraction asks.  Built deterministically from a seed and
// geometrically, as the 2D bed (reference_bed.hpp): random centres, then Jacobi sweeps that
// push overlapping spheres apart while the radii grow to their size.  At a solid fraction
// of 0.64 (about random close packing of equal spheres, 0.64) the sweeps end jammed, with a
// small overlap at most contacts: a dense bed under load once it has found its balance.
// Equal spheres, because LAMMPS's normal dashpot is set per unit effective mass (one
// gamma_n for every pair) and ours as a damping ratio: with one size the two are the same
// for every pair (bench/lammps/in.bench3d).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace hgmf::bench {

struct SphereReferenceBedParams {
  std::size_t n_spheres = 10000;
  double diameter_m = 0.3125e-3;
  double width_m = 7.5e-3;  ///< along x and along z
  double solid_fraction = 0.64;
  std::uint64_t seed = 20031;
  std::size_t n_sweeps = 400;

  /// The box height (along y, gravity's direction) that holds the spheres at the solid
  /// fraction.  [m]
  [[nodiscard]] double height_m() const noexcept;
};

struct SphereReferenceBed {
  std::vector<Vec3> centres_m;
  double radius_m = 0.0;
};

[[nodiscard]] SphereReferenceBed make_sphere_reference_bed(const SphereReferenceBedParams& params);

}  // namespace hgmf::bench
