// Checkpoints (coupling/checkpoint.hpp) of a small model built from a lattice of particles
// (no bed generation: fast, under ASan too): the bytes round-trip; any damage is refused
// with hgmf::InputError (the checksum: a checkpoint used to have none, so one flipped byte
// gave a resume with other results and exit 0); and bytes mutated behind a recomputed
// checksum (what no disk error makes, the worst a file can hold) are refused or restored,
// never a crash, another exception or undefined behaviour (run under ASan and UBSan too).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <typeinfo>

#include "core/errors.hpp"
#include "core/fnv1a.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/process_model.hpp"
#include "fuzz_budget.hpp"
#include "support/coupling_defaults.hpp"

namespace hgmf::coupling {
namespace {

CoupledSpec tiny_spec() {
  // Beads of 0.23 to 0.7 mm (twice the default amplification).
  CoupledSpec spec = testing::coupled_spec({"bed.size_amplification=5", "bed.height=4 mm",
                                            "sheet.elements=20", "sheet.thickness_points=5"});
  spec.n_threads = 1;
  return spec;
}

/// Five rows of particles of the bed's sizes on the sheet, and the punch on them.
std::unique_ptr<ProcessModel> tiny_model(const CoupledSpec& spec) {
  std::vector<ParticleRecord> particles;
  const std::vector<double> diameters = spec.bed.diameters_m();
  const double d_max = *std::max_element(diameters.begin(), diameters.end()) * 1.001;
  for (int row = 0; row < 5; ++row) {
    for (int column = 0; (column + 1) * d_max < spec.tooling.holder_inner_radius_m; ++column) {
      const double radius =
          0.5 *
          diameters[static_cast<std::size_t>((row + column) % static_cast<int>(diameters.size()))];
      ParticleRecord p;
      p.position_m = {(column + 0.5) * d_max, spec.tooling.sheet_thickness_m + (row + 0.5) * d_max};
      p.radius_m = radius;
      p.velocity_m_per_s = {1e-3 * column, -1e-3 * row};
      p.id = static_cast<dem::ParticleId>(particles.size());
      particles.push_back(p);
    }
  }
  auto model = rebuild_process_model(spec, particles, spec.tooling.sheet_thickness_m + 5 * d_max);
  model->slice_bed().dem.step(50);  // some contacts and springs
  model->slice_bed().dem.rebuild_lists();
  return model;
}

RunRecord tiny_record() {
  RunRecord record;
  record.stroke_m = 0.5e-3;
  record.next_record_m = 0.75e-3;
  record.next_stage_m = 5e-3;
  record.history.resize(2);
  record.history[1].stroke_m = 0.5e-3;
  Stage stage;
  stage.index = 1;
  stage.sheet.resize(3);
  stage.sheet[0].zone = "bottom";
  stage.pressure.resize(4);
  record.stages.push_back(stage);
  record.stop_reason = "";
  record.fracture.zone = "cone";
  return record;
}

const CheckpointIdentity identity{0xABCDEF, "key = value\n"};

const std::string& checkpoint_bytes() {
  static const std::string bytes = [] {
    const CoupledSpec spec = tiny_spec();
    return serialize_checkpoint(capture_checkpoint(*tiny_model(spec), tiny_record(), identity));
  }();
  return bytes;
}

std::string with_new_checksum(std::string bytes) {
  bytes.resize(bytes.size() - 8);
  const std::uint64_t checksum = fnv1a(bytes);
  bytes.append(reinterpret_cast<const char*>(&checksum), sizeof checksum);
  return bytes;
}

/// One random damage: a flipped bit, a changed byte, a cut, an inserted or removed byte,
/// a zeroed or duplicated range.
std::string damage(std::string bytes, std::mt19937_64& random) {
  const auto at = [&](const std::size_t size) {
    return static_cast<std::size_t>(random() % std::max<std::size_t>(size, 1));
  };
  switch (random() % 7) {
    case 0:
      bytes[at(bytes.size())] ^= static_cast<char>(1U << (random() % 8));
      break;
    case 1: {
      const std::size_t k = at(bytes.size());
      bytes[k] = static_cast<char>(bytes[k] + 1 + static_cast<char>(random() % 255));
      break;
    }
    case 2:
      bytes.resize(at(bytes.size()));
      break;
    case 3:
      bytes.insert(at(bytes.size() + 1), 1, static_cast<char>(random()));
      break;
    case 4:
      bytes.erase(at(bytes.size()), 1);
      break;
    case 5: {
      const std::size_t k = at(bytes.size());
      const std::size_t n = std::min<std::size_t>(1 + random() % 64, bytes.size() - k);
      bool changed = false;
      for (std::size_t i = k; i < k + n; ++i) {
        changed = changed || bytes[i] != 0;
        bytes[i] = 0;
      }
      if (!changed) bytes[k] = 1;
      break;
    }
    default: {
      const std::size_t k = at(bytes.size());
      const std::size_t n = std::min<std::size_t>(1 + random() % 64, bytes.size() - k);
      bytes.insert(k, bytes.substr(k, n));
      break;
    }
  }
  return bytes;
}

TEST(Checkpoint, RoundTripsBitForBit) {
  const std::string& bytes = checkpoint_bytes();
  const CheckpointData data = parse_checkpoint(bytes);
  EXPECT_TRUE(data.has_state);
  EXPECT_EQ(data.identity.fingerprint, identity.fingerprint);
  EXPECT_EQ(data.identity.description, identity.description);
  EXPECT_EQ(read_checkpoint_identity(bytes).fingerprint, identity.fingerprint);
  const CoupledSpec spec = tiny_spec();
  const auto restored = restore_model(spec, data);
  EXPECT_EQ(serialize_checkpoint(capture_checkpoint(*restored, data.record, identity)), bytes);
}

TEST(Checkpoint, WithoutStateHoldsTheIdentityOnly) {
  const std::string bytes = initial_checkpoint(identity);
  const CheckpointData data = parse_checkpoint(bytes);
  EXPECT_FALSE(data.has_state);
  EXPECT_EQ(data.identity.description, identity.description);
  EXPECT_THROW((void)restore_model(tiny_spec(), data), InputError);
}

TEST(Checkpoint, OtherFilesAndFormatsAreNamed) {
  // A format this hgmf does not read (the version follows the 8-byte magic).
  std::string format_next = checkpoint_bytes();
  format_next[8] = static_cast<char>(checkpoint_format_version + 1);
  const std::string next_words = fmt::format("format {}", checkpoint_format_version + 1);
  for (const auto& [bytes, words] : std::vector<std::pair<std::string, std::string>>{
           {"", "truncated"},
           {"HGMFCKP3" + std::string(100, '\0'), "older hgmf (format 3"},
           {"[sheet]\nthickness = 1\n", "not an hgmf checkpoint"},
           {format_next, next_words}}) {
    try {
      (void)parse_checkpoint(bytes);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
  }
}

TEST(CheckpointFuzz, EveryDamageIsRefused) {
  // A single changed byte always changes an FNV-1a hash (core/fnv1a.hpp); a damage that
  // moves the checksum's place is caught but for a chance of 2^-64.
  std::mt19937_64 random(31337);
  const std::string& intact = checkpoint_bytes();
  for (test::FuzzBudget budget(2000); budget.next();) {
    std::string bytes = intact;
    const int n_damages = 1 + static_cast<int>(random() % 3);
    for (int k = 0; k < n_damages; ++k) bytes = damage(bytes, random);
    if (bytes == intact) continue;
    try {
      (void)parse_checkpoint(bytes);
      ADD_FAILURE() << "a damaged checkpoint was accepted (trial " << budget.trial() << ")";
    } catch (const InputError&) {
    } catch (const std::exception& error) {
      ADD_FAILURE() << typeid(error).name() << ": " << error.what();
    }
  }
}

TEST(CheckpointFuzz, MutationsBehindAValidChecksumAreRefusedOrRestored) {
  std::mt19937_64 random(4711);
  const CoupledSpec spec = tiny_spec();
  const std::string& intact = checkpoint_bytes();
  long n_refused = 0;
  for (test::FuzzBudget budget(300); budget.next();) {
    std::string bytes = intact.substr(0, intact.size() - 8);
    const int n_damages = 1 + static_cast<int>(random() % 3);
    for (int k = 0; k < n_damages; ++k) bytes = damage(bytes, random);
    bytes = with_new_checksum(bytes + std::string(8, '\0'));
    try {
      const CheckpointData data = parse_checkpoint(bytes);
      if (data.has_state) {
        const auto model = restore_model(spec, data);
        EXPECT_EQ(model->slice_bed().dem.particles().size(), data.particles.size());
      }
    } catch (const InputError&) {
      ++n_refused;
    } catch (const std::exception& error) {
      ADD_FAILURE() << typeid(error).name() << ": " << error.what() << " (trial " << budget.trial()
                    << ")";
    }
  }
  EXPECT_GT(n_refused, 0);
}

}  // namespace
}  // namespace hgmf::coupling
