#pragma once
// The reference bench bed (bench/README.md): 28,800 disks of diameters 0.2925 / 0.3125 /
// 0.35 mm in number ratio 1:2:1 packed dense in a 60 mm wide, 44 mm high box.  Built
// deterministically from a seed, geometrically (no dynamics), so that it takes about a
// second: random centres, then Jacobi sweeps that push overlapping disks apart while the
// radii grow to their final size.  At this solid fraction (0.864, above 2D random
// jamming, about 0.84) the sweeps end in a jammed state with a nearly uniform small
// overlap, i.e. a dense bed under a few MPa.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec2.hpp"

namespace hgmf::bench {

struct ReferenceBedParams {
  std::size_t n_particles = 28800;
  double width_m = 0.060;
  double height_m = 0.0429;
  double diameters_m[3] = {0.2925e-3, 0.3125e-3, 0.35e-3};
  std::uint64_t seed = 20031;
  std::size_t n_sweeps = 400;
};

struct ReferenceBed {
  std::vector<Vec2> centres_m;
  std::vector<double> radii_m;
};

[[nodiscard]] ReferenceBed make_reference_bed(const ReferenceBedParams& params);

}  // namespace hgmf::bench
