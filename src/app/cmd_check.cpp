// `hgmf check [CASE]`: validate a case and print it resolved, every key in SI.
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "app/command.hpp"
#include "io/case_writer.hpp"

namespace hgmf::app {

Command register_check(CLI::App& parent) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = parent.add_subcommand(
      "check", "validate a case file and print it fully resolved, defaults filled in, SI units");
  add_common_options(*command, *options, false);
  return {command, [options]() {
            const io::LoadedCase loaded = load_case(*options);
            fmt::print("# case: {}\n{}", loaded.label, io::resolved_case_toml(loaded.spec));
            return 0;
          }};
}

Command register_show_default(CLI::App& parent) {
  CLI::App* command = parent.add_subcommand(
      "show-default", "print the built-in default case (the conical part of spec section 4)");
  return {command, []() {
            fmt::print("{}", io::default_case_toml());
            return 0;
          }};
}

}  // namespace hgmf::app
