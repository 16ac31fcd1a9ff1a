#pragma once
// The sheet's meridian: a chain of nodes (r, z) from the axis outwards; element e joins
// nodes e and e + 1.  The mesh is only the initial geometry; the solver owns the state.
#include <vector>

namespace hgmf::fe {

struct SheetMesh {
  std::vector<double> r_m;  ///< node radii [m], increasing along the chain
  std::vector<double> z_m;  ///< node heights [m]

  [[nodiscard]] int n_nodes() const noexcept { return static_cast<int>(r_m.size()); }
  [[nodiscard]] int n_elements() const noexcept { return n_nodes() - 1; }
};

/// A flat disc (or annulus from inner_radius_m) at height z_m with equal elements.
/// Throws hgmf::InputError for n_elements < 1 or radii not increasing.
[[nodiscard]] SheetMesh flat_sheet_mesh(double outer_radius_m, int n_elements, double z_m,
                                        double inner_radius_m = 0.0);

/// A straight meridian from `start` to `end` (r, z in m) with equal elements, e.g. a
/// cylindrical tube segment (r constant).
[[nodiscard]] SheetMesh straight_meridian_mesh(double start_r_m, double start_z_m, double end_r_m,
                                               double end_z_m, int n_elements);

}  // namespace hgmf::fe
