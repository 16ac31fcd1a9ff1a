#pragma once
// The linear law on sphere-plane entries, SimdDouble::size() entries at a time, the twin of
// sphere_pair_packs.hpp: each lane does the scalar wall stage's arithmetic in the same order
// (sphere_force_stage.cpp's evaluate_walls with a plane: the gap, the kinematics, the
// spring's turn, the law), so an entry gets the same bits in a pack as alone
// (tests/unit/dem/test_sphere_wall_packs.cpp).  Per entry it writes what the scalar stage
// writes: the parameter (0 on a plane), the new spring, the force on the sphere, the normal
// force and the torque (zeros where the sphere does not touch its plane).
#include <cstddef>
#include <span>

#include "dem/spheres/plane_wall.hpp"
#include "dem/spheres/sphere_contact_lists.hpp"
#include "dem/spheres/sphere_contact_parameters.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem {

/// Evaluates the plane entries [0, n) in whole packs, n the largest multiple of the pack
/// width not above list.n_entries(), on n_threads threads; returns n (the caller does the
/// rest).  The planes are the table's first walls (table wall w = list.wall[e]).
std::size_t evaluate_linear_plane_wall_packs(const SphereContactTable& table,
                                             const SphereStore& spheres,
                                             std::span<const PlaneWall> planes, double time_step_s,
                                             int n_threads, SphereWallList& list);

}  // namespace hgmf::dem
