#pragma once
// Materials for the sphere engine's tests.  No case key sets sphere stiffnesses yet (their
// calibration against the 2D bed is to come), so the tests state their own: the closed
// forms they check hold for any stiffness.  Density, Young's modulus and Poisson's ratio
// are the beads' of the default case.
#include "dem/spheres/sphere_material.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "support/dem_defaults.hpp"

namespace hgmf::dem::sphere_testing {

/// Body stiffnesses kn = 1e5 N/m and ks = 4e4 N/m (a contact of two takes half of each), the
/// beads' friction, density, E and nu.
[[nodiscard]] inline SphereMaterial sphere_material() {
  const Material beads = hgmf::testing::bead_material();
  return {1e5,
          4e4,
          beads.friction,
          beads.density_kg_per_m3,
          beads.youngs_modulus_Pa,
          beads.poisson_ratio};
}

/// A wall as stiff as a sphere, with the given friction; E and nu of the beads.
[[nodiscard]] inline SphereWallMaterial sphere_wall_material(const double friction) {
  const Material beads = hgmf::testing::bead_material();
  return {1e5, 4e4, friction, beads.youngs_modulus_Pa, beads.poisson_ratio};
}

/// Settings with no gravity and no damping, the time step left to the test (safety 0.2
/// otherwise); the tests set what they need on top.
[[nodiscard]] inline SphereSettings quiet_settings() {
  SphereSettings settings;
  settings.damping = {0.0, 0.0, 0.0, true};
  settings.time_step_safety = 0.2;
  return settings;
}

}  // namespace hgmf::dem::sphere_testing
