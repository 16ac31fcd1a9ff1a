#pragma once
// A cheap scan of TOML text before toml++ parses it: toml++ descends recursively into
// dotted keys and table names, so a header of 50,000 dotted parts (a 100 KB file)
// overflowed the stack inside toml::parse.  hgmf's keys have two parts ("sheet.thickness")
// and flat values, so the limits below leave every real case far inside them.
#include <string>
#include <string_view>

namespace hgmf::io {

/// Dotted parts of a table name ([a.b.c]) or of a key (a.b.c = 1).
inline constexpr int max_toml_key_parts = 16;
/// Arrays and inline tables nested in one value ([[1]] is 2 deep).
inline constexpr int max_toml_value_depth = 16;

/// Throws hgmf::InputError(file, line, "", what) at the first table name or key with more
/// than max_toml_key_parts parts, or value nested deeper than max_toml_value_depth.
/// Strings (basic, literal, multi-line) and comments are skipped, so dots and brackets in
/// them do not count.  Text that is not valid TOML otherwise passes: toml++ reports it.
void check_toml_nesting(std::string_view text, const std::string& file);

}  // namespace hgmf::io
