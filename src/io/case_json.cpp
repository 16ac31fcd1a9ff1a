#include "io/case_json.hpp"

#include <nlohmann/json.hpp>
#include <variant>

#include "io/case_schema.hpp"

namespace hgmf::io {

namespace {

nlohmann::ordered_json error_detail(const InputError& error) {
  nlohmann::ordered_json detail;
  detail["file"] =
      error.file().empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(error.file());
  detail["line"] =
      error.line() > 0 ? nlohmann::ordered_json(error.line()) : nlohmann::ordered_json(nullptr);
  detail["key"] =
      error.key().empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(error.key());
  detail["message"] = error.detail();
  detail["text"] = error.what();
  return detail;
}

}  // namespace

std::string case_json(const LoadedCase& loaded) {
  nlohmann::ordered_json keys = nlohmann::ordered_json::object();
  for (const KeyDeclaration& declaration : case_schema()) {
    nlohmann::ordered_json entry;
    std::visit([&](const auto& value) { entry["value"] = value; }, declaration.read(loaded.spec));
    entry["unit"] = declaration.unit;
    const auto origin = loaded.origins.find(declaration.key);
    if (origin == loaded.origins.end()) {
      entry["from"] = "default";
    } else if (origin->second.line > 0) {
      entry["from"] = origin->second.file + ":" + std::to_string(origin->second.line);
    } else {
      entry["from"] = origin->second.file;
    }
    keys[declaration.key] = std::move(entry);
  }
  nlohmann::ordered_json json;
  json["valid"] = true;
  json["case"] = loaded.label;
  json["keys"] = std::move(keys);
  // The commands that refuse the case's sector (io::command_refusals); the others run it.
  nlohmann::ordered_json refusals = nlohmann::ordered_json::array();
  for (const CommandRefusal& refusal : command_refusals(loaded.resolved))
    refusals.push_back({{"commands", refusal.commands}, {"error", error_detail(refusal.error)}});
  json["refusals"] = std::move(refusals);
  return json.dump(2) + "\n";
}

std::string input_error_json(const InputError& error) {
  nlohmann::ordered_json json;
  json["valid"] = false;
  json["error"] = error_detail(error);
  return json.dump(2) + "\n";
}

}  // namespace hgmf::io
