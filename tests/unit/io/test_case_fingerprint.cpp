// The identity of a checkpoint (io/case_fingerprint.hpp): a hash of every key of the
// resolved case with the program's and the format's versions.  The fingerprint used to hash
// 22 hand-picked numbers, so a resume accepted a changed flow law, shear stiffness or
// damping and rewrote case.toml to claim the new value for the whole run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/case_fingerprint.hpp"
#include "io/case_reader.hpp"
#include "io/case_schema.hpp"

namespace hgmf::io {
namespace {

coupling::CheckpointIdentity identity_with(const std::vector<std::string>& overrides) {
  return checkpoint_identity(load_case(std::nullopt, overrides).spec);
}

TEST(CaseFingerprint, EveryKeyChangesIt) {
  const auto base = identity_with({});
  EXPECT_EQ(identity_with({}).fingerprint, base.fingerprint);
  for (const std::string assignment :
       {"sheet.strength_coefficient=700 MPa", "bed.shear_stiffness=2e8 N/m^2",
        "bed.local_damping=0.5", "coupling.record_interval=0.5 mm",
        "coupling.checkpoint_interval=30 s", "process.temperature=251 degC"}) {
    const auto changed = identity_with({assignment});
    EXPECT_NE(changed.fingerprint, base.fingerprint) << assignment;
    const auto differences = identity_differences(base.description, changed.description);
    ASSERT_EQ(differences.size(), 1U) << assignment;
    EXPECT_EQ(differences[0].rfind(assignment.substr(0, assignment.find('=')) + ":", 0), 0U)
        << differences[0];
  }
  // Every schema key is in the description.
  for (const auto& declaration : case_schema())
    EXPECT_NE(base.description.find("\n" + declaration.key + " = "), std::string::npos)
        << declaration.key;
}

TEST(CaseFingerprint, TheContentOfAFileKeyCounts) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("hgmf_fingerprint_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file) << "minor_strain,major_strain\n0,0.2\n";
  const auto before = identity_with({"flc.table=" + file.string()});
  std::ofstream(file) << "minor_strain,major_strain\n0,0.3\n";
  const auto after = identity_with({"flc.table=" + file.string()});
  EXPECT_NE(before.fingerprint, after.fingerprint);
  const auto differences = identity_differences(before.description, after.description);
  ASSERT_EQ(differences.size(), 1U);
  EXPECT_NE(differences[0].find("flc.table.content"), std::string::npos);
  std::filesystem::remove(file);
}

TEST(CaseFingerprint, DifferencesNameVersionsAndMissingKeys) {
  const std::string stored = "hgmf = \"0.0.9 (checkpoint format 3)\"\na.b = 1\nold.key = 2\n";
  const std::string current = "hgmf = \"0.1.0 (checkpoint format 4)\"\na.b = 1\nnew.key = 3\n";
  const auto differences = identity_differences(stored, current);
  ASSERT_EQ(differences.size(), 3U);
  EXPECT_NE(differences[0].find("written by hgmf"), std::string::npos);
  EXPECT_NE(differences[1].find("new.key: not in the checkpoint"), std::string::npos);
  EXPECT_NE(differences[2].find("old.key"), std::string::npos);
  EXPECT_TRUE(identity_differences(current, current).empty());
}

}  // namespace
}  // namespace hgmf::io
