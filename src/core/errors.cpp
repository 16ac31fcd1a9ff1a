#include "core/errors.hpp"

#include <fmt/format.h>

namespace hgmf {
namespace {
std::string compose(const std::string& file, int line, const std::string& key,
                    const std::string& message) {
  std::string where;
  if (!file.empty()) where = line > 0 ? fmt::format("{}:{}: ", file, line) : file + ": ";
  if (!key.empty()) where += fmt::format("key '{}': ", key);
  return where + message;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string message)
    : std::runtime_error(compose(file, line, key, message)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      detail_(std::move(message)) {}

}  // namespace hgmf
