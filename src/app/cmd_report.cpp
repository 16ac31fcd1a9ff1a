// `hgmf report DIR`: one self-contained HTML page (DIR/report.html) for a finished run, a
// sweep or the results of another subcommand: the resolved case, the summary, the figures
// and the log's warnings (tools/report/make_report.py).
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "app/command.hpp"
#include "app/python_tools.hpp"
#include "core/errors.hpp"

namespace hgmf::app {

Command register_report(CLI::App& parent) {
  auto folder = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* command =
      parent.add_subcommand("report", "an HTML report (report.html) of a finished run or sweep");
  command->add_option("DIR", *folder, "a result folder of hgmf run, sweep, fld, bulge, ...")
      ->required();
  command->add_flag("--quiet", *quiet, "print nothing on success");
  return {command, [folder, quiet]() {
            const std::filesystem::path dir = *folder;
            if (!std::filesystem::is_directory(dir))
              throw InputError(dir.string(), 0, {}, "is not a result folder");
            if (!run_python_tool("report/make_report.py", {dir.string()}))
              throw RunError(fmt::format("the report of {} could not be written", dir.string()));
            if (!*quiet) fmt::print("wrote {}\n", (dir / "report.html").string());
            return 0;
          }};
}

}  // namespace hgmf::app
