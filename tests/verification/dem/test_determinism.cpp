// Results do not depend on the number of threads (style R6): a bed poured with friction,
// damping and walls is continued from one state with 1 and with 2 threads through many
// list rebuilds and reorderings; every particle's position, velocity and spin must end
// bit-identical.  Few steps (600) are compared, because each step synchronises the
// threads and the test must stay quick when ctest runs other tests beside it; the pour
// before (one thread, the same for both) makes the state contact-rich.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "dem/dem_system.hpp"
#include "dem/random.hpp"
#include "support/dem_defaults.hpp"
#include "verification/dem/state_by_id.hpp"

namespace hgmf::dem {
namespace {

DemSystem poured_bed() {
  DemSettings settings = hgmf::testing::dem_settings();
  settings.n_threads = 1;
  settings.min_particles_for_threads = 0;  // really use the threads on this small bed
  settings.neighbour_skin_m = 1.5e-5;      // a thin skin: many list rebuilds and reorders
  settings.damping.normal_damping_ratio = 0.2;
  settings.gravity_m_per_s2 = {0.0, -2000.0};  // strong gravity: a dense bed quickly
  DemSystem system(settings);
  const MaterialIndex m = system.add_material(hgmf::testing::bead_material());
  const double width = 6e-3;
  system.add_wall(make_segment_wall({0, 0}, {width, 0}, hgmf::testing::chamber_wall_material()));
  system.add_wall(make_segment_wall({0, 0}, {0, 0.05}, hgmf::testing::chamber_wall_material()));
  system.add_wall(
      make_segment_wall({width, 0}, {width, 0.05}, hgmf::testing::chamber_wall_material()));
  Random random(5);
  for (int row = 0; row < 20; ++row) {
    for (int col = 0; col < 18; ++col) {
      system.add_particle({1.7e-4 + 3.3e-4 * col + random.uniform(0, 2e-5), 2e-4 + 3.4e-4 * row},
                          random.uniform(1.3e-4, 1.6e-4), m,
                          {random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1)});
    }
  }
  system.step(20000);  // still settling: about 300 contacts closed, lists still rebuilt
  return system;
}

auto run(DemSystem system, const int n_threads) {
  system.set_n_threads(n_threads);
  const std::size_t builds_before = system.n_list_builds();
  system.step(600);
  EXPECT_GT(system.n_list_builds(), builds_before + 3);
  std::size_t touching = 0;
  for (const double f : system.pair_contacts().normal_force_N_per_m) touching += f > 0.0;
  EXPECT_GT(touching, 200U);  // a frictional, contact-rich state, not a dilute gas
  return determinism::state_by_id(system.particles());
}

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalStates) {
  const DemSystem start = poured_bed();
  const auto one = run(start, 1);
  const auto two = run(start, 2);
  ASSERT_EQ(one.position.size(), two.position.size());
  for (std::size_t k = 0; k < one.position.size(); ++k) {
    // Exact comparison on purpose: the summation order is fixed, so no rounding may differ.
    EXPECT_EQ(one.position[k], two.position[k]) << "particle " << k;
    EXPECT_EQ(one.velocity[k], two.velocity[k]) << "particle " << k;
    EXPECT_EQ(one.spin[k], two.spin[k]) << "particle " << k;
  }
}

}  // namespace
}  // namespace hgmf::dem

namespace hgmf::dem {
namespace {

// A saved contact history restores: a copy of the poured bed whose springs were wiped
// (as a system rebuilt from saved positions has them) continues bit for bit like the
// original once the saved springs are given back; other springs are refused.
TEST(Determinism, RestoredSpringsContinueBitForBit) {
  DemSystem original = poured_bed();
  original.rebuild_lists();  // the checkpoint moment: lists rebuilt at the saved positions
  const std::vector<double> pair_springs = original.pair_contacts().shear_N_per_m;
  const std::vector<Vec2> wall_springs = original.wall_contacts().shear_N_per_m;
  std::size_t loaded = 0;
  for (const double s : pair_springs) loaded += s != 0.0;
  ASSERT_GT(loaded, 50U);  // a history worth restoring

  DemSystem restored = original;
  restored.rebuild_lists_with_springs(std::vector<double>(pair_springs.size(), 0.0),
                                      std::vector<Vec2>(wall_springs.size()));
  DemSystem wiped = restored;  // the same state without its history: must differ later
  restored.rebuild_lists_with_springs(pair_springs, wall_springs);

  original.step(300);
  restored.step(300);
  wiped.step(300);
  bool wiped_differs = false;
  for (std::size_t id = 0; id < original.particles().size(); ++id) {
    const std::size_t a = original.particles().index_of_id[id];
    const std::size_t b = restored.particles().index_of_id[id];
    const std::size_t c = wiped.particles().index_of_id[id];
    EXPECT_EQ(original.particles().position_m[a], restored.particles().position_m[b]) << id;
    EXPECT_EQ(original.particles().velocity_m_per_s[a], restored.particles().velocity_m_per_s[b])
        << id;
    wiped_differs |=
        !(original.particles().velocity_m_per_s[a] == wiped.particles().velocity_m_per_s[c]);
  }
  EXPECT_TRUE(wiped_differs);
  EXPECT_THROW(restored.rebuild_lists_with_springs(std::vector<double>(3, 0.0), wall_springs),
               InputError);
}

}  // namespace
}  // namespace hgmf::dem

namespace hgmf::dem {
namespace {

// Steps that write only the walls' results and the net force (StepOutput, what the coupled
// run's stroke takes between records) move the bed exactly as steps that write everything,
// on one and on two threads, through list rebuilds; the walls' forces and the net force
// are the same after every step.  Until a step writes everything again, the readers of
// what was not written refuse.
void expect_light_steps_move_the_bed_alike(const int n_threads) {
  DemSystem full = poured_bed();
  full.set_n_threads(n_threads);
  DemSystem light = full;
  const std::size_t builds_before = full.n_list_builds();
  for (int s = 0; s < 1200; ++s) {
    full.step(1);
    light.step(1, StepOutput::walls_and_net_force);
    ASSERT_EQ(full.net_particle_force_N_per_m(), light.net_particle_force_N_per_m()) << s;
    for (std::size_t w = 0; w < full.n_walls(); ++w) {
      ASSERT_EQ(full.walls()[w].force_N_per_m, light.walls()[w].force_N_per_m) << s;
      ASSERT_EQ(full.walls()[w].vertex_force_N_per_m, light.walls()[w].vertex_force_N_per_m) << s;
    }
  }
  EXPECT_GT(full.n_list_builds(), builds_before + 2)
      << "builds " << full.n_list_builds() - builds_before;  // rebuilds between light steps
  EXPECT_EQ(full.n_list_builds(), light.n_list_builds());
  EXPECT_THROW((void)light.particles(), std::logic_error);
  EXPECT_THROW((void)light.edit_particles(), std::logic_error);
  EXPECT_THROW((void)light.pair_contacts(), std::logic_error);
  EXPECT_THROW((void)light.settling_ratio(), std::logic_error);
  EXPECT_THROW((void)light.kinetic_energy_J_per_m(), std::logic_error);
  EXPECT_EQ(light.particle_properties().size(), full.particles().size());
  full.step(1);
  light.step(1);  // writes everything again
  const auto a = determinism::state_by_id(full.particles());
  const auto b = determinism::state_by_id(light.particles());
  for (std::size_t k = 0; k < a.position.size(); ++k) {
    EXPECT_EQ(a.position[k], b.position[k]) << "particle " << k;
    EXPECT_EQ(a.velocity[k], b.velocity[k]) << "particle " << k;
    EXPECT_EQ(a.spin[k], b.spin[k]) << "particle " << k;
  }
  EXPECT_EQ(full.pair_contacts().force_N_per_m, light.pair_contacts().force_N_per_m);
  EXPECT_EQ(full.particles().force_N_per_m, light.particles().force_N_per_m);
  EXPECT_EQ(full.settling_ratio(), light.settling_ratio());
}

TEST(Determinism, StepsWritingOnlyTheWallsMoveTheBedAlikeOnOneThread) {
  expect_light_steps_move_the_bed_alike(1);
}
TEST(Determinism, StepsWritingOnlyTheWallsMoveTheBedAlikeOnTwoThreads) {
  expect_light_steps_move_the_bed_alike(2);
}

}  // namespace
}  // namespace hgmf::dem
