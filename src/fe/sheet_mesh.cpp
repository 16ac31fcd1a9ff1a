#include "fe/sheet_mesh.hpp"

#include <string>

#include "core/errors.hpp"

namespace hgmf::fe {

SheetMesh straight_meridian_mesh(const double start_r_m, const double start_z_m,
                                 const double end_r_m, const double end_z_m, const int n_elements) {
  if (n_elements < 1) {
    throw InputError("sheet mesh: need at least one element, got " + std::to_string(n_elements));
  }
  if (start_r_m < 0.0 || end_r_m < 0.0 || (start_r_m == end_r_m && start_z_m == end_z_m)) {
    throw InputError("sheet mesh: the meridian needs two distinct ends at r >= 0");
  }
  SheetMesh mesh;
  const auto n_nodes = static_cast<std::size_t>(n_elements) + 1;
  mesh.r_m.resize(n_nodes);
  mesh.z_m.resize(n_nodes);
  for (std::size_t i = 0; i < n_nodes; ++i) {
    const double fraction = static_cast<double>(i) / static_cast<double>(n_elements);
    mesh.r_m[i] = start_r_m + (end_r_m - start_r_m) * fraction;
    mesh.z_m[i] = start_z_m + (end_z_m - start_z_m) * fraction;
  }
  return mesh;
}

SheetMesh flat_sheet_mesh(const double outer_radius_m, const int n_elements, const double z_m,
                          const double inner_radius_m) {
  if (!(outer_radius_m > inner_radius_m) || inner_radius_m < 0.0) {
    throw InputError("sheet mesh: the outer radius must exceed the inner one");
  }
  return straight_meridian_mesh(inner_radius_m, z_m, outer_radius_m, z_m, n_elements);
}

}  // namespace hgmf::fe
