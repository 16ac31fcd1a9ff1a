#pragma once
// "Did you mean" hints: the known name nearest to a misspelt one (a case key, a section, a
// subcommand), by edit distance.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hgmf {

/// Levenshtein distance: the fewest single-character insertions, deletions and
/// substitutions that turn `a` into `b`.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `name`, if one is fewer than `max_distance` edits away (the first
/// of equally near ones); none for a `name` longer than any name worth correcting (the
/// distance costs the product of the lengths).
[[nodiscard]] std::optional<std::string> nearest_name(
    std::string_view name, const std::vector<std::string_view>& candidates,
    std::size_t max_distance = 4);

}  // namespace hgmf
