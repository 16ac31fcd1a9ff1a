#include "io/case_fingerprint.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "core/fnv1a.hpp"
#include "core/version.hpp"
#include "coupling/checkpoint.hpp"
#include "io/case_schema.hpp"
#include "io/case_writer.hpp"

namespace hgmf::io {
namespace {

constexpr std::string_view version_key = "hgmf";

/// "fnv1a:<hex>" of a file's bytes, "none" for an empty name, "unreadable" when it cannot
/// be read (the run itself then fails on it).
std::string file_content_hash(const std::string& file) {
  if (file.empty()) return "none";
  std::ifstream stream(file, std::ios::binary);
  if (!stream) return "unreadable";
  std::ostringstream content;
  content << stream.rdbuf();
  return fmt::format("fnv1a:{:016x}", fnv1a(content.str()));
}

/// key -> value of "key = value" lines, in order of first appearance.
std::vector<std::pair<std::string, std::string>> key_values(const std::string_view text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    const std::size_t equals = line.find(" = ");
    if (equals != std::string_view::npos)
      out.emplace_back(std::string(line.substr(0, equals)), std::string(line.substr(equals + 3)));
    start = end + 1;
  }
  return out;
}

}  // namespace

coupling::CheckpointIdentity checkpoint_identity(const CaseSpec& spec) {
  std::string description = fmt::format("{} = \"{} (checkpoint format {})\"\n", version_key,
                                        program_version, coupling::checkpoint_format_version);
  const std::string lines = canonical_case_lines(spec);
  // The canonical lines, each file key followed by its content's hash.
  for (const auto& [key, value] : key_values(lines)) {
    description += fmt::format("{} = {}\n", key, value);
    const KeyDeclaration* declaration = find_key(key);
    if (declaration && declaration->kind == KeyKind::path) {
      description += fmt::format("{}.content = {}\n", key,
                                 file_content_hash(std::get<std::string>(declaration->read(spec))));
    }
  }
  return {fnv1a(description), description};
}

std::vector<std::string> identity_differences(const std::string_view stored,
                                              const std::string_view current) {
  const auto before = key_values(stored);
  const auto now = key_values(current);
  const std::map<std::string, std::string> before_map(before.begin(), before.end());
  const std::map<std::string, std::string> now_map(now.begin(), now.end());
  std::vector<std::string> out;
  const auto describe = [&](const std::string& key) {
    const auto was = before_map.find(key);
    const auto is = now_map.find(key);
    if (was == before_map.end())
      return fmt::format("{}: not in the checkpoint, {} now", key, is->second);
    if (is == now_map.end())
      return fmt::format("{}: {} in the checkpoint, not a key now", key, was->second);
    if (key == version_key)
      return fmt::format("written by hgmf {}, this is hgmf {}", was->second, is->second);
    return fmt::format("{}: {} in the checkpoint, {} now", key, was->second, is->second);
  };
  // The version first, then the keys in the current order, then keys only stored.
  const auto differs = [&](const std::string& key) {
    const auto was = before_map.find(key);
    const auto is = now_map.find(key);
    return was == before_map.end() || is == now_map.end() || was->second != is->second;
  };
  if (now_map.count(std::string(version_key)) && differs(std::string(version_key)))
    out.push_back(describe(std::string(version_key)));
  for (const auto& [key, value] : now) {
    if (key != version_key && differs(key)) out.push_back(describe(key));
  }
  for (const auto& [key, value] : before) {
    if (!now_map.count(key)) out.push_back(describe(key));
  }
  return out;
}

}  // namespace hgmf::io
