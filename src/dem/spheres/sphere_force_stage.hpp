#pragma once
// One step of the sphere DEM's force stage and integration, after the lists are valid:
//   1. every pair entry and every wall entry is evaluated from the start-of-step state and
//      writes its own results (force, torques, new spring) into the entry: entries are
//      independent, so any thread may take any of them;
//   2. every sphere gathers its force in a fixed order (gravity, the entries where it is the
//      partner in entry order, its own entries, its wall entries) and is integrated
//      (integrator.hpp).
// The sums' order does not depend on the thread count, so neither do the results (style R6).
// The contact model is resolved once, around both loops (no model branch per contact).
#include <span>

#include "dem/contact_law.hpp"
#include "dem/integrator.hpp"
#include "dem/spheres/plane_wall.hpp"
#include "dem/spheres/sphere_contact_lists.hpp"
#include "dem/spheres/sphere_contact_parameters.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem {

/// Evaluates the contacts, sums and integrates every sphere, and sums each wall's force.
/// Returns the largest squared displacement of a sphere since the list build [m^2].
double step_sphere_forces_and_motion(const ContactModel& model, const SphereContactTable& table,
                                     const IntegrationParamsOf<Vec3>& integration, int n_threads,
                                     std::span<PlaneWall> walls, SphereStore& spheres,
                                     SpherePairList& pairs, SphereWallList& wall_contacts);

}  // namespace hgmf::dem
