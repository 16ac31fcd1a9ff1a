#pragma once
// The size of a round bed (a sector of spheres) before it is made, for hgmf check.

namespace hgmf::io {

/// The spheres a sector holds at bed.sphere_target_porosity, and their memory.
struct SectorBedEstimate {
  double n_spheres = 0.0;
  double memory_bytes = 0.0;
};

}  // namespace hgmf::io
