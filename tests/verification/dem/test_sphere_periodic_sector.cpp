// The sector's rotational periodic faces (periodic_sector.hpp, SphereSystem):
//  - a sphere flying out through face 0 comes back through face Theta, its velocity turned
//    by Theta and its speed kept;
//  - a frictional contact pair that a face cuts (one sphere across it, the other not, the
//    contact through an image, the spring carried through the wrap and the list rebuilds)
//    evolves as the same pair placed in the middle of the sector;
//  - a loaded pack in a periodic sector turned as a whole by an angle alpha evolves as the
//    pack itself, turned by alpha: the faces are nowhere in particular, so whichever spheres
//    they cut must not matter (it cannot pass by accident: alpha moves some forty per cent
//    of the spheres across a face, and contacts that were direct become image contacts);
//    the same with local damping in the cylindrical frame (cylindrical_damping.hpp), while
//    PFC's Cartesian local damping visibly breaks it;
//  - the same pack gives the same bits on 1 and 2 threads;
//  - a sector narrower than a bead near the axis is refused, with the way out in the
//    message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_sector_pack.hpp"
#include "verification/dem/sphere_test_material.hpp"
#include "verification/dem/state_by_id.hpp"

namespace hgmf::dem {
namespace {

constexpr double radius = 1.5e-4;

Vec3 at(const double rho, const double phi, const double y) {
  return {rho * std::cos(phi), y, rho * std::sin(phi)};
}

// A sphere's state in its own cylindrical frame: what a turn about the axis keeps.
struct Cylindrical {
  double rho, y;
  CylindricalForce velocity, spin;  // (radial, axial, hoop) components
};
Cylindrical cylindrical(const SphereStore& s, const std::size_t k) {
  const MeridianPoint m = meridian_point(s.position_m[k]);
  return {m.meridian_m.x, m.meridian_m.y, cylindrical_components(m, s.velocity_m_per_s[k]),
          cylindrical_components(m, s.angular_velocity_rad_per_s[k])};
}
double azimuth(const Vec3 p) { return std::atan2(p.z, p.x); }

// An azimuth difference, modulo Theta, taken nearest to `expected`.
double modulo_near(const double difference, const double expected, const double theta) {
  return difference - theta * std::round((difference - expected) / theta);
}

TEST(SpherePeriodicSector, CrossingAFaceKeepsTheSpeed) {
  const double theta = pi / 3.0;
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.periodic_sector_rad = theta;
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  const Vec3 v0{0.05, 0.01, -0.5};  // out through face 0 (z < 0 at x > 0)
  const Vec3 x0{0.01, 0.0, 2e-5};
  system.add_sphere(x0, radius, m, v0, {3.0, -1.0, 2.0});
  system.set_time_step(1e-6);
  system.step(200);  // 1e-4 m beyond the face; the lists are rebuilt on the way
  system.rebuild_lists();
  const SphereStore& s = system.spheres();
  const AxialTurn turn = system.periodic_sector()->forward;
  const Vec3 v = s.velocity_m_per_s[0];
  EXPECT_NEAR(norm(v), norm(v0), 1e-15 * norm(v0));
  const Vec3 expected_v = turn(v0);
  EXPECT_NEAR(v.x, expected_v.x, 1e-15);
  EXPECT_NEAR(v.y, expected_v.y, 1e-15);
  EXPECT_NEAR(v.z, expected_v.z, 1e-15);
  const Vec3 expected_spin = turn(Vec3{3.0, -1.0, 2.0});
  EXPECT_NEAR(s.angular_velocity_rad_per_s[0].x, expected_spin.x, 1e-14);
  EXPECT_NEAR(s.angular_velocity_rad_per_s[0].z, expected_spin.z, 1e-14);
  // Where it went: the straight flight x0 + v0 t, turned by Theta, just inside face Theta.
  const Vec3 expected_x = turn(x0 + system.time_s() * v0);
  EXPECT_NEAR(s.position_m[0].x, expected_x.x, 1e-15);
  EXPECT_NEAR(s.position_m[0].z, expected_x.z, 1e-15);
  EXPECT_LT(azimuth(s.position_m[0]), theta);
  EXPECT_GT(azimuth(s.position_m[0]), theta - 0.02);
}

// Two spheres drifting together along -z at x ~ 1 cm, colliding obliquely (friction loads
// the spring); the pair's centre starts at azimuth `phi`.  The contact normal has a z part,
// so sphere A crosses face 0 during the contact while B does not.
struct PairRecord {
  std::vector<double> normal_force, spring;
  int image_steps = 0;  // steps in which the touching entry went through an image
  Cylindrical a, b;
  double azimuth_a = 0.0, azimuth_b = 0.0;
};

PairRecord collide_pair(const double phi) {
  const double theta = pi / 3.0;
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.periodic_sector_rad = theta;
  settings.neighbour_skin_m = 2e-6;  // rebuilds during the contact
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  const AxialTurn place = AxialTurn::by(phi);
  const Vec3 normal = Vec3{0.3, 0.5, 0.8} / norm(Vec3{0.3, 0.5, 0.8});
  const Vec3 tangent = Vec3{0.5, -0.3, 0.0} / norm(Vec3{0.5, -0.3, 0.0});
  const Vec3 drift{0.0, 0.0, -0.5};
  // Touching from the start, A's centre 0.58 um before face 0: the drift carries it across
  // a quarter of the way through the contact (1.2 us of 2.3 us).
  const Vec3 a{0.01, 0.0, 5.8e-7};
  const Vec3 b = a + (2.0 * radius) * normal;
  system.add_sphere(place(a), radius, m, place(drift + 0.02 * normal + 0.03 * tangent));
  system.add_sphere(place(b), radius, m, place(drift - 0.02 * normal - 0.03 * tangent));
  const SphereMaterial material = sphere_testing::sphere_material();
  const double mass = sphere_mass_kg(material.density_kg_per_m3, radius);
  const double contact_time =
      pi * std::sqrt(0.5 * mass / (0.5 * material.normal_stiffness_N_per_m));
  system.set_time_step(contact_time / 2000.0);
  PairRecord record;
  for (int step = 0; step < 2400; ++step) {
    system.step(1);
    const SpherePairList& pairs = system.pair_contacts();
    double force = 0.0;
    double spring = 0.0;
    for (std::size_t e = 0; e < pairs.n_entries(); ++e) {
      if (pairs.normal_force_N[e] <= 0.0) continue;
      force = pairs.normal_force_N[e];
      spring = norm(pairs.shear_N[e]);
      record.image_steps += pairs.turns[e] != 0;
    }
    record.normal_force.push_back(force);
    record.spring.push_back(spring);
    if (step % 100 == 50) system.rebuild_lists();  // wraps, and the springs' transfer
  }
  const SphereStore& s = system.spheres();
  record.a = cylindrical(s, s.index_of_id[0]);
  record.b = cylindrical(s, s.index_of_id[1]);
  record.azimuth_a = azimuth(s.position_m[s.index_of_id[0]]);
  record.azimuth_b = azimuth(s.position_m[s.index_of_id[1]]);
  return record;
}

void expect_same_cylindrical(const Cylindrical& a, const Cylindrical& b, const double length,
                             const double speed, const double spin) {
  EXPECT_NEAR(a.rho, b.rho, length);
  EXPECT_NEAR(a.y, b.y, length);
  EXPECT_NEAR(a.velocity.radial_N, b.velocity.radial_N, speed);
  EXPECT_NEAR(a.velocity.axial_N, b.velocity.axial_N, speed);
  EXPECT_NEAR(a.velocity.hoop_N, b.velocity.hoop_N, speed);
  EXPECT_NEAR(a.spin.radial_N, b.spin.radial_N, spin);
  EXPECT_NEAR(a.spin.axial_N, b.spin.axial_N, spin);
  EXPECT_NEAR(a.spin.hoop_N, b.spin.hoop_N, spin);
}

TEST(SpherePeriodicSector, ContactAcrossAFaceKeepsItsForceAndSpring) {
  const double theta = pi / 3.0;
  const PairRecord across = collide_pair(0.0);
  const PairRecord inside = collide_pair(0.5 * theta);  // the same pair, far from the faces
  ASSERT_GT(across.image_steps, 100);  // the contact went through the face for a while
  ASSERT_EQ(inside.image_steps, 0);
  double max_force = 0.0;
  double max_spring = 0.0;
  for (std::size_t k = 0; k < across.normal_force.size(); ++k) {
    max_force = std::max(max_force, inside.normal_force[k]);
    max_spring = std::max(max_spring, inside.spring[k]);
  }
  ASSERT_GT(max_force, 0.0);
  ASSERT_GT(max_spring, 0.0);
  // Step by step the same force and spring, to rounding (the two differ by the turn of
  // every vector, 1e-16 each); 1e-9 of the largest.
  for (std::size_t k = 0; k < across.normal_force.size(); ++k) {
    ASSERT_NEAR(across.normal_force[k], inside.normal_force[k], 1e-9 * max_force) << "step " << k;
    ASSERT_NEAR(across.spring[k], inside.spring[k], 1e-9 * max_spring) << "step " << k;
  }
  // And they parted the same way: A wrapped to just inside face Theta.
  expect_same_cylindrical(across.a, inside.a, 1e-12, 1e-9, 1e-9 / radius);
  expect_same_cylindrical(across.b, inside.b, 1e-12, 1e-9, 1e-9 / radius);
  EXPECT_GT(across.azimuth_a, 0.5 * theta);
  EXPECT_NEAR(modulo_near(inside.azimuth_a - across.azimuth_a, 0.5 * theta, theta), 0.5 * theta,
              1e-9);
}

// How far the turned pack's result is from the pack's own result turned, after 300 steps.
struct TurnedPackDeviation {
  double position_m = 0.0;               ///< the largest on the meridian coordinates
  double velocity_over_top_speed = 0.0;  ///< cylindrical components, over the largest speed
  double spin_over_top = 0.0;            ///< cylindrical components, over top speed / r
  double azimuth_rad = 0.0;              ///< the shift's largest error, modulo Theta
  double bottom_load = 0.0;              ///< relative
  std::size_t touching_images_plain = 0, touching_images_turned = 0, n_wrapped = 0, n = 0;
  double top_speed_m_per_s = 0.0;
};

TurnedPackDeviation turned_pack_deviation(const double theta, const double alpha,
                                          sphere_testing::SectorPackOptions options = {}) {
  SphereSystem plain = sphere_testing::sector_pack(theta, options);
  options.alpha_rad = alpha;
  SphereSystem turned = sphere_testing::sector_pack(theta, options);
  plain.step(20);
  turned.step(20);
  const auto touching_images = [](const SphereSystem& system) {
    std::size_t n = 0;
    const SpherePairList& pairs = system.pair_contacts();
    for (std::size_t e = 0; e < pairs.n_entries(); ++e) {
      n += pairs.turns[e] != 0 && pairs.normal_force_N[e] > 0.0;
    }
    return n;
  };
  TurnedPackDeviation deviation;
  deviation.touching_images_plain = touching_images(plain);
  deviation.touching_images_turned = touching_images(turned);
  plain.step(280);
  turned.step(280);
  const SphereStore& a = plain.spheres();
  const SphereStore& b = turned.spheres();
  deviation.n = std::min(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    deviation.top_speed_m_per_s =
        std::max(deviation.top_speed_m_per_s, norm(a.velocity_m_per_s[k]));
  }
  const double speed = deviation.top_speed_m_per_s;
  const auto largest = [](const CylindricalForce& u, const CylindricalForce& v) {
    return std::max({std::abs(u.radial_N - v.radial_N), std::abs(u.axial_N - v.axial_N),
                     std::abs(u.hoop_N - v.hoop_N)});
  };
  for (std::size_t id = 0; id < deviation.n; ++id) {
    const Cylindrical u = cylindrical(a, a.index_of_id[id]);
    const Cylindrical v = cylindrical(b, b.index_of_id[id]);
    deviation.position_m =
        std::max({deviation.position_m, std::abs(u.rho - v.rho), std::abs(u.y - v.y)});
    deviation.velocity_over_top_speed =
        std::max(deviation.velocity_over_top_speed, largest(u.velocity, v.velocity) / speed);
    deviation.spin_over_top =
        std::max(deviation.spin_over_top, largest(u.spin, v.spin) * radius / speed);
    const double shift =
        azimuth(b.position_m[b.index_of_id[id]]) - azimuth(a.position_m[a.index_of_id[id]]);
    deviation.n_wrapped += std::abs(shift - alpha) > 1e-3;
    deviation.azimuth_rad =
        std::max(deviation.azimuth_rad, std::abs(modulo_near(shift, alpha, theta) - alpha));
  }
  const double load_a = plain.revolved_walls()[0].force.axial_N;
  const double load_b = turned.revolved_walls()[0].force.axial_N;
  EXPECT_LT(load_a, 0.0);
  deviation.bottom_load = std::abs(load_b - load_a) / std::abs(load_a);
  return deviation;
}

void expect_turned_pack_turns_the_result(const double theta, const double alpha,
                                         const sphere_testing::SectorPackOptions& options = {}) {
  const TurnedPackDeviation deviation = turned_pack_deviation(theta, alpha, options);
  // Loaded contacts across the faces in both, not the same ones.
  EXPECT_GE(deviation.touching_images_plain, 20U);
  EXPECT_GE(deviation.touching_images_turned, 20U);
  ASSERT_GT(deviation.top_speed_m_per_s, 0.01);
  // The two runs differ by the rounding of every turned vector (1e-16 each), which the
  // contact network amplifies: after 300 steps measured 1.4e-17 m on the meridian
  // positions and 6e-13 m/s on the velocities (1e-11 of the largest speed).  The bounds,
  // 1e-13 m and 1e-9 of the largest speed, leave room for the growth on another machine;
  // a contact through a face mishandled gives differences of order the speeds themselves
  // from the first step.
  EXPECT_LT(deviation.position_m, 1e-13);
  EXPECT_LT(deviation.velocity_over_top_speed, 1e-9);
  EXPECT_LT(deviation.spin_over_top, 1e-9);
  EXPECT_LT(deviation.azimuth_rad, 1e-9);
  EXPECT_GT(deviation.n_wrapped, deviation.n / 4);  // turned back through a face in one run only
  // The bottom takes the same load in both.
  EXPECT_LT(deviation.bottom_load, 1e-9);
}

TEST(SpherePeriodicSector, TurningThePackTurnsTheResult) {
  expect_turned_pack_turns_the_result(pi / 3.0, 0.41);  // alpha: 39 % of the sector
}

TEST(SpherePeriodicSector, TurningAHalfTurnSectorsPackTurnsTheResult) {
  // Theta = 180 deg, where R(Theta) = R(-Theta) and the turns count modulo 2.
  expect_turned_pack_turns_the_result(pi, 1.2);  // alpha: 38 % of the sector
}

// Local damping (alpha = 0.7, PFC's default) in the cylindrical frame at each sphere's
// azimuth is kept by the turn as the dashpots are; in PFC's Cartesian components it is not.
TEST(SpherePeriodicSector, CylindricalLocalDampingTurnsWithThePack) {
  sphere_testing::SectorPackOptions damped;
  damped.local_damping = 0.7;
  damped.local_damping_frame = LocalDampingFrame::cylindrical;
  expect_turned_pack_turns_the_result(pi / 3.0, 0.41, damped);
  expect_turned_pack_turns_the_result(pi, 1.2, damped);
}

TEST(SpherePeriodicSector, CartesianLocalDampingDoesNotTurnWithThePack) {
  sphere_testing::SectorPackOptions damped;
  damped.local_damping = 0.7;
  damped.local_damping_frame = LocalDampingFrame::cartesian;
  const TurnedPackDeviation deviation = turned_pack_deviation(pi / 3.0, 0.41, damped);
  // Measured 1.4e-7 m and 6e-2 of the top speed (the cylindrical frame: 9.5e-18 m and
  // 3.9e-11): far outside the bounds above (1e-13 m, 1e-9), so the check above can tell.
  EXPECT_GT(deviation.position_m, 1e-10);
  EXPECT_GT(deviation.velocity_over_top_speed, 1e-4);
}

TEST(SpherePeriodicSector, OneAndTwoThreadsGiveTheSameBits) {
  // Spun fast (0.07 rad in the run): many spheres cross the faces with their contacts.
  SphereSystem one = sphere_testing::sector_pack(
      pi / 3.0, {.alpha_rad = 0.41, .n_threads = 1, .spin_about_axis_rad_per_s = 2000.0});
  SphereSystem two = sphere_testing::sector_pack(
      pi / 3.0, {.alpha_rad = 0.41, .n_threads = 2, .spin_about_axis_rad_per_s = 2000.0});
  one.step(300);
  two.step(300);
  EXPECT_GT(one.n_list_builds(), 5U);
  EXPECT_EQ(determinism::n_differing(determinism::state_by_id(one.spheres()),
                                     determinism::state_by_id(two.spheres())),
            0U);
}

TEST(SpherePeriodicSector, RefusesASectorNarrowerThanABead) {
  // Theta = 10 deg: at rho = 2 r the arc is 0.35 r wide, the sphere overlaps its own image.
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.periodic_sector_rad = pi / 18.0;
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  system.add_sphere(at(2.0 * radius, pi / 36.0, 0.0), radius, m);
  system.set_time_step(1e-7);
  try {
    system.step(1);
    FAIL() << "a sphere meeting its own image was accepted";
  } catch (const RunError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("own image"), std::string::npos) << what;
    EXPECT_NE(what.find("core"), std::string::npos) << what;
  }
  // Outside the core of radius 2 d / Theta the same sector is accepted.
  SphereSystem wide(settings);
  (void)wide.add_material(sphere_testing::sphere_material());
  const double core = sector_core_radius_m(*wide.periodic_sector(), 2.0 * radius);
  EXPECT_NEAR(core, 4.0 * radius / (pi / 18.0), 1e-18);
  wide.add_sphere(at(core + radius, pi / 36.0, 0.0), radius, m);
  wide.set_time_step(1e-7);
  EXPECT_NO_THROW(wide.step(1));
  EXPECT_THROW(SphereSystem(SphereSettings{.periodic_sector_rad = 4.0}), InputError);
  // A plane that a turn about the axis does not map onto itself has no place in the sector.
  const SphereWallMaterial plane_material = sphere_testing::sphere_wall_material(0.3);
  EXPECT_THROW((void)wide.add_wall(make_plane_wall({}, {0.0, 0.0, 1.0}, plane_material)),
               InputError);
  EXPECT_NO_THROW((void)wide.add_wall(make_plane_wall({}, {0.0, 1.0, 0.0}, plane_material)));
}

}  // namespace
}  // namespace hgmf::dem
