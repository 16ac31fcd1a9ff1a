#pragma once
// What a checkpoint of `hgmf run` belongs to: the whole resolved case (every key of the
// schema, canonical_case_lines; for a key naming a file, also a hash of the file's
// content), the program's version and the checkpoint format's version.  Any difference
// refuses a resume: the simplest rule that is honest, since a key that looks harmless
// (an output interval) still changes where the run records and checkpoints.  coupling
// stores the identity and compares its fingerprint; it never reads the case.
#include <string>
#include <string_view>
#include <vector>

#include "coupling/coupled_run.hpp"
#include "io/case_spec.hpp"

namespace hgmf::io {

/// The identity: description = a header line with the versions, then the canonical case
/// lines (and "key.content = fnv1a:<hex>" after a file key); fingerprint = FNV-1a 64 of
/// the description.
[[nodiscard]] coupling::CheckpointIdentity checkpoint_identity(const CaseSpec& spec);

/// What differs between the identity stored in a checkpoint and the current one, one line
/// per key ("sheet.strength_coefficient: \"700000000 Pa\" in the checkpoint, \"791590000
/// Pa\" now"), the versions first; empty when the two descriptions agree.  Keys are read
/// from the descriptions' lines, so a stored description of another layout still
/// compares key by key.
[[nodiscard]] std::vector<std::string> identity_differences(std::string_view stored,
                                                            std::string_view current);

}  // namespace hgmf::io
