#pragma once
// The one table of case keys: each key with its kind, unit, default, allowed range or
// choices, help text and the CaseSpec field it fills (the deal.II ParameterHandler
// pattern, style.md R8).  Reading, checking, --set, `hgmf check` and `hgmf show-default`
// all work from this table.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "io/case_spec.hpp"

namespace hgmf::io {

enum class KeyKind {
  quantity,       ///< a string "<number> <unit>" of the key's dimension
  number,         ///< a plain (dimensionless) number, TOML number or string
  integer,        ///< a TOML integer
  boolean,        ///< true / false
  choice,         ///< one string out of a list
  path,           ///< a file name (may be empty: not given)
  quantity_list,  ///< an array of quantity strings
  number_list,    ///< an array of plain numbers
};

/// A checked value, SI (temperatures in degC).
using Value = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

/// Allowed interval of a numeric value (in SI), open or closed at each end.
struct Range {
  std::optional<double> min;
  std::optional<double> max;
  bool min_inclusive = true;
  bool max_inclusive = true;

  [[nodiscard]] bool contains(double value) const noexcept;
  /// "> 0 m", "in [0, 1]" ...
  [[nodiscard]] std::string describe(std::string_view unit) const;
};

struct KeyDeclaration {
  std::string key;  ///< dotted: "sheet.thickness"
  KeyKind kind;
  std::string unit;                  ///< SI unit of a quantity ("m", "N/m^2"), else empty
  std::string default_toml;          ///< the default as a TOML value, as a user would write it
  Range range;                       ///< for quantity, number, integer and the list elements
  std::vector<std::string> choices;  ///< for KeyKind::choice
  std::string help;
  std::function<void(CaseSpec&, const Value&)> assign;
  std::function<Value(const CaseSpec&)> read;
};

/// Every key, in the order show-default prints them.
[[nodiscard]] const std::vector<KeyDeclaration>& case_schema();

/// The declaration of a key, or nullptr.
[[nodiscard]] const KeyDeclaration* find_key(std::string_view key);

/// What kind of value a key takes, in words ("a length such as \"80 mm\"").
[[nodiscard]] std::string describe_expected(const KeyDeclaration& declaration);

}  // namespace hgmf::io
