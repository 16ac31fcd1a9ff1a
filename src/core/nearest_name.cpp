#include "core/nearest_name.hpp"

#include <algorithm>

namespace hgmf {

std::size_t edit_distance(const std::string_view a, const std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> nearest_name(const std::string_view name,
                                        const std::vector<std::string_view>& candidates,
                                        const std::size_t max_distance) {
  constexpr std::size_t longest_correctable = 100;
  if (name.size() > longest_correctable) return std::nullopt;
  std::optional<std::string> nearest;
  std::size_t best = max_distance;
  for (const std::string_view candidate : candidates) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < best) {
      best = distance;
      nearest = std::string(candidate);
    }
  }
  return nearest;
}

}  // namespace hgmf
