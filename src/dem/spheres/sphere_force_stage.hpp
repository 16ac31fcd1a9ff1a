#pragma once
// One step of the sphere DEM's force stage and integration, after the lists are valid:
//   1. every pair entry and every wall entry (planes, walls of revolution) is evaluated from the
//   start-of-step state and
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
#include "dem/spheres/cylindrical_damping.hpp"
#include "dem/spheres/periodic_sector.hpp"
#include "dem/spheres/plane_wall.hpp"
#include "dem/spheres/revolved_wall.hpp"
#include "dem/spheres/sphere_contact_lists.hpp"
#include "dem/spheres/sphere_contact_parameters.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem {

/// The walls a step acts with; each reports the force the spheres exert on it.
struct SphereWalls {
  std::span<PlaneWall> planes;
  std::span<RevolvedWall> revolved;
};
/// The lists a step evaluates (their springs are updated in place).
struct SphereContacts {
  SpherePairList& pairs;
  SphereWallList& planes;
  SphereWallList& revolved;
};

/// Evaluates the contacts, sums and integrates every sphere (local damping in
/// `damping_frame`, cylindrical_damping.hpp), and sums each wall's force.
/// `sector` (null without periodic faces) turns the images of the pair entries with turns.
/// Returns the largest squared displacement of a sphere since the list build [m^2].
double step_sphere_forces_and_motion(const ContactModel& model, const SphereContactTable& table,
                                     const IntegrationParamsOf<Vec3>& integration,
                                     LocalDampingFrame damping_frame, int n_threads,
                                     const PeriodicSector* sector, const SphereWalls& walls,
                                     SphereStore& spheres, const SphereContacts& contacts);

}  // namespace hgmf::dem
