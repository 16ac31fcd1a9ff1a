#pragma once
// The coupled run's spec at the default case, or at the default case with `--set`-style
// overrides, for the tests; built by io's builders in tests/support/defaults.cpp (checked
// like `hgmf run` checks it), so that this header includes no io.
#include <string>
#include <vector>

#include "coupling/process_model.hpp"

namespace hgmf::testing {

/// The spec `hgmf run --set KEY=VALUE ...` would run (n_threads 0).  Throws
/// hgmf::InputError for a bad override.
[[nodiscard]] coupling::CoupledSpec coupled_spec(const std::vector<std::string>& overrides = {});

}  // namespace hgmf::testing
