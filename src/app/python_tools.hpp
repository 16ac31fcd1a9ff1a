#pragma once
// The plots and the report are Python scripts (numpy + matplotlib) under tools/; the
// program runs them on the files it wrote.  A missing Python or a failing script is a
// warning, never a lost run: the CSV files are written first.
#include <filesystem>
#include <string>
#include <vector>

namespace hgmf::app {

/// tools/ of the source tree (or $HGMF_TOOLS_DIR).
[[nodiscard]] std::filesystem::path tools_directory();

/// Runs `python3 tools/<script> <arguments...>` (Debian's /usr/bin/python3 first); returns
/// its exit status (-1 when it could not be started or was killed), and prints a warning
/// with the script's output otherwise, unless `output` takes the output instead.
int run_python_tool(const std::string& script, const std::vector<std::string>& arguments,
                    std::string* output = nullptr);

}  // namespace hgmf::app
