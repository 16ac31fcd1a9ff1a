#pragma once
// The cases of `hgmf sweep`: the cross product of --vary KEY=V1,V2,... lists, each value
// checked by the case schema before anything runs.
#include <string>
#include <vector>

namespace hgmf::app {

struct VariedKey {
  std::string key;
  std::vector<std::string> values;  ///< as the user wrote them ("200 degC")
};

struct SweepCase {
  std::size_t index = 0;
  std::string folder_name;               ///< "003_temperature-250degC_holder_gap_ratio-1.15"
  std::vector<std::string> assignments;  ///< "KEY=VALUE", one per varied key
  std::vector<std::string> values;       ///< the varied values, in key order
};

/// Parses one --vary argument "KEY=V1,V2,...".  Values are split at commas; a list-valued
/// key cannot be varied.  Throws hgmf::InputError naming the key.
[[nodiscard]] VariedKey parse_vary(const std::string& argument);

/// The cross product, the first key varying slowest.  Throws InputError for a key given twice.
[[nodiscard]] std::vector<SweepCase> plan_sweep(const std::vector<VariedKey>& varied);

}  // namespace hgmf::app
