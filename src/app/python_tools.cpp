#include "app/python_tools.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

extern char** environ;

namespace hgmf::app {

std::filesystem::path tools_directory() {
  if (const char* custom = std::getenv("HGMF_TOOLS_DIR"); custom && *custom) return custom;
  return std::filesystem::path(HGMF_SOURCE_DIR) / "tools";
}

/// Debian's python3 (which has python3-numpy and python3-matplotlib) before any other on
/// the PATH; $HGMF_PYTHON overrides.
std::string python_interpreter() {
  if (const char* custom = std::getenv("HGMF_PYTHON"); custom && *custom) return custom;
  if (access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

bool run_python_tool(const std::string& script, const std::vector<std::string>& arguments) {
  const auto script_path = tools_directory() / script;
  std::vector<std::string> words{python_interpreter(), script_path.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);

  // The script's output goes to a temporary log, shown only if it fails.
  char log_name[] = "/tmp/hgmf_python_XXXXXX";
  const int log = mkstemp(log_name);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (log >= 0) {
    posix_spawn_file_actions_adddup2(&actions, log, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
  }
  pid_t pid = 0;
  const int error =
      posix_spawnp(&pid, words.front().c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = -1;
  if (error == 0) waitpid(pid, &status, 0);
  std::string output;
  if (log >= 0) {
    close(log);
    std::ifstream stream(log_name);
    std::ostringstream text;
    text << stream.rdbuf();
    output = text.str();
    std::remove(log_name);
  }
  if (error != 0) {
    fmt::print(stderr, "hgmf: warning: cannot run python3 for {}: {}\n", script,
               std::strerror(error));
    return false;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fmt::print(stderr, "hgmf: warning: {} failed:\n{}", script, output);
    return false;
  }
  return true;
}

}  // namespace hgmf::app
