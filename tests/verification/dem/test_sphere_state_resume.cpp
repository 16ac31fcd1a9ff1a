// A sphere system's saved state (SphereSystem::capture_state / restore_state, and its bytes,
// sphere_state_bytes.hpp) resumes bit for bit: a loaded pack in a periodic sector, spun so
// that spheres wrap through the faces and contacts through them are loaded (pair entries
// with turns), on revolved walls (bottom, chamber, core) under a plane lid that presses in,
// with local damping, is saved mid-run, written to bytes and read back, restored into a
// freshly built system, and both go on: the spheres' positions, velocities and spins and
// every wall's force agree in every bit, on 1 and 2 threads.  The same restore with the
// springs zeroed does not (the springs are what the state must carry).  A state of another
// system is refused, with what differs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/byte_stream.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/spheres/sphere_state_bytes.hpp"
#include "verification/dem/sphere_sector_pack.hpp"
#include "verification/dem/state_by_id.hpp"

namespace hgmf::dem {
namespace {

constexpr double theta = pi / 3.0;

sphere_testing::SectorPackOptions resume_options(const int n_threads) {
  return {.alpha_rad = 0.41,
          .n_threads = n_threads,
          .spin_about_axis_rad_per_s = 100.0,
          .local_damping = 0.3,
          .lid_gap_m = 5e-6,
          .lid_speed_m_per_s = 0.5};
}

bool same_bits(const Vec3 a, const Vec3 b) { return std::memcmp(&a, &b, sizeof(Vec3)) == 0; }
bool same_bits(const CylindricalForce& a, const CylindricalForce& b) {
  return std::memcmp(&a, &b, sizeof(CylindricalForce)) == 0;
}

// The number of spheres (in stored order) and wall forces that differ in any bit.
std::size_t n_differing(const SphereSystem& a, const SphereSystem& b) {
  const SphereStore& s = a.spheres();
  const SphereStore& t = b.spheres();
  if (s.size() != t.size() || s.id != t.id) return s.size() + 1;
  std::size_t differing = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    differing += !(same_bits(s.position_m[k], t.position_m[k]) &&
                   same_bits(s.velocity_m_per_s[k], t.velocity_m_per_s[k]) &&
                   same_bits(s.angular_velocity_rad_per_s[k], t.angular_velocity_rad_per_s[k]));
  }
  for (std::size_t w = 0; w < a.walls().size(); ++w) {
    differing += !same_bits(a.walls()[w].force_N, b.walls()[w].force_N);
  }
  for (std::size_t w = 0; w < a.revolved_walls().size(); ++w) {
    const RevolvedWall& u = a.revolved_walls()[w];
    const RevolvedWall& v = b.revolved_walls()[w];
    differing += !same_bits(u.force, v.force);
    for (std::size_t k = 0; k < u.vertex_force.size(); ++k) {
      differing += !same_bits(u.vertex_force[k], v.vertex_force[k]);
    }
  }
  return differing;
}

std::size_t n_touching_through_faces(const SphereSystem& system) {
  std::size_t n = 0;
  const SpherePairList& pairs = system.pair_contacts();
  for (std::size_t e = 0; e < pairs.n_entries(); ++e) {
    n += pairs.turns[e] != 0 && pairs.normal_force_N[e] > 0.0;
  }
  return n;
}

std::size_t n_listed_through_faces(const SphereSystem& system) {
  const std::vector<std::int8_t>& turns = system.pair_contacts().turns;
  return static_cast<std::size_t>(
      std::count_if(turns.begin(), turns.end(), [](const std::int8_t s) { return s != 0; }));
}

// Each sphere's azimuth, by id.
std::vector<double> azimuths(const SphereSystem& system) {
  const SphereStore& s = system.spheres();
  std::vector<double> phi(s.size());
  for (std::size_t id = 0; id < s.size(); ++id) {
    const Vec3 x = s.position_m[s.index_of_id[id]];
    phi[id] = std::atan2(x.z, x.x);
  }
  return phi;
}

// Spheres turned back through a face between two snapshots (their azimuth jumped).
std::size_t n_wrapped(const std::vector<double>& before, const std::vector<double>& after) {
  std::size_t n = 0;
  for (std::size_t id = 0; id < before.size(); ++id)
    n += std::abs(after[id] - before[id]) > 0.5 * theta;
  return n;
}

SphereSystemState through_bytes(const SphereSystemState& state) {
  ByteWriter out;
  write_sphere_state(out, state);
  const std::string bytes = out.take();
  ByteReader in(bytes, "sphere state");
  SphereSystemState read = read_sphere_state(in);
  EXPECT_TRUE(in.at_end());
  return read;
}

void expect_resume_continues_bit_for_bit(const int n_threads) {
  SphereSystem run = sphere_testing::sector_pack(theta, resume_options(n_threads));
  run.step(150);
  run.rebuild_lists();  // the record point: a rebuild, then the capture
  const SphereSystemState saved = through_bytes(run.capture_state());
  ASSERT_GE(n_listed_through_faces(run), 10U);

  SphereSystem resumed = sphere_testing::sector_pack(theta, resume_options(n_threads));
  resumed.restore_state(saved);
  EXPECT_EQ(resumed.time_s(), run.time_s());
  const std::size_t builds_before = run.n_list_builds();
  std::size_t wrapped = 0;
  std::size_t touching_through_faces = 0;
  std::size_t lid_contacts = 0;
  for (int chunk = 0; chunk < 6; ++chunk) {
    const std::vector<double> before = azimuths(run);
    run.step(50);
    resumed.step(50);
    EXPECT_EQ(n_differing(run, resumed), 0U) << "after " << 50 * (chunk + 1) << " steps";
    wrapped += n_wrapped(before, azimuths(run));
    touching_through_faces += n_touching_through_faces(run);
    lid_contacts += run.walls()[0].n_contacts;
  }
  // What the continuation went through: list rebuilds with spheres wrapping through the
  // faces, loaded contacts through them, the lid loaded.
  EXPECT_GT(run.n_list_builds() - builds_before, 3U);
  EXPECT_GE(wrapped, 2U);
  EXPECT_GE(touching_through_faces, 10U);  // summed over the six snapshots
  EXPECT_GT(lid_contacts, 0U);

  // Without the springs the run goes elsewhere: the state's springs matter.
  SphereSystemState springless = saved;
  for (Vec3& s : springless.pair_springs_N) s = {};
  for (Vec3& s : springless.revolved_wall_springs_N) s = {};
  SphereSystem forgetful = sphere_testing::sector_pack(theta, resume_options(n_threads));
  forgetful.restore_state(springless);
  SphereSystem again = sphere_testing::sector_pack(theta, resume_options(n_threads));
  again.restore_state(saved);
  forgetful.step(100);
  again.step(100);
  EXPECT_GT(n_differing(forgetful, again), again.spheres().size() / 10);
}

TEST(SphereStateResume, ContinuesBitForBitOnOneThread) { expect_resume_continues_bit_for_bit(1); }

TEST(SphereStateResume, ContinuesBitForBitOnTwoThreads) { expect_resume_continues_bit_for_bit(2); }

template <class F>
void expect_refused(F&& restore, const std::string& part) {
  try {
    restore();
    FAIL() << "accepted; expected a refusal naming '" << part << "'";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(part), std::string::npos) << what;
  }
}

TEST(SphereStateResume, RefusesTheStateOfAnotherSystem) {
  SphereSystem run = sphere_testing::sector_pack(theta, resume_options(1));
  run.step(20);
  // Not right after a rebuild.
  expect_refused([&] { (void)run.capture_state(); }, "right after a list rebuild");
  run.rebuild_lists();
  const SphereSystemState saved = run.capture_state();

  // One sphere more in the system.
  SphereSystem more = sphere_testing::sector_pack(theta, resume_options(1));
  more.add_sphere({2e-3, 2e-3, 1e-3}, sphere_testing::pack_radius_m, 0);
  const Vec3 first_before = more.spheres().position_m[0];
  expect_refused([&] { more.restore_state(saved); }, "spheres, the system");
  EXPECT_TRUE(same_bits(more.spheres().position_m[0], first_before));  // left as it was
  // No lid.
  sphere_testing::SectorPackOptions no_lid = resume_options(1);
  no_lid.lid_gap_m = 0.0;
  SphereSystem lidless = sphere_testing::sector_pack(theta, no_lid);
  expect_refused([&] { lidless.restore_state(saved); }, "plane walls");
  // A revolved wall more.
  SphereSystem walled = sphere_testing::sector_pack(theta, resume_options(1));
  (void)walled.add_revolved_wall(
      make_revolved_wall(make_segment_wall({0.0, 0.01}, {3.2e-3, 0.01}, {}),
                         sphere_testing::sphere_wall_material(0.3)));
  expect_refused([&] { walled.restore_state(saved); }, "revolved walls");
  // Ids that are not a permutation, an unknown material, a non-finite position.
  SphereSystem fresh = sphere_testing::sector_pack(theta, resume_options(1));
  SphereSystemState bad = saved;
  bad.id[1] = bad.id[0];
  expect_refused([&] { fresh.restore_state(bad); }, "permutation");
  bad = saved;
  bad.material[3] = 7;
  expect_refused([&] { fresh.restore_state(bad); }, "material 7");
  bad = saved;
  bad.position_m[2].x = std::numeric_limits<double>::quiet_NaN();
  expect_refused([&] { fresh.restore_state(bad); }, "not finite");
  // A spring list of another length (another state's lists).
  bad = saved;
  bad.pair_springs_N.pop_back();
  bad.pair_turns.pop_back();
  expect_refused([&] { fresh.restore_state(bad); }, "do not match the lists");
  // Truncated bytes and another layout version.
  ByteWriter out;
  write_sphere_state(out, saved);
  const std::string bytes = out.take();
  const std::string cut = bytes.substr(0, bytes.size() / 2);
  ByteReader truncated(cut, "sphere state");
  expect_refused([&] { (void)read_sphere_state(truncated); }, "sphere state is truncated");
  std::string other = bytes;
  other[0] = static_cast<char>(sphere_state_format_version + 1);
  ByteReader versioned(other, "sphere state");
  expect_refused([&] { (void)read_sphere_state(versioned); }, "layout version");
  // The intact state is accepted.
  EXPECT_NO_THROW(fresh.restore_state(saved));
}

}  // namespace
}  // namespace hgmf::dem
