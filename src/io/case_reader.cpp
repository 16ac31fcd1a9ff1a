#include "io/case_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/errors.hpp"
#include "core/nearest_name.hpp"
#include "core/units.hpp"
#include "io/case_schema.hpp"
#include "io/toml_prescan.hpp"

namespace hgmf::io {
namespace {

constexpr std::uintmax_t max_case_file_bytes = 4u << 20;

std::string unknown_key_message(const std::string_view key) {
  std::vector<std::string_view> keys;
  for (const auto& declaration : case_schema()) keys.push_back(declaration.key);
  if (const auto nearest = nearest_name(key, keys))
    return fmt::format("unknown key; did you mean '{}'?", *nearest);
  return "unknown key (`hgmf show-default` lists every key)";
}

/// The sections of the schema: every dotted prefix of a key ("sheet" of "sheet.thickness").
std::vector<std::string> schema_sections() {
  std::vector<std::string> sections;
  for (const auto& declaration : case_schema())
    for (auto dot = declaration.key.find('.'); dot != std::string::npos;
         dot = declaration.key.find('.', dot + 1)) {
      std::string section = declaration.key.substr(0, dot);
      if (std::find(sections.begin(), sections.end(), section) == sections.end())
        sections.push_back(std::move(section));
    }
  return sections;
}

/// A table that is no section of the schema ("[shet]"), with the nearest section.  (Its
/// keys' full names would be no nearer to a key than its name is to a section.)
std::string unknown_section_message(const std::string& name) {
  const std::vector<std::string> sections = schema_sections();
  const std::vector<std::string_view> candidates(sections.begin(), sections.end());
  if (const auto nearest = nearest_name(name, candidates))
    return fmt::format("unknown section [{}]; did you mean '[{}]'?", name, *nearest);
  return fmt::format("unknown section [{}] (`hgmf show-default` lists every section)", name);
}

struct ValueSource {
  std::string file;
  int line = 0;
  std::filesystem::path base_directory;  ///< for relative file names
};

[[noreturn]] void fail(const ValueSource& source, const KeyDeclaration& declaration,
                       const std::string& problem) {
  throw InputError(source.file, source.line, declaration.key,
                   fmt::format("{}; expected {}", problem, describe_expected(declaration)));
}

void check_range(const ValueSource& source, const KeyDeclaration& declaration, const double value,
                 const std::string_view shown) {
  if (!declaration.range.contains(value))
    fail(source, declaration, fmt::format("{} is out of range", shown));
}

std::string shown_value(const toml::node& node) {
  if (const auto* text = node.as_string()) return fmt::format("\"{}\"", text->get());
  std::ostringstream stream;
  if (const auto* value = node.as_floating_point())
    stream << value->get();
  else if (const auto* integer = node.as_integer())
    stream << integer->get();
  else if (const auto* flag = node.as_boolean())
    stream << (flag->get() ? "true" : "false");
  else if (node.is_array())
    stream << "an array";
  else if (node.is_table())
    stream << "a table";
  else
    stream << "a date or time";
  return stream.str();
}

double parse_quantity_node(const ValueSource& source, const KeyDeclaration& declaration,
                           const toml::node& node) {
  const auto* text = node.as_string();
  if (!text) {
    if (node.is_number())
      fail(source, declaration, fmt::format("{} has no unit", shown_value(node)));
    fail(source, declaration, fmt::format("{} is not a quantity", shown_value(node)));
  }
  // Not units::parse_as: its message says what was expected, and fail() says that
  // (with an example and the range) once already.
  units::Quantity quantity;
  try {
    quantity = units::parse_quantity(text->get());
  } catch (const std::invalid_argument& error) {
    fail(source, declaration, error.what());
  }
  if (quantity.dimension != units::parse_unit(declaration.unit).dimension) {
    if (quantity.dimension.is_dimensionless())
      fail(source, declaration, fmt::format("\"{}\" has no unit", text->get()));
    fail(source, declaration,
         fmt::format("\"{}\" has the wrong unit (its dimension is {})", text->get(),
                     units::describe(quantity.dimension)));
  }
  const double value = quantity.value;
  check_range(source, declaration, value, fmt::format("\"{}\"", text->get()));
  return value;
}

double parse_number_node(const ValueSource& source, const KeyDeclaration& declaration,
                         const toml::node& node) {
  double value = 0.0;
  if (const auto* floating = node.as_floating_point()) {
    value = floating->get();
    if (!std::isfinite(value)) fail(source, declaration, "the value is not finite");
  } else if (const auto* integer = node.as_integer()) {
    value = static_cast<double>(integer->get());
  } else if (const auto* text = node.as_string()) {
    units::Quantity quantity;
    try {
      quantity = units::parse_quantity(text->get());
    } catch (const std::invalid_argument& error) {
      fail(source, declaration, error.what());
    }
    if (!quantity.dimension.is_dimensionless())
      fail(source, declaration, fmt::format("\"{}\" has a unit", text->get()));
    value = quantity.value;
  } else {
    fail(source, declaration, fmt::format("{} is not a number", shown_value(node)));
  }
  check_range(source, declaration, value, shown_value(node));
  return value;
}

Value convert(const ValueSource& source, const KeyDeclaration& declaration,
              const toml::node& node) {
  switch (declaration.kind) {
    case KeyKind::quantity:
      return parse_quantity_node(source, declaration, node);
    case KeyKind::number:
      return parse_number_node(source, declaration, node);
    case KeyKind::integer: {
      const auto* integer = node.as_integer();
      if (!integer)
        fail(source, declaration, fmt::format("{} is not an integer", shown_value(node)));
      check_range(source, declaration, static_cast<double>(integer->get()), shown_value(node));
      return std::int64_t{integer->get()};
    }
    case KeyKind::boolean: {
      const auto* flag = node.as_boolean();
      if (!flag)
        fail(source, declaration, fmt::format("{} is not true or false", shown_value(node)));
      return bool{flag->get()};
    }
    case KeyKind::choice: {
      const auto* text = node.as_string();
      if (!text) fail(source, declaration, fmt::format("{} is not a string", shown_value(node)));
      const auto& choices = declaration.choices;
      if (std::find(choices.begin(), choices.end(), text->get()) == choices.end())
        fail(source, declaration, fmt::format("\"{}\" is not a choice", text->get()));
      return std::string{text->get()};
    }
    case KeyKind::path: {
      const auto* text = node.as_string();
      if (!text) fail(source, declaration, fmt::format("{} is not a string", shown_value(node)));
      std::filesystem::path file = text->get();
      if (!file.empty() && file.is_relative() && !source.base_directory.empty())
        file = source.base_directory / file;
      return file.string();
    }
    case KeyKind::quantity_list:
    case KeyKind::number_list: {
      const auto* array = node.as_array();
      if (!array) fail(source, declaration, fmt::format("{} is not an array", shown_value(node)));
      if (array->empty()) fail(source, declaration, "the array is empty");
      std::vector<double> values;
      for (const auto& element : *array)
        values.push_back(declaration.kind == KeyKind::quantity_list
                             ? parse_quantity_node(source, declaration, element)
                             : parse_number_node(source, declaration, element));
      return values;
    }
  }
  fail(source, declaration, "unsupported key kind");
}

void assign_from_node(LoadedCase& loaded, const KeyDeclaration& declaration, const toml::node& node,
                      const ValueSource& source) {
  declaration.assign(loaded.spec, convert(source, declaration, node));
  loaded.origins[declaration.key] = ValueOrigin{source.file, source.line};
}

void read_table(LoadedCase& loaded, const toml::table& table, const std::string& prefix,
                const std::string& file, const std::filesystem::path& base_directory) {
  for (const auto& [name, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(name.str()) : fmt::format("{}.{}", prefix, name.str());
    const int line = static_cast<int>(node.source().begin.line);
    const KeyDeclaration* declaration = find_key(key);
    if (!declaration) {
      const bool is_section =
          std::any_of(case_schema().begin(), case_schema().end(),
                      [&](const KeyDeclaration& d) { return d.key.rfind(key + ".", 0) == 0; });
      if (is_section) {
        if (const auto* inner = node.as_table()) {
          read_table(loaded, *inner, key, file, base_directory);
          continue;
        }
        throw InputError(
            file, line, key,
            node.is_array_of_tables()
                ? fmt::format("an array of tables [[{}]]; expected one table [{}]", key, key)
                : fmt::format("{} is not a table; expected the section [{}]", shown_value(node),
                              key));
      }
      if (node.is_table()) throw InputError(file, line, key, unknown_section_message(key));
      throw InputError(file, line, key, unknown_key_message(key));
    }
    assign_from_node(loaded, *declaration, node, ValueSource{file, line, base_directory});
  }
}

std::string read_text_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code error;
  if (!std::filesystem::exists(file, error))
    throw InputError(name, 0, {}, "the case file does not exist");
  if (std::filesystem::is_directory(file, error))
    throw InputError(name, 0, {}, "is a folder, expected a TOML case file");
  const auto size = std::filesystem::file_size(file, error);
  if (error) throw InputError(name, 0, {}, "cannot read the case file: " + error.message());
  if (size > max_case_file_bytes)
    throw InputError(name, 0, {}, fmt::format("is {} bytes, too large for a case file", size));
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw InputError(name, 0, {}, "cannot open the case file");
  std::ostringstream content;
  content << stream.rdbuf();
  std::string text = content.str();
  if (text.find('\0') != std::string::npos)
    throw InputError(name, 0, {}, "is a binary file, expected a TOML case file");
  return text;
}

std::string strip_quotes(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') &&
      text.back() == text.front())
    text = text.substr(1, text.size() - 2);
  return std::string(text);
}

/// Whether `text` is well-formed UTF-8 (as TOML requires of a case file; a --set value
/// must be too, or `hgmf check` would print a case that does not read back).
bool is_valid_utf8(const std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    std::size_t n_continuation = 0;
    std::uint32_t code_point = 0;
    if (byte < 0x80) {
      ++i;
      continue;
    } else if ((byte & 0xE0) == 0xC0) {
      n_continuation = 1;
      code_point = byte & 0x1Fu;
    } else if ((byte & 0xF0) == 0xE0) {
      n_continuation = 2;
      code_point = byte & 0x0Fu;
    } else if ((byte & 0xF8) == 0xF0) {
      n_continuation = 3;
      code_point = byte & 0x07u;
    } else {
      return false;
    }
    if (i + n_continuation >= text.size()) return false;  // cut off
    for (std::size_t k = 1; k <= n_continuation; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return false;
      code_point = (code_point << 6) | (next & 0x3Fu);
    }
    constexpr std::uint32_t smallest[] = {0, 0x80, 0x800, 0x10000};
    if (code_point < smallest[n_continuation] || code_point > 0x10FFFF ||
        (code_point >= 0xD800 && code_point <= 0xDFFF))
      return false;  // overlong, beyond Unicode, or a surrogate
    i += n_continuation + 1;
  }
  return true;
}

/// The TOML node a --set value stands for, by the key's kind.
toml::table override_node(const KeyDeclaration& declaration, const std::string_view value_text) {
  toml::table holder;
  const std::string stripped = strip_quotes(value_text);
  const auto as_toml = [&]() -> std::optional<toml::table> {
    const std::string text = fmt::format("value = {}", value_text);
    try {
      check_toml_nesting(text, "--set");
      return toml::parse(text);
    } catch (const InputError&) {
      return std::nullopt;
    } catch (const toml::parse_error&) {
      return std::nullopt;
    }
  };
  switch (declaration.kind) {
    case KeyKind::quantity:
    case KeyKind::choice:
    case KeyKind::path:
      holder.insert("value", stripped);
      return holder;
    case KeyKind::number:
    case KeyKind::integer:
    case KeyKind::boolean:
      if (auto parsed = as_toml()) return *parsed;
      holder.insert("value", stripped);
      return holder;
    case KeyKind::quantity_list:
    case KeyKind::number_list: {
      if (!stripped.empty() && stripped.front() == '[')
        if (auto parsed = as_toml()) return *parsed;
      toml::array array;
      std::string_view rest = stripped;
      while (!rest.empty()) {
        const auto comma = rest.find(',');
        const std::string element = strip_quotes(rest.substr(0, comma));
        array.push_back(element);
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
      }
      holder.insert("value", std::move(array));
      return holder;
    }
  }
  return holder;
}

}  // namespace

CaseSpec default_case() {
  // Parsed once (every load starts from it; a sweep or a fuzz test loads thousands).
  static const CaseSpec defaults = [] {
    CaseSpec spec;
    for (const auto& declaration : case_schema()) {
      const toml::table parsed = toml::parse(fmt::format("value = {}", declaration.default_toml));
      declaration.assign(spec,
                         convert(ValueSource{"default", 0, {}}, declaration, *parsed.get("value")));
    }
    return spec;
  }();
  return defaults;
}

void apply_override(LoadedCase& loaded, const std::string_view assignment,
                    const std::string& option) {
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos)
    throw InputError(option, 0, std::string(assignment), "expected KEY=VALUE");
  const std::string key = strip_quotes(assignment.substr(0, equals));
  const KeyDeclaration* declaration = find_key(key);
  if (!declaration) throw InputError(option, 0, key, unknown_key_message(key));
  const std::string_view value_text = assignment.substr(equals + 1);
  if (!is_valid_utf8(value_text))
    throw InputError(
        option, 0, key,
        fmt::format("the value is not valid UTF-8; expected {}", describe_expected(*declaration)));
  const toml::table holder = override_node(*declaration, value_text);
  if (!holder.get("value"))
    throw InputError(option, 0, key,
                     fmt::format("no value given; expected {}", describe_expected(*declaration)));
  assign_from_node(loaded, *declaration, *holder.get("value"),
                   ValueSource{option, 0, std::filesystem::current_path()});
}

LoadedCase load_case_text(const std::string_view text, const std::filesystem::path& file,
                          const std::vector<std::string>& overrides) {
  LoadedCase loaded{default_case(), {}, "built-in default case"};
  const std::string name = file.string();
  toml::table table;
  check_toml_nesting(text, name);
  try {
    table = toml::parse(text, name);
  } catch (const toml::parse_error& error) {
    throw InputError(name, static_cast<int>(error.source().begin.line), {},
                     fmt::format("not valid TOML: {}", error.description()));
  }
  read_table(loaded, table, {}, name, file.parent_path());
  loaded.label = name;
  for (const auto& assignment : overrides) apply_override(loaded, assignment);
  check_consistency(loaded);
  loaded.resolved = resolve_case(loaded);
  return loaded;
}

LoadedCase load_case(const std::optional<std::filesystem::path>& file,
                     const std::vector<std::string>& overrides) {
  if (file) return load_case_text(read_text_file(*file), *file, overrides);
  LoadedCase loaded{default_case(), {}, "built-in default case"};
  for (const auto& assignment : overrides) apply_override(loaded, assignment);
  check_consistency(loaded);
  loaded.resolved = resolve_case(loaded);
  return loaded;
}

void fail_at(const LoadedCase& loaded, const std::vector<std::string>& keys,
             const std::string& message, const bool missing_first) {
  if (keys.empty()) throw InputError(loaded.label, 0, {}, message);
  std::string others;
  const std::string* blamed = &keys.front();
  const std::string* located = &keys.front();
  for (const auto& key : keys) {
    if (loaded.origins.count(key) != 0) {
      located = &key;
      break;
    }
  }
  if (!missing_first) blamed = located;
  for (const auto& key : keys)
    if (&key != blamed) others += (others.empty() ? "" : ", ") + key;
  const std::string text = others.empty() ? message : fmt::format("{} (with {})", message, others);
  const auto origin = loaded.origins.find(*located);
  if (origin == loaded.origins.end()) throw InputError(loaded.label, 0, *blamed, text);
  throw InputError(origin->second.file, origin->second.line, *blamed, text);
}

void check_consistency(const LoadedCase& loaded) {
  const CaseSpec& spec = loaded.spec;
  if (spec.sheet.flow_model == "table" && spec.sheet.flow_table_file.empty())
    fail_at(loaded, {"sheet.flow_table", "sheet.flow_model"},
            "sheet.flow_model = \"table\" needs a flow-curve file here", true);
  if (spec.flc.method == "table" && spec.flc.table_file.empty())
    fail_at(loaded, {"flc.table", "flc.method"}, "flc.method = \"table\" needs an FLC file here",
            true);
  if (spec.flc.path_ratio_min >= spec.flc.path_ratio_max)
    fail_at(loaded, {"flc.path_ratio_min", "flc.path_ratio_max"},
            "flc.path_ratio_min must be below flc.path_ratio_max");
}

}  // namespace hgmf::io
