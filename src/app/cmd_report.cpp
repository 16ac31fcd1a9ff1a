// `hgmf report DIR`: one self-contained HTML page (DIR/report.html) for a finished run, a
// sweep or the results of another subcommand: the resolved case, the summary, the figures
// and the log's warnings (tools/report/make_report.py).  A folder that holds no hgmf
// results is refused (exit 2) and nothing is written into it; a malformed result file is
// bad input too (exit 2, the script's one-line message naming the file).
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "app/command.hpp"
#include "app/python_tools.hpp"
#include "core/errors.hpp"
#include "io/output_manifest.hpp"

namespace hgmf::app {
namespace {

namespace fs = std::filesystem;

/// The script's message without its "make_report: " prefix, on one line.
std::string script_message(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const std::size_t last_line = text.rfind('\n');
  if (last_line != std::string::npos) text = text.substr(last_line + 1);
  constexpr std::string_view prefix = "make_report: ";
  if (text.starts_with(prefix)) text = text.substr(prefix.size());
  return text;
}

int run_report(const std::string& folder_name, const bool quiet) {
  const fs::path dir = folder_name;
  std::error_code error;
  if (!fs::is_directory(dir, error))
    throw InputError(dir.string(), 0, {}, "is not a result folder (not a folder)");
  const std::optional<io::OutputManifest> manifest = io::read_manifest(dir);
  if (!manifest && !io::holds_results_without_manifest(dir))
    throw InputError(dir.string(), 0, {},
                     "is not a result folder: it holds no hgmf results (no .hgmf-manifest, "
                     "summary.json, sweep.csv, ...); nothing was written");
  if (manifest) {
    io::OutputFolder folder(dir, *manifest, false);
    folder.track("report.html");
  }
  std::string output;
  const int status = run_python_tool("report/make_report.py", {dir.string()}, &output);
  if (status == 2) throw InputError(script_message(output));
  if (status != 0)
    throw RunError(fmt::format("the report of {} could not be written:\n{}", dir.string(), output));
  if (!quiet) fmt::print("wrote {}\n", (dir / "report.html").string());
  return 0;
}

}  // namespace

Command register_report(CLI::App& parent) {
  auto folder = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* command =
      parent.add_subcommand("report", "an HTML report (report.html) of a finished run or sweep");
  command->add_option("DIR", *folder, "a result folder of hgmf run, sweep, fld, bulge, ...")
      ->required();
  command->add_flag("--quiet", *quiet, "print nothing on success");
  return {command, [folder, quiet]() { return run_report(*folder, *quiet); }};
}

}  // namespace hgmf::app
