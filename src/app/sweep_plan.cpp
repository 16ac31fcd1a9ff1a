#include "app/sweep_plan.hpp"

#include <cctype>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "io/case_schema.hpp"

namespace hgmf::app {
namespace {

std::string trimmed(std::string text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  text = text.substr(first, last - first + 1);
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"')
    text = text.substr(1, text.size() - 2);
  return text;
}

/// A folder-name-safe form of "leaf_key-value".
std::string folder_part(const std::string& key, const std::string& value) {
  std::string part = fmt::format("{}-", key.substr(key.rfind('.') + 1));
  for (const char c : value) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '.' || c == '-' || c == '_')
      part += c;
    else if (c == '/')
      part.append("per");
  }
  return part;
}

}  // namespace

VariedKey parse_vary(const std::string& argument) {
  const auto equals = argument.find('=');
  if (equals == std::string::npos)
    throw InputError("--vary", 0, argument, "expected KEY=V1,V2,...");
  VariedKey varied{trimmed(argument.substr(0, equals)), {}};
  const io::KeyDeclaration* declaration = io::find_key(varied.key);
  if (!declaration) throw InputError("--vary", 0, varied.key, "unknown key");
  if (declaration->kind == io::KeyKind::quantity_list ||
      declaration->kind == io::KeyKind::number_list)
    throw InputError("--vary", 0, varied.key, "a list-valued key cannot be varied");
  std::string rest = argument.substr(equals + 1);
  std::size_t start = 0;
  while (start <= rest.size()) {
    const auto comma = rest.find(',', start);
    const std::string value = trimmed(rest.substr(start, comma - start));
    if (value.empty()) throw InputError("--vary", 0, varied.key, "an empty value in the list");
    varied.values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return varied;
}

std::vector<SweepCase> plan_sweep(const std::vector<VariedKey>& varied) {
  for (std::size_t i = 0; i < varied.size(); ++i)
    for (std::size_t j = i + 1; j < varied.size(); ++j)
      if (varied[i].key == varied[j].key)
        throw InputError("--vary", 0, varied[i].key, "the key is varied twice");
  std::vector<SweepCase> cases{SweepCase{}};
  for (const auto& key : varied) {
    std::vector<SweepCase> expanded;
    for (const auto& partial : cases)
      for (const auto& value : key.values) {
        SweepCase next = partial;
        next.assignments.push_back(fmt::format("{}={}", key.key, value));
        next.values.push_back(value);
        expanded.push_back(std::move(next));
      }
    cases = std::move(expanded);
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    cases[i].index = i;
    std::string name = fmt::format("{:03d}", i);
    for (std::size_t k = 0; k < varied.size(); ++k)
      name = fmt::format("{}_{}", name, folder_part(varied[k].key, cases[i].values[k]));
    cases[i].folder_name = name;
  }
  return cases;
}

}  // namespace hgmf::app
