#pragma once
// The linear law on sphere pair entries, SimdDouble::size() entries at a time (8 with
// AVX-512; simd.hpp).  Each lane does the scalar force stage's arithmetic in the same order
// (sphere_force_stage.cpp: kinematics, the spring's turn of contact_history.hpp, the law of
// contact_law.hpp), with the branches as selects, and the dem library is compiled without
// fused multiply-adds: an entry gets the same bits in a pack as alone
// (tests/unit/dem/test_sphere_pair_packs.cpp).  Per entry it writes what the scalar stage
// writes: the new spring, the force on the owner, the normal force, both torques (zeros for
// an entry whose spheres do not touch).  In a periodic sector an entry with turns s sees
// its partner turned by R(s Theta) and writes the partner's torque turned back, as the
// scalar stage does.
#include <cstddef>

#include "dem/spheres/periodic_sector.hpp"
#include "dem/spheres/sphere_contact_lists.hpp"
#include "dem/spheres/sphere_contact_parameters.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem {

/// Evaluates the entries [0, n) in whole packs, n the largest multiple of the pack width not
/// above list.n_entries(), on n_threads threads; returns n (the caller does the rest).
/// `sector`: the periodic sector whose turns the entries record (null: none).
std::size_t evaluate_linear_sphere_pair_packs(const SphereContactTable& table,
                                              const SphereStore& spheres, double time_step_s,
                                              int n_threads, SpherePairList& list,
                                              const PeriodicSector* sector = nullptr);

}  // namespace hgmf::dem
