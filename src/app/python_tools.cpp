#include "app/python_tools.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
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

int run_python_tool(const std::string& script, const std::vector<std::string>& arguments,
                    std::string* const output) {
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
  if (error == 0) {
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  std::string text;
  if (log >= 0) {
    close(log);
    std::ifstream stream(log_name);
    std::ostringstream content;
    content << stream.rdbuf();
    text = content.str();
    std::remove(log_name);
  }
  if (error != 0) {
    fmt::print(stderr, "hgmf: warning: cannot run python3 for {}: {}\n", script,
               std::strerror(error));
    return -1;
  }
  const int exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (output) {
    *output = text;
  } else if (exit_status != 0) {
    fmt::print(stderr, "hgmf: warning: {} failed:\n{}", script, text);
  }
  return exit_status;
}

}  // namespace hgmf::app
