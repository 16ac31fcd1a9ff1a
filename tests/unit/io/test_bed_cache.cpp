// The bed cache's entries (io/bed_cache.hpp): a stored bed comes back bit for bit, a damaged
// or foreign entry is refused with its reason (never used, never a crash) and replaced by
// the next store, and of several processes storing the same bed at once the first wins
// whole, the others leaving neither a second entry nor a temporary file.
#include "io/bed_cache.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/byte_stream.hpp"
#include "core/errors.hpp"
#include "dem/spheres/sphere_state_bytes.hpp"
#include "io/case_reader.hpp"

namespace hgmf::io {
namespace {

coupling::BedState some_bed(const double porosity = 0.2) {
  coupling::BedState bed;
  for (std::uint32_t k = 0; k < 5; ++k) {
    const double x = 1e-3 * (k + 1);
    bed.particles.push_back({{x, 2e-3 + 0.1 * x}, {1e-6 * k, -2e-6}, 0.5 * k, 4e-4, 4 - k});
  }
  bed.top_m = 3.5e-3;
  bed.porosity = porosity;
  bed.porosity_spread = 0.01;
  bed.settling_steps = 12345;
  bed.settled = true;
  return bed;
}

void expect_same(const coupling::BedState& a, const coupling::BedState& b) {
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    EXPECT_EQ(a.particles[k].position_m.x, b.particles[k].position_m.x);
    EXPECT_EQ(a.particles[k].position_m.y, b.particles[k].position_m.y);
    EXPECT_EQ(a.particles[k].velocity_m_per_s.x, b.particles[k].velocity_m_per_s.x);
    EXPECT_EQ(a.particles[k].spin_rad_per_s, b.particles[k].spin_rad_per_s);
    EXPECT_EQ(a.particles[k].radius_m, b.particles[k].radius_m);
    EXPECT_EQ(a.particles[k].id, b.particles[k].id);
  }
  EXPECT_EQ(a.top_m, b.top_m);
  EXPECT_EQ(a.porosity, b.porosity);
  EXPECT_EQ(a.porosity_spread, b.porosity_spread);
  EXPECT_EQ(a.settling_steps, b.settling_steps);
  EXPECT_EQ(a.settled, b.settled);
}

/// A sector's bed as the cache keeps it: a small sphere system's state (three spheres, a
/// plane wall, a revolved wall, springs), with the numbers the run log reads.
coupling::BedState some_sphere_bed() {
  coupling::BedState bed;
  dem::SphereSystemState state;
  state.time_s = 0.125;
  state.time_step_s = 2.5e-7;
  state.neighbour_skin_m = 1e-4;
  for (std::uint32_t k = 0; k < 3; ++k) {
    const double x = 1e-3 * (k + 1);
    state.id.push_back(2 - k);
    state.position_m.push_back({x, 2e-3 + 0.1 * x, 0.3 * x});
    state.velocity_m_per_s.push_back({1e-6 * k, -2e-6, 3e-7});
    state.angular_velocity_rad_per_s.push_back({0.5 * k, 0.0, -0.25});
    state.force_N.push_back({0.0, -1e-3 * k, 0.0});
    state.torque_N_m.push_back({1e-9, 0.0, 0.0});
    state.radius_m.push_back(4e-4 + 1e-5 * k);
    state.material.push_back(0);
  }
  state.plane_walls.push_back({{0.0, 1e3, 0.0}, {0.0, 0.0, 0.0}});
  state.revolved_walls.push_back(
      {{{0.0, 3e-3}, {4e-2, 3e-3}}, {{0.0, 0.0}, {0.0, 0.0}}, {0.0, -1.0}, {}});
  state.pair_springs_N = {{1e-4, 2e-4, 3e-4}};
  state.pair_turns = {0};
  state.revolved_wall_springs_N = {{5e-5, 0.0, 0.0}, {0.0, 6e-5, 0.0}};
  bed.spheres = state;
  bed.top_m = 3.5e-3;
  bed.porosity = 0.37;
  bed.porosity_spread = 0.02;
  bed.settling_steps = 54321;
  bed.settled = false;
  return bed;
}

std::string state_bytes(const dem::SphereSystemState& state) {
  ByteWriter out;
  dem::write_sphere_state(out, state);
  return out.take();
}

class BedCacheFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("hgmf_bed_cache_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(folder_);
    spec_ = load_case(std::nullopt, {}).resolved.coupled;
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  static std::string read(const std::filesystem::path& path) {
    std::ifstream stream(path, std::ios::binary);
    std::ostringstream content;
    content << stream.rdbuf();
    return content.str();
  }
  [[nodiscard]] std::size_t n_entries() const {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder_)) ++n;
    return n;
  }

  std::filesystem::path folder_;
  coupling::CoupledSpec spec_;
};

TEST(BedCacheEntry, RoundTripsBitForBit) {
  const coupling::BedState bed = some_bed();
  expect_same(parse_bed(serialize_bed(bed, "inputs"), "inputs"), bed);
}

// FNV-1a detects any one damaged byte (core/fnv1a.hpp); a cut entry fails its sizes.
TEST(BedCacheEntry, EveryDamagedByteAndEveryCutIsRefused) {
  const std::string bytes = serialize_bed(some_bed(), "inputs");
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    std::string damaged = bytes;
    damaged[k] = static_cast<char>(damaged[k] ^ 0x10);
    EXPECT_THROW((void)parse_bed(damaged, "inputs"), InputError) << "byte " << k;
  }
  for (std::size_t n = 0; n < bytes.size(); ++n)
    EXPECT_THROW((void)parse_bed(bytes.substr(0, n), "inputs"), InputError) << n << " bytes";
}

// A sector's entry: its sphere state back bit for bit (every array, wall and spring), and
// refused for any one damaged byte or cut as the slice's is.
TEST(BedCacheEntry, ASphereBedRoundTripsBitForBit) {
  const coupling::BedState bed = some_sphere_bed();
  const coupling::BedState back = parse_bed(serialize_bed(bed, "inputs"), "inputs");
  ASSERT_TRUE(back.spheres);
  EXPECT_TRUE(back.particles.empty());
  EXPECT_EQ(state_bytes(*back.spheres), state_bytes(*bed.spheres));
  EXPECT_EQ(back.top_m, bed.top_m);
  EXPECT_EQ(back.porosity, bed.porosity);
  EXPECT_EQ(back.porosity_spread, bed.porosity_spread);
  EXPECT_EQ(back.settling_steps, bed.settling_steps);
  EXPECT_EQ(back.settled, bed.settled);
  // A slice's entry stays a slice's.
  EXPECT_FALSE(parse_bed(serialize_bed(some_bed(), "inputs"), "inputs").spheres);
}

TEST(BedCacheEntry, EveryDamagedByteAndEveryCutOfASphereBedIsRefused) {
  const std::string bytes = serialize_bed(some_sphere_bed(), "inputs");
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    std::string damaged = bytes;
    damaged[k] = static_cast<char>(damaged[k] ^ 0x10);
    EXPECT_THROW((void)parse_bed(damaged, "inputs"), InputError) << "byte " << k;
  }
  for (std::size_t n = 0; n < bytes.size(); ++n)
    EXPECT_THROW((void)parse_bed(bytes.substr(0, n), "inputs"), InputError) << n << " bytes";
}

// Values no generation writes, behind a right checksum (an entry written wrong): refused
// with the reason, as the slice's.
TEST(BedCacheEntry, ASphereBedOfImpossibleValuesIsRefused) {
  const auto reason = [](const coupling::BedState& bed) {
    try {
      (void)parse_bed(serialize_bed(bed, "inputs"), "inputs");
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  coupling::BedState twice = some_sphere_bed();
  twice.spheres->id[0] = twice.spheres->id[1];
  EXPECT_NE(reason(twice).find("ids are not 0..n-1"), std::string::npos) << reason(twice);
  coupling::BedState nan = some_sphere_bed();
  nan.spheres->velocity_m_per_s[1].z = std::nan("");
  EXPECT_NE(reason(nan).find("not finite"), std::string::npos) << reason(nan);
  coupling::BedState empty = some_sphere_bed();
  empty.spheres = dem::SphereSystemState{};
  EXPECT_NE(reason(empty).find("particle count"), std::string::npos) << reason(empty);
}

TEST(BedCacheEntry, AnEntryOfOtherInputsIsRefused) {
  const std::string bytes = serialize_bed(some_bed(), "inputs a");
  EXPECT_THROW((void)parse_bed(bytes, "inputs b"), InputError);
}

TEST_F(BedCacheFolder, StoresOnceAndFindsTheBed) {
  const BedCache cache(folder_);
  std::string note;
  EXPECT_FALSE(cache.find(spec_, note));
  EXPECT_TRUE(note.empty()) << note;
  EXPECT_NE(cache.store(spec_, some_bed()).find("stored in"), std::string::npos);
  const std::string first = read(cache.entry(coupling::bed_cache_key(spec_)));
  const std::optional<coupling::BedState> found = cache.find(spec_, note);
  ASSERT_TRUE(found);
  expect_same(*found, some_bed());
  // A second store of the same bed (another sweep case) keeps the first entry.
  EXPECT_NE(cache.store(spec_, some_bed(0.3)).find("first; kept"), std::string::npos);
  EXPECT_EQ(read(cache.entry(coupling::bed_cache_key(spec_))), first);
  EXPECT_EQ(n_entries(), 1U);
}

TEST_F(BedCacheFolder, ADamagedEntryIsReportedAndReplaced) {
  const BedCache cache(folder_);
  (void)cache.store(spec_, some_bed());
  const std::filesystem::path entry = cache.entry(coupling::bed_cache_key(spec_));
  std::string bytes = read(entry);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 1);
  std::ofstream(entry, std::ios::binary | std::ios::trunc) << bytes;
  std::string note;
  EXPECT_FALSE(cache.find(spec_, note));
  EXPECT_NE(note.find("checksum"), std::string::npos) << note;
  EXPECT_NE(note.find("generating the bed again"), std::string::npos) << note;
  EXPECT_NE(cache.store(spec_, some_bed()).find("replaced"), std::string::npos);
  const std::optional<coupling::BedState> found = cache.find(spec_, note);
  ASSERT_TRUE(found);
  expect_same(*found, some_bed());
  EXPECT_EQ(n_entries(), 1U);
}

// Processes, as the sweep's cases and MPI ranks are: all store at once (released together
// by a pipe); exactly one stores, the entry is one of theirs, whole, and nothing else is
// left in the folder.
TEST_F(BedCacheFolder, ConcurrentWritersLeaveOneWholeEntry) {
  const BedCache cache(folder_);
  std::filesystem::create_directories(folder_);
  constexpr int n_writers = 6;
  int gate[2];
  ASSERT_EQ(::pipe(gate), 0);
  std::vector<pid_t> children;
  for (int w = 0; w < n_writers; ++w) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(gate[1]);
      char go = 0;
      (void)!::read(gate[0], &go, 1);  // returns 0 when the parent closes the pipe
      const std::string line = cache.store(spec_, some_bed(0.1 + 0.01 * w));
      ::_exit(line.find("stored in") != std::string::npos ? 0
              : line.find("kept") != std::string::npos    ? 1
                                                          : 2);
    }
    children.push_back(pid);
  }
  ::close(gate[0]);
  ::close(gate[1]);  // all children go
  int n_stored = 0;
  int n_kept = 0;
  for (const pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    n_stored += WEXITSTATUS(status) == 0;
    n_kept += WEXITSTATUS(status) == 1;
  }
  EXPECT_EQ(n_stored, 1);
  EXPECT_EQ(n_kept, n_writers - 1);
  std::string note;
  const std::optional<coupling::BedState> found = cache.find(spec_, note);
  ASSERT_TRUE(found) << note;
  EXPECT_EQ(n_entries(), 1U);  // no temporary file left
}

TEST_F(BedCacheFolder, AFolderThatCannotBeWrittenDoesNotStopTheRun) {
  std::filesystem::create_directories(folder_);
  std::ofstream(folder_ / "file") << "not a folder\n";
  const BedCache cache(folder_ / "file" / "beds");
  std::string line;
  EXPECT_NO_THROW(line = cache.store(spec_, some_bed()));
  EXPECT_NE(line.find("not stored"), std::string::npos) << line;
  std::string note;
  EXPECT_FALSE(cache.find(spec_, note));
}

TEST(BedCacheLocation, FromTheEnvironment) {
  const auto keep = [](const char* name) {
    const char* value = std::getenv(name);
    return value ? std::optional<std::string>(value) : std::nullopt;
  };
  const auto own = keep("HGMF_CACHE_DIR");
  const auto xdg = keep("XDG_CACHE_HOME");
  const auto home = keep("HOME");
  // Folders under the test's temporary directory (only the names matter: nothing is made).
  const std::string root = ::testing::TempDir() + "bed_cache_location";
  ::setenv("HOME", (root + "/home").c_str(), 1);
  ::unsetenv("XDG_CACHE_HOME");
  ::unsetenv("HGMF_CACHE_DIR");
  EXPECT_EQ(default_bed_cache_folder(), root + "/home/.cache/hgmf/beds");
  ::setenv("XDG_CACHE_HOME", (root + "/xdg").c_str(), 1);
  EXPECT_EQ(default_bed_cache_folder(), root + "/xdg/hgmf/beds");
  ::setenv("HGMF_CACHE_DIR", (root + "/own").c_str(), 1);
  EXPECT_EQ(default_bed_cache_folder(), root + "/own");
  const auto restore = [](const char* name, const std::optional<std::string>& value) {
    if (value)
      ::setenv(name, value->c_str(), 1);
    else
      ::unsetenv(name);
  };
  restore("HGMF_CACHE_DIR", own);
  restore("XDG_CACHE_HOME", xdg);
  restore("HOME", home);
}

}  // namespace
}  // namespace hgmf::io
