#include "io/case_writer.hpp"

#include <charconv>
#include <string_view>

#include <fmt/format.h>

#include "io/case_schema.hpp"

namespace hgmf::io {
namespace {

/// A TOML basic string: quotes, backslashes and control characters escaped, so that any
/// path (tabs, line breaks) reads back.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned>(byte));
    } else {
      out += c;
    }
  }
  return out + '"';
}

/// The shortest text that reads back to the same double, in plain or scientific notation.
/// A plain form without '.' or exponent is a TOML integer, which must fit in 64 bits; a
/// long one ("1234567890123456774144") is written in scientific notation instead.
std::string shortest(const double value) {
  char plain[64];
  char scientific[64];
  const auto plain_end = std::to_chars(plain, plain + sizeof plain, value).ptr;
  const auto scientific_end = std::to_chars(scientific, scientific + sizeof scientific, value,
                                            std::chars_format::scientific)
                                  .ptr;
  const std::string_view plain_text(plain, static_cast<std::size_t>(plain_end - plain));
  const bool integer_form = plain_text.find_first_of(".eE") == std::string_view::npos;
  constexpr std::size_t max_integer_digits = 18;  // |value| < 1e18 fits in int64
  if (scientific_end - scientific < plain_end - plain ||
      (integer_form && plain_text.size() > max_integer_digits))
    return std::string(scientific, scientific_end);
  return std::string(plain_text);
}

std::string si_value_toml(const KeyDeclaration& declaration, const Value& value) {
  switch (declaration.kind) {
    case KeyKind::quantity:
      return quoted(fmt::format("{} {}", shortest(std::get<double>(value)), declaration.unit));
    case KeyKind::number:
      return shortest(std::get<double>(value));
    case KeyKind::integer:
      return fmt::format("{}", std::get<std::int64_t>(value));
    case KeyKind::boolean:
      return std::get<bool>(value) ? "true" : "false";
    case KeyKind::choice:
    case KeyKind::path:
      return quoted(std::get<std::string>(value));
    case KeyKind::quantity_list:
    case KeyKind::number_list: {
      std::string out = "[";
      const auto& values = std::get<std::vector<double>>(value);
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) out += ", ";
        out += declaration.kind == KeyKind::quantity_list
                   ? quoted(fmt::format("{} {}", shortest(values[i]), declaration.unit))
                   : shortest(values[i]);
      }
      return out + "]";
    }
  }
  return {};
}

/// " (allowed: in [a, b] unit)" for the keys with a range (the bounds in SI), so that the
/// help text shows the bounds the reader enforces.
std::string allowed(const KeyDeclaration& declaration) {
  const Range& range = declaration.range;
  if (!range.min && !range.max) return {};
  return fmt::format(" (allowed: {})", range.describe(declaration.unit));
}

template <class ValueText>
std::string write_tables(const std::string& heading, ValueText value_text) {
  std::string out = heading;
  std::string section;
  for (const auto& declaration : case_schema()) {
    const auto dot = declaration.key.rfind('.');
    const std::string key_section = declaration.key.substr(0, dot);
    const std::string name = declaration.key.substr(dot + 1);
    if (key_section != section) {
      section = key_section;
      out += fmt::format("\n[{}]\n", section);
    }
    const std::string assignment = fmt::format("{} = {}", name, value_text(declaration));
    out += fmt::format("{:<44} # {}{}\n", assignment, declaration.help, allowed(declaration));
  }
  return out;
}

}  // namespace

std::string resolved_case_toml(const CaseSpec& spec) {
  return write_tables("# hgmf case, resolved: every key, SI units (temperatures in degC)\n",
                      [&](const KeyDeclaration& declaration) {
                        return si_value_toml(declaration, declaration.read(spec));
                      });
}

std::string default_case_toml() {
  return write_tables(
      "# hgmf built-in default case: the conical part of the source study (250 degC,\n"
      "# D0 = 125 mm, blank-holder gap 1.15 t0).  Every quantity carries its unit.\n",
      [](const KeyDeclaration& declaration) { return declaration.default_toml; });
}

std::string canonical_case_lines(const CaseSpec& spec) {
  std::string out;
  for (const auto& declaration : case_schema())
    out += fmt::format("{} = {}\n", declaration.key,
                       si_value_toml(declaration, declaration.read(spec)));
  return out;
}

}  // namespace hgmf::io
