// Bad input to the sphere system is refused with an error naming what is wrong, before it
// can reach a step.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "dem/spheres/sphere_system.hpp"

namespace hgmf::dem {
namespace {

SphereMaterial beads() { return {1e5, 4e4, 0.3, 2600.0, 5e10, 0.25}; }

TEST(SphereSystemInput, RefusesBadMaterialsAndSpheres) {
  SphereSettings settings;
  settings.time_step_safety = 0.2;
  SphereSystem system(settings);
  SphereMaterial soft = beads();
  soft.normal_stiffness_N_per_m = 0.0;
  EXPECT_THROW((void)system.add_material(soft), ParameterError<MaterialField>);
  SphereMaterial light = beads();
  light.density_kg_per_m3 = -1.0;
  EXPECT_THROW((void)system.add_material(light), ParameterError<MaterialField>);
  const MaterialIndex m = system.add_material(beads());
  EXPECT_THROW((void)system.add_sphere({}, 0.0, m), InputError);
  EXPECT_THROW((void)system.add_sphere({}, 1e-4, m + 1), InputError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)system.add_sphere({nan, 0.0, 0.0}, 1e-4, m), InputError);
  EXPECT_THROW(system.step(), InputError);  // no spheres yet
  EXPECT_THROW((void)make_plane_wall({}, {0.0, 0.0, 0.0}, {1e5, 4e4, 0.3, 2e11, 0.3}), InputError);
  SphereWallMaterial slippery{1e5, 4e4, -0.1, 2e11, 0.3};
  EXPECT_THROW((void)system.add_wall(make_plane_wall({}, {0.0, 1.0, 0.0}, slippery)),
               ParameterError<MaterialField>);
}

TEST(SphereSystemInput, TimeStepFollowsTheStiffestContact) {
  SphereSettings settings;
  settings.time_step_safety = 0.2;
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(beads());
  system.add_sphere({}, 1e-4, m);
  (void)system.add_wall(
      make_plane_wall({0.0, -1.0, 0.0}, {0.0, 1.0, 0.0}, {4e5, 1e5, 0.3, 2e11, 0.3}));
  // Pairs: kn 1e5 and 1e5 in series, 5e4; the wall: 1e5 and 4e5 in series, 8e4 N/m, the
  // stiffest.  dt = 0.2 sqrt(m / 8e4).
  const double mass = sphere_mass_kg(2600.0, 1e-4);
  EXPECT_DOUBLE_EQ(system.recommended_time_step_s(0.2), 0.2 * std::sqrt(mass / 8e4));
}

}  // namespace
}  // namespace hgmf::dem
